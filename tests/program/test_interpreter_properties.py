"""Random parsed programs never make the interpreter raise: errors come back as Fault values."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from app.program import actions as act
from app.program.dry_run import PreviewMachine, StopReason, dry_run
from app.program.interpreter import Interpreter
from app.program.parser import parse_program
from app.robot.params.document import vendor_parameters

PARAMS = vendor_parameters()
_REG = st.sampled_from(["V0", "V1", "V2", "V127", "V144", "V511", "V512", "V9999"])
_IMM = st.sampled_from(
    ["#0", "#1", "#-1", "#3", "#2147483647", "#-2147483648", "#1.5", "#1e308", "#" + "9" * 40]
)
_VAL = st.one_of(_REG, _IMM)
_LABEL = st.sampled_from(["A", "B", "C", "MISSING"])
_OP = st.sampled_from([">=", "<=", "==", "!=", ">", "<", "=>"])


def _line(draw: st.DrawFn) -> str:
    v, w, u = draw(_VAL), draw(_VAL), draw(_REG)
    label = draw(_LABEL)
    options = [
        f"G08 {label}:", f"G08 ACALL {label}", f"G08 AJMP {label}", "G08 END", f"G08 FLTAB={v}",
        f"G08 IF {v}{draw(_OP)}{w} {draw(st.sampled_from(['ACALL', 'AJMP']))} {label}",
        f"G08 IF_ELSEF {v}{draw(_OP)}{w}?AJMP {label}:ACALL {draw(_LABEL)}",
        f"G08 {draw(st.sampled_from(['MOV', 'MOVF', 'SQRT', 'SQRTF']))} {u}={v}",
        f"G08 {draw(st.sampled_from(['ADD', 'SUBB', 'MUL', 'DIV', 'ADDF', 'SUBBF', 'MULF', 'DIVF']))} {u}={v}"
        f"{draw(st.sampled_from(['+', '-', '*', '/']))}{w}",
        f"G08 {draw(st.sampled_from(['PRINT', 'PRINTF', 'INT', 'FLOAT']))} {u}",
        f"G06 T={draw(st.sampled_from(['0', '5', '-3', v]))}", f"G06 I=P{draw(st.integers(0, 40))}.1",
        f"G06 O=P{draw(st.integers(0, 20))}.0", f"G06 SCAN={draw(st.sampled_from(['I', 'O', 'RTC']))}",
        f"G00 J1={v} J2'{w}", f"G20 X={v} Y=0 Z=300 A=0 B=180 C={w} D=0", "G22 X=1 Y=0 Z=300 A=0 B=180 C=0",
        "G23 X=0 Y=1 Z=300 A=0 B=180 C=0", f"G06 DEGREE={draw(st.sampled_from(['ARC', '90', v]))}",
        f"G07 {draw(st.sampled_from(['VP', 'VE', 'UNIT', 'RCM', '_h0']))}={v}",
        f"G30 EQ02 U{draw(st.integers(0, 10**7))}={v}",
        draw(st.sampled_from(["G08 STO", "G08 EXIT", "G09 COPYRIGHT", "G09 COM2=hi", "G02 X=1", "nonsense",
                              "G07 MARKPOS_HERE X1=0 Y1=0 X2=1 Y2=0", "G07 MARKPOS X1=0 Y1=0 X2=0 Y2=0",
                              "G06 REPOS=-J2", "G30 EQ01 J1=U5", "G30 EQ03 ASK=U5"])),
    ]  # fmt: skip
    return options[draw(st.integers(0, len(options) - 1))]


_PROGRAM = st.lists(st.composite(_line)(), min_size=1, max_size=14).map("\n".join)
_OUTCOMES = (act.MoveJoints, act.MoveCartesian, act.MoveArc, act.WaitTime, act.WaitForInput, act.SeekHome,
             act.PauseProgram, act.ExitProgram, act.ProgramEnd, act.Fault)  # fmt: skip


@settings(max_examples=150, deadline=None)
@given(_PROGRAM, st.lists(_PROGRAM.map(lambda t: "G08 MOV V1=#1\n" + t), max_size=3))
def test_stepping_random_programs_never_raises(text: str, injected: list[str]) -> None:
    m = PreviewMachine(PARAMS, files={5: parse_program(text)})
    interpreter = Interpreter(parse_program(text), m)
    for step in range(300):
        if step % 50 == 7 and injected:
            interpreter.inject(injected.pop())
        outcome = interpreter.step()
        assert outcome is None or isinstance(outcome, _OUTCOMES)
        if isinstance(outcome, act.Fault):
            assert outcome.reason
            interpreter.rewind()
            interpreter.step()  # the controller goes on with the next instruction after a pause
        if isinstance(outcome, act.ProgramEnd):
            interpreter.restart()
    assert all(isinstance(v, int | float) for v in m.registers)


@settings(max_examples=40, deadline=None)
@given(_PROGRAM)
def test_dry_runs_of_random_programs_never_raise(text: str) -> None:
    result = dry_run(parse_program(text), PARAMS, step_limit=500)
    assert result.steps <= 500
    assert (result.fault is not None) == (result.stop is StopReason.FAULT)
    assert all(m.seconds >= 0 for m in result.moves)
