"""The incremental check gives a full check's findings after any sequence of edits, reading little again."""

from __future__ import annotations

import random

import pytest

from app.program.checker import check
from app.program.incremental import IncrementalCheck
from app.program.parser import parse_program
from app.robot.kinematics import make_kinematics
from app.robot.params.document import vendor_parameters

# Lines that give findings of every kind, or change what the motion and label passes know.
POOL = (
    "G00 J1=10 J2=-20.5 J3=30",
    "G00 J1=1000",  # outside the soft limits (P010)
    "G00 J2'45",  # relative: from the angle before
    "G00 J2'-200",
    "G00 J2=V1 J3=40",  # a register: J2 unknown
    "G00 J3=5 J1=5",  # out of order
    "G01 J5=-12",
    "G20 X=300 Y=100 Z=200 A=-180 B=150 C=90 D=0",
    "G20 X=3000 Y=0 Z=300 A=0 B=180 C=0 D=0",  # out of reach (P017)
    "G22 X=300 Y=100 Z=200 A=-180 B=150 C=90 D=0",
    "G23 X=400 Y=0 Z=200 A=-180 B=150 C=300 D=0",
    "G06 DEGREE=ARC",  # an arc without its points (P018)
    "G07 _h0=500",  # the base height: no reach checks after
    "G06 REPOS=J2",
    "G08 LOOP:",
    "G08 SUB:",
    "G08 A:",
    "G08 AJMP LOOP",
    "G08 ACALL SUB",  # never returns without an END after SUB
    "G08 ACALL NOWHERE",  # P006
    "G08 IF V1>=#3 AJMP A",
    "G08 IF_ELSE V0<V1?AJMP LOOP:AJMP SUB",
    "G08 END",
    "G08 EXIT",
    "G08 MOV V10=#12",
    "G08 MOV V600=#1",
    "G06 T=500 // wait",
    "G06 O=P16.1",
    "G08 LOOP：",  # a full-width colon (P003)
    "G00　J1＝１０",
    "G05 X=1",
    "// a comment",
    "",
    "WR=T_1",  # a header's first line: an incomplete header where it stands first
    "TEST",
    "120",
)


def _random_text(rng: random.Random, lines: int) -> str:
    return "\n".join(rng.choice(POOL) for _ in range(lines)) + "\n"


def _edit(rng: random.Random, text: str) -> str:
    lines = text.split("\n")
    at = rng.randrange(len(lines))
    r = rng.random()
    if r < 0.3:  # a keystroke: a character typed or deleted
        line = lines[at]
        col = rng.randrange(len(line) + 1)
        if line and rng.random() < 0.5:
            lines[at] = line[: max(0, col - 1)] + line[col:]
        else:
            lines[at] = line[:col] + rng.choice("0123456789J=' :-") + line[col:]
    elif r < 0.5:
        lines.insert(at, rng.choice(POOL))
    elif r < 0.65 and len(lines) > 1:
        del lines[at]
    elif r < 0.8:
        lines[at] = rng.choice(POOL)
    elif r < 0.9:  # a paste of several lines
        lines[at:at] = [rng.choice(POOL) for _ in range(rng.randint(2, 12))]
    else:  # several lines cut
        del lines[at : at + rng.randint(2, 12)]
    return "\n".join(lines)


@pytest.mark.parametrize("seed", range(8))
def test_after_random_edits_the_findings_are_a_full_checks(seed: int) -> None:
    rng = random.Random(seed)
    params = vendor_parameters() if seed % 2 == 0 else None
    kinematics = make_kinematics(params) if params is not None else None
    incremental = IncrementalCheck(params, kinematics, "gbk")
    text = _random_text(rng, rng.randint(1, 80))
    if seed % 4 == 0:  # a header, with a length it may or may not state right
        text = f"WR=T_1\nTEST\n{rng.randint(0, 3000)}\n" + text
    for _ in range(150):
        expected = tuple(check(parse_program(text), params, kinematics, "gbk"))
        assert incremental.update(text) == expected, text
        text = _edit(rng, text)


def test_a_keystroke_reads_one_line_again_and_follows_few() -> None:
    rng = random.Random(7)
    text = "\n".join(
        "G00 " + " ".join(f"J{j}={rng.uniform(-20, 20):.3f}" for j in range(1, 7)) for _ in range(3000)
    )
    text += "\nG00 J1=1000\nG08 AJMP NOWHERE\n"
    incremental = IncrementalCheck(vendor_parameters())
    assert {f.code for f in incremental.update(text)} == {"P010", "P006"}
    assert incremental.lines_read == 3002
    lines = text.split("\n")
    lines[1500] += "5"  # J6=…5: still a target within the limits
    lines.insert(10, "G00 J3=-10")
    edited = "\n".join(lines)
    findings = incremental.update(edited)
    assert incremental.lines_read == 1500 - 10 + 1 + 1  # the lines between the two edits
    findings = incremental.update(edited.replace("G00 J3=-10\n", "G00 J3=-11\n"))
    assert incremental.lines_read == 1
    assert incremental.lines_followed == 2  # J3 differs after it, not after the next line's
    assert [(f.code, f.line) for f in findings] == [("P010", 3002), ("P006", 3003)]
