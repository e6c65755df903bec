"""The interpreter as a step machine: flow, data with C integer semantics, requests it returns, faults."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest

from app.program import actions as act
from app.program.checker import check
from app.program.dry_run import PreviewMachine
from app.program.fixes import apply_fixes
from app.program.instructions import Axis, Motion
from app.program.interpreter import CALL_DEPTH_MAX, Interpreter
from app.program.parser import parse_program
from app.robot.params.document import vendor_parameters

DATA = Path(__file__).resolve().parent / "data"
PARAMS = vendor_parameters()
STOPS = (act.ProgramEnd, act.ExitProgram, act.Fault)


def machine(**kwargs: object) -> PreviewMachine:
    return PreviewMachine(PARAMS, **kwargs)  # type: ignore[arg-type]


def run(
    text: str, m: PreviewMachine | None = None, limit: int = 100_000
) -> tuple[list[object], PreviewMachine]:
    """Step until the program ends, exits or faults; every outcome that was not None, in order."""
    m = m or machine()
    interpreter = Interpreter(parse_program(text), m)
    seen: list[object] = []
    for _ in range(limit):
        outcome = interpreter.step()
        if outcome is not None:
            seen.append(outcome)
            if isinstance(outcome, STOPS):
                return seen, m
    raise AssertionError("the program did not stop")


def printed(m: PreviewMachine) -> list[int | float]:
    return [p.value for p in m.printed]


# --- the vendor's C loops ------------------------------------------------------------------------


def fixed_c_loop(name: str) -> str:
    """The example with `....` body lines made PRINTs, `......` dropped, and the checker's fixes applied
    (full-width colons, `V0>50` → `V0>#50`)."""
    text = (DATA / name).read_text(encoding="utf-8")
    text = re.sub(r"^\.{6}$", "", text, flags=re.M)
    text = re.sub(r"^\.{4}$", "G08 PRINT V0", text, flags=re.M)
    fixes = [f.fix for f in check(parse_program(text)) if f.fix is not None]
    fixed = apply_fixes(text, fixes)
    assert "：" not in fixed and check(parse_program(fixed), PARAMS) == []
    return fixed


def c_for(start: int, limit: int, step: int, break_above: int | None) -> int:
    v0 = start
    while v0 < limit:
        if break_above is not None and v0 > break_above:
            break
        v0 += step
    return v0


def c_while(start: int, limit: int, break_above: int | None) -> int:
    v0 = start
    while v0 < limit:
        v0 += 1
        if break_above is not None and v0 > break_above:
            break
    return v0


@pytest.mark.parametrize(
    ("name", "expected"),
    [
        ("vendor_c_loop_1.txt", lambda: c_for(2, 100, 3, None)),
        ("vendor_c_loop_2.txt", lambda: c_for(2, 100, 3, 50)),
        ("vendor_c_loop_3.txt", lambda: c_while(2, 100, None)),
        ("vendor_c_loop_4.txt", lambda: c_while(2, 100, 50)),
    ],
)
def test_the_vendors_c_loops_reach_what_the_c_code_reaches(name: str, expected) -> None:
    seen, m = run(fixed_c_loop(name))
    assert isinstance(seen[-1], act.ProgramEnd)
    assert m.registers[0] == expected()
    assert m.registers[1] == 100
    values = printed(m)
    assert values and values == sorted(values) and values[-1] <= m.registers[0]


def test_the_loops_as_written_stop_at_their_full_width_colon_free_error() -> None:
    # unfixed, `IF V0>50` has a bare number: that line cannot run, the program faults on it
    text = (DATA / "vendor_c_loop_2.txt").read_text(encoding="utf-8").replace("....\n", "")
    seen, _ = run(text.replace("......", ""))
    fault = seen[-1]
    assert isinstance(fault, act.Fault) and fault.kind is act.FaultKind.LINE
    assert fault.quote == "G08 IF V0>50 AJMP LABEL2"


# --- data ----------------------------------------------------------------------------------------


@pytest.mark.parametrize(("a", "b"), [(7, 2), (-7, 2), (7, -2), (-7, -2), (1, 3), (-1, 3), (0, 5)])
def test_div_truncates_toward_zero_as_c_does(a: int, b: int) -> None:
    _, m = run(f"G08 MOV V1=#{a}\nG08 MOV V2=#{b}\nG08 DIV V3=V1/V2\nG08 DIV V4=V1/#{b}\n")
    expected = int(a / b)  # C: the quotient truncated toward zero
    assert m.registers[3] == expected and m.registers[4] == expected


def test_integer_results_wrap_to_32_bits_and_floats_truncate() -> None:
    text = (
        "G08 MOV V1=#2147483647\nG08 ADD V2=V1+#1\nG08 MUL V3=V1*#2\n"
        "G08 MOVF V4=#-2.75\nG08 MOV V5=V4\nG08 INT V4\nG08 MOVF V6=#1.5\nG08 ADD V7=V6+#1\n"
        "G08 MOV V8=#9\nG08 FLOAT V8\nG08 SQRT V9=#17\nG08 SQRTF V10=#2\n"
    )
    _, m = run(text)
    r = m.registers
    assert r[2] == -(2**31)
    assert r[3] == (2 * (2**31 - 1) + 2**31) % 2**32 - 2**31
    assert r[4] == -2 and r[5] == -2 and type(r[4]) is int
    assert r[7] == 2  # an integer instruction reads the float 1.5 as 1
    assert r[8] == 9.0 and type(r[8]) is float
    assert r[9] == 4 and r[10] == pytest.approx(math.sqrt(2))


def test_float_arithmetic_and_prints() -> None:
    _, m = run("G08 MOVF V1=#2.5\nG08 MULF V2=V1*#5\nG08 DIVF V3=V2/#4\nG08 SUBBF V4=V3-V1\n"
               "G08 PRINTF V2\nG08 PRINT V2\nG08 PRINTF V4\n")  # fmt: skip
    assert [(p.register, p.value, p.floating) for p in m.printed] == [
        (2, 12.5, True), (2, 12, False), (4, pytest.approx(0.625), True)
    ]  # fmt: skip


def test_iff_compares_floats_and_if_integers() -> None:
    text = (
        "G08 MOVF V1=#0.5\nG08 MOVF V2=#0.25\n"
        "G08 IFF V1>V2 AJMP F\nG08 MOV V9=#99\nG08 F:\n"
        "G08 IF V1>V2 AJMP G\nG08 MOV V10=#1\nG08 G:\n"  # as integers both are 0
        "G08 IF_ELSEF V2>=#0.25?AJMP H:AJMP K\nG08 H:\nG08 MOV V11=#1\nG08 K:\n"
    )
    _, m = run(text)
    assert m.registers[9] == 0 and m.registers[10] == 1 and m.registers[11] == 1


def test_division_by_zero_is_a_fault_of_its_line() -> None:
    seen, _ = run("G08 MOV V1=#0\nG08 DIV V2=#5/V1 // oops\nG08 MOV V3=#1\n")
    fault = seen[-1]
    assert isinstance(fault, act.Fault)
    assert (fault.kind, fault.quote, fault.line) == (act.FaultKind.LINE, "G08 DIV V2=#5/V1", 2)


# --- flow ----------------------------------------------------------------------------------------


def test_calls_return_after_the_call_and_end_without_a_call_is_passed_over() -> None:
    text = (
        "G08 ACALL SUB\nG08 PRINT V1\nG08 AJMP DONE\n"
        "G08 SUB:\nG08 ADD V1=V1+#5\nG08 ACALL INNER\nG08 END\n"
        "G08 INNER:\nG08 ADD V1=V1+#10\nG08 END\n"
        "G08 DONE:\nG08 END\nG08 MOV V2=#1\n"
    )
    seen, m = run(text)
    assert printed(m) == [15]
    assert m.registers[2] == 1 and isinstance(seen[-1], act.ProgramEnd)


def test_a_call_too_deep_is_an_alarm() -> None:
    seen, _ = run("G08 R:\nG08 ACALL R\n")
    fault = seen[-1]
    assert isinstance(fault, act.Fault) and fault.kind is act.FaultKind.CALL_STACK
    interpreter = Interpreter(parse_program("G08 R:\nG08 ACALL R\n"), machine())
    depth = 0
    while not isinstance(interpreter.step(), act.Fault):
        depth = max(depth, interpreter.call_depth)
    assert depth == CALL_DEPTH_MAX


def test_a_jump_to_a_missing_label_is_a_fault_of_its_line() -> None:
    seen, _ = run("G08 MOV V1=#1\nG08 AJMP NOWHERE\n")
    assert isinstance(seen[-1], act.Fault) and seen[-1].line == 2


def test_sto_and_exit() -> None:
    seen, m = run("G08 STO\nG08 MOV V1=#1\nG08 EXIT\nG08 MOV V2=#1\n")
    assert isinstance(seen[0], act.PauseProgram) and isinstance(seen[1], act.ExitProgram)
    assert m.registers[1] == 1 and m.registers[2] == 0


def test_fltab_continues_in_another_file_and_an_empty_slot_is_an_alarm() -> None:
    other = parse_program("G08 MOV V2=#7\nG08 PRINT V2\n")
    seen, m = run("G08 MOV V1=#3\nG08 FLTAB=5\nG08 MOV V1=#4\n", machine(files={5: other}))
    assert printed(m) == [7] and m.registers[1] == 3 and isinstance(seen[-1], act.ProgramEnd)
    seen, _ = run("G08 MOV V3=#6\nG08 FLTAB=V3\n")
    fault = seen[-1]
    assert isinstance(fault, act.Fault) and (fault.kind, fault.slot) == (act.FaultKind.EMPTY_FILE, 6)


def test_restart_runs_the_file_again_and_keeps_registers() -> None:
    m = machine()
    interpreter = Interpreter(parse_program("G08 ADD V1=V1+#1\n"), m)
    for _ in range(3):
        assert interpreter.step() is None
        assert isinstance(interpreter.step(), act.ProgramEnd)
        interpreter.restart()
    assert m.registers[1] == 3


def test_lines_are_echoed_once_before_their_first_instruction() -> None:
    m = machine()
    interpreter = Interpreter(
        parse_program("// head\nG08 MOV V1=#1  // one\n\nG20 X=1 Y=2 Z=3 A=0 B=180 C=0 MOV V2=#2\n"), m
    )
    assert interpreter.step() is None and m.echoed == ["G08 MOV V1=#1"]
    assert isinstance(interpreter.step(), act.MoveCartesian)
    assert m.registers[2] == 0  # the move on the line runs first, then the MOV
    assert interpreter.step() is None and m.registers[2] == 2
    assert m.echoed == ["G08 MOV V1=#1", "G20 X=1 Y=2 Z=3 A=0 B=180 C=0 MOV V2=#2"]


# --- requests to the machine ---------------------------------------------------------------------


def test_moves_carry_register_values_read_when_they_run() -> None:
    m = machine()
    interpreter = Interpreter(
        parse_program("G08 MOV V10=#25\nG00 J1=V10 J2'5\nG08 MOV V10=#-5\nG01 J3=V10\n"), m
    )
    assert interpreter.step() is None
    first = interpreter.step()
    assert first == act.MoveJoints(
        Motion.JOINT_PTP, (act.JointGoal(1, 25.0, False), act.JointGoal(2, 5.0, True))
    )
    assert interpreter.step() is None
    assert interpreter.step() == act.MoveJoints(Motion.JOINT_LINE, (act.JointGoal(3, -5.0, False),))


def test_waits_inputs_outputs_scans_and_seeks() -> None:
    inputs = [True] * 32
    inputs[3] = False
    m = machine(inputs=inputs)
    text = (
        "G08 MOV V400=#250\nG06 t=V400\nG06 T=500\nG06 I=P2.0\nG06 O=P14.1\nG06 SCAN=I\nG06 SCAN=O\n"
        "G06 REPOS=-JH3\n"
    )
    seen, m = run(text, m)
    assert seen[:3] == [act.WaitTime(0.25), act.WaitTime(0.5), act.WaitForInput(2, False)]
    assert seen[3] == act.SeekHome(3, -1, True)
    assert m.outputs[14] is True
    assert [m.registers[144 + i] for i in range(5)] == [1, 1, 1, 0, 1]
    assert m.registers[160 + 14] == 1 and m.registers[160 + 13] == 0


def test_cartesian_moves_need_every_axis_and_arcs_need_their_points() -> None:
    seen, _ = run("G21 X=300 Y=0 Z=400 A=0 B=180 D=0\n")
    assert isinstance(seen[0], act.Fault) and seen[0].quote.startswith("G21")
    seen, _ = run("G06 DEGREE=ARC\n")
    assert isinstance(seen[0], act.Fault)
    seen, _ = run(
        "G22 X=1 Y=2 Z=3 A=0 B=180 C=0\nG23 X=4 Y=5 Z=6 A=0 B=180 C=0\nG06 DEGREE=90\nG06 DEGREE=ARC\n"
    )
    assert isinstance(seen[0], act.MoveArc) and seen[0].degrees == 90.0 and seen[0].third.z == 6
    assert isinstance(seen[1], act.Fault)  # the points are used up by the arc


def test_markpos_turns_and_shifts_later_cartesian_targets() -> None:
    text = (
        "G07 MARKPOS_HERE X1=0 Y1=0 X2=100 Y2=0\nG07 MARKPOS X1=10 Y1=20 X2=10 Y2=120\n"
        "G20 X=50 Y=0 Z=300 A=10 B=180 C=0 D=0\n"
    )
    seen, _ = run(text)
    move = seen[0]
    assert isinstance(move, act.MoveCartesian)
    v = {g.axis: g.value for g in move.goals}
    assert (v[Axis.X], v[Axis.Y], v[Axis.Z], v[Axis.A]) == pytest.approx((10.0, 70.0, 300.0, 100.0))


def test_memory_words() -> None:
    text = (
        "G30 EQ02 U30100=12\nG30 EQ02 U30120=#-30\nG08 MOV V5=#7\nG30 EQ05 U300100=V5\n"
        "G30 EQ04 V6=U300100\nG30 EQ01 J1=U30100,J2=U30120 J3=U999\n"
    )
    seen, m = run(text)
    assert m.registers[6] == 7 and m.memory[30100] == 12
    assert seen[0] == act.MoveJoints(
        Motion.JOINT_PTP,
        (act.JointGoal(1, 12.0, False), act.JointGoal(2, -30.0, False), act.JointGoal(3, 0.0, False)),
    )


# --- serial lines and pauses ---------------------------------------------------------------------


def test_an_injected_line_runs_at_the_next_boundary_and_its_jump_moves_the_program() -> None:
    m = machine()
    interpreter = Interpreter(
        parse_program("G08 L:\nG06 T=100\nG08 AJMP L\nG08 OUT:\nG08 PRINT V20\nG08 EXIT\n"), m
    )
    assert interpreter.step() is None
    assert interpreter.step() == act.WaitTime(0.1)
    interpreter.inject("G08 MOV V20=#1", source=b"raw")
    interpreter.inject("G08 AJMP OUT")
    assert interpreter.step() is None and m.registers[20] == 1
    assert interpreter.step() is None  # the jump
    assert interpreter.step() is None  # the label OUT
    assert interpreter.step() is None and printed(m) == [1]
    assert isinstance(interpreter.step(), act.ExitProgram)
    assert "G08 MOV V20=#1" not in m.echoed  # serial lines are not echoed


def test_an_injected_line_that_cannot_run_names_its_source() -> None:
    interpreter = Interpreter(parse_program("G06 T=1\n"), machine())
    interpreter.inject("G08 FOO", source=b"G08 FOO\xff")
    fault = interpreter.step()
    assert isinstance(fault, act.Fault) and fault.source == b"G08 FOO\xff" and not fault.from_program


def test_rewind_runs_the_last_instruction_again() -> None:
    m = machine()
    interpreter = Interpreter(parse_program("G06 T=300\nG08 ADD V1=V1+#1\n"), m)
    assert interpreter.step() == act.WaitTime(0.3)
    interpreter.rewind()
    assert interpreter.step() == act.WaitTime(0.3)
    assert interpreter.step() is None and m.registers[1] == 1
