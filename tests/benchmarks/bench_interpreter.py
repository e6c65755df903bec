"""Benchmarks of the program interpreter: a tight data loop, and a dry run of a 10,000-line program."""

from __future__ import annotations

from bench_program import taught_program
from harness import benchmark, median_seconds

from app.program import actions as act
from app.program.dry_run import PreviewMachine, dry_run
from app.program.interpreter import Interpreter
from app.program.parser import parse_program
from app.robot.kinematics import make_kinematics
from app.robot.params.document import vendor_parameters

_PARAMS = vendor_parameters()
_LOOP = parse_program("G08 MOV V0=#0\nG08 L:\nG08 ADD V0=V0+#1\nG08 MOV V2=V0\nG08 IF V0<#100000000 AJMP L\n")
_STEPS = 200_000


@benchmark("interpreter_steps_per_s", "steps/s", ">= 500000")
def interpreter_steps_per_s() -> float:
    """MOV / ADD / IF / AJMP in a loop, no motion: instructions stepped per second, median of 5 runs of
    200,000 steps."""

    def steps() -> None:
        interpreter = Interpreter(_LOOP, PreviewMachine(_PARAMS))
        step = interpreter.step
        for _ in range(_STEPS):
            if step() is not None:
                raise AssertionError("the loop asked for something")

    return _STEPS / median_seconds(steps, repeat=5, warmup=1)


@benchmark("dry_run_10k_lines_ms", "ms", "< 2000")
def dry_run_10k_lines_ms() -> float:
    """One pass of the 10,000-line taught program of bench_program (joint moves timed, Cartesian targets
    solved by inverse kinematics), bounded by a step limit of one pass; median of 3."""
    program = parse_program(taught_program())
    kinematics = make_kinematics(_PARAMS)
    limit = sum(len(line.instructions) for line in program.lines) + 200
    result = dry_run(program, _PARAMS, kinematics=kinematics, step_limit=limit)
    assert result.moves and not isinstance(result.fault, act.Fault), result.fault
    return 1000 * median_seconds(
        lambda: dry_run(program, _PARAMS, kinematics=kinematics, step_limit=limit), repeat=3, warmup=1
    )
