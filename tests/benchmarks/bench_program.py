"""Benchmarks of the program language: linting a long taught program, and lexing it as the editor does."""

from __future__ import annotations

import random

from harness import benchmark, median_seconds

from app.program.checker import check
from app.program.lexer import lex_line
from app.program.parser import parse_program, split_lines
from app.robot.kinematics import make_kinematics
from app.robot.params.document import vendor_parameters

LINES = 10_000


def taught_program(lines: int = LINES, seed: int = 20180521) -> str:
    """A production program as a teach pendant leaves it: stations called in a loop, each a sequence of
    taught joint points (teach output: three decimals, every one different), approach and pick poses
    in Cartesian form from a vision pool of 150, outputs, waits, input checks, counters, comments."""
    rng = random.Random(seed)
    ranges = ((250, 420), (-150, 150), (150, 350), (-30, 30), (150, 180), (-90, 90))  # X Y Z A B C
    pool = [tuple(round(rng.uniform(lo, hi), 3) for lo, hi in ranges) for _ in range(150)]
    body: list[str] = []
    stations = 0
    while len(body) + stations + 11 < lines - 30:  # room for one more station and the head
        stations += 1
        body += [f"// station {stations}: pick, check, place", f"G08 ST{stations}:"]
        for _ in range(rng.randint(12, 24)):
            r = rng.random()
            if r < 0.45:
                joints = [rng.uniform(-120, 120), rng.uniform(-60, 60), rng.uniform(-150, 20),
                          rng.uniform(-120, 120), rng.uniform(-100, 100), rng.uniform(-300, 300)]  # fmt: skip
                body.append("G00 " + " ".join(f"J{i}={v:.3f}" for i, v in enumerate(joints, start=1)))
            elif r < 0.55:
                x, y, z, a, b, c = rng.choice(pool)
                body.append(f"{rng.choice(['G20', 'G21', 'G41'])} X={x} Y={y} Z={z} A={a} B={b} C={c} D=0")
            elif r < 0.65:
                body.append(f"G06 O=P{rng.randint(0, 15)}.{rng.randint(0, 1)}")
            elif r < 0.72:
                body.append(f"G06 T={rng.choice([100, 200, 300, 500, 1000])}")
            elif r < 0.77:
                body.append(f"G06 I=P{rng.randint(0, 15)}.1")
            elif r < 0.83:
                body.append(f"G08 ADD V{rng.randint(0, 20)}=V{rng.randint(0, 20)}+#{rng.randint(1, 9)}")
            elif r < 0.87:
                body.append(f"G08 IF V{rng.randint(0, 20)}>=#{rng.randint(1, 100)} ACALL ALARM")
            elif r < 0.92:
                body.append(f"G00 J2'{rng.randint(-5, 5)} J3'{rng.randint(-5, 5)}")
            elif r < 0.96:
                body.append(f"G07 VP={rng.choice([10, 20, 30, 50])}")
            else:
                body.append("")
        body.append("G08 END")
    head = ["G07 RCM=0", "G07 VP=30", "G08 MOV V0=#0", "G08 MAIN:"]
    head += [f"G08 ACALL ST{k}" for k in range(1, stations + 1)]
    head += [
        "G08 ADD V0=V0+#1",
        "G08 AJMP MAIN",
        "G08 ALARM:",
        "G06 O=P14.1",
        "G06 T=500",
        "G06 O=P14.0",
        "G08 END",
    ]
    padding = [""] * (lines - len(head) - len(body))
    return "\n".join(head + body + padding) + "\n"


_PARAMS = vendor_parameters()
_TEXT = taught_program()


@benchmark("lint_10k_lines_ms", "ms", "< 150")
def lint_10k_lines_ms() -> float:
    """Parse and check the 10,000-line taught program with the vendor's parameter file (soft limits,
    reach through inverse kinematics), median of 7. The kinematics is made once, as the editor holds it."""
    kinematics = make_kinematics(_PARAMS)
    return 1000 * median_seconds(lambda: check(parse_program(_TEXT), _PARAMS, kinematics), repeat=7, warmup=1)


@benchmark("lint_10k_lines_parse_ms", "ms")
def lint_10k_lines_parse_ms() -> float:
    """The parse alone of `lint_10k_lines_ms` (a breakdown of it): `parse_program` of the same text, median
    of 7."""
    return 1000 * median_seconds(lambda: parse_program(_TEXT), repeat=7, warmup=1)


@benchmark("lint_10k_lines_check_ms", "ms")
def lint_10k_lines_check_ms() -> float:
    """The check alone of `lint_10k_lines_ms` (a breakdown of it): `check` of one parse of the same text,
    each call with its own reach cache, as there; median of 7."""
    kinematics = make_kinematics(_PARAMS)
    program = parse_program(_TEXT)
    return 1000 * median_seconds(lambda: check(program, _PARAMS, kinematics), repeat=7, warmup=1)


@benchmark("lex_10k_lines_ms", "ms")
def lex_10k_lines_ms() -> float:
    """Every line of the same program through `lex_line`, as the editor's highlighter sees them; median
    of 5."""
    lines = split_lines(_TEXT)
    return 1000 * median_seconds(lambda: [lex_line(line) for line in lines], repeat=5, warmup=1)


@benchmark("relint_10k_lines_after_edit_ms", "ms")
def relint_10k_lines_after_edit_ms() -> float:
    """The editor's case: one line of the 10,000 changed, parsed again lending the unchanged lines of the
    previous parse, then checked in full; median of 7."""
    kinematics = make_kinematics(_PARAMS)
    previous = parse_program(_TEXT)
    lines = split_lines(_TEXT)
    lines[len(lines) // 2] = "G00 J1=12.5 J2=-30 J3=-60 J4=0 J5=-45 J6=90"
    edited = "\n".join(lines) + "\n"
    return 1000 * median_seconds(
        lambda: check(parse_program(edited, previous), _PARAMS, kinematics), repeat=7, warmup=1
    )
