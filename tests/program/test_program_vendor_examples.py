"""The vendor's own example programs: what the checker says of them, and that the fixes it offers work."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from app.program.checker import check
from app.program.fixes import apply_fixes
from app.program.parser import parse_program
from app.robot.params.document import vendor_parameters

DATA = Path(__file__).resolve().parent / "data"
C_LOOPS = sorted(DATA.glob("vendor_c_loop_*.txt"))
# The vendor writes `....` and `......` for code left out of an example; such a line is no program line.
PLACEHOLDER = re.compile(r"^\.+$", re.MULTILINE)


def read(path: Path) -> str:
    return path.read_text(encoding="utf-8")


@pytest.mark.parametrize("path", C_LOOPS, ids=lambda p: p.stem)
def test_c_loops_are_flagged_for_their_full_width_colons(path: Path) -> None:
    text = read(path)
    found = check(parse_program(text))
    lines = text.splitlines()
    colons = [(n, line.index("：") + 1) for n, line in enumerate(lines, start=1) if "：" in line]
    p003 = [f for f in found if f.code == "P003"]
    assert [(f.line, f.col) for f in p003] == colons
    for finding in p003:
        assert finding.fix is not None
        assert (finding.fix.col, finding.fix.end_col, finding.fix.replacement) == (
            finding.col,
            finding.col + 1,
            ":",
        )
    # the rest: the placeholders, and in examples 2 and 4 the bare number of `IF V0>50`
    rest = {(f.code, lines[f.line - 1]) for f in found if f.code != "P003"}
    assert {code for code, _ in rest} <= {"P001", "P002"}
    assert all(PLACEHOLDER.fullmatch(line) for code, line in rest if code == "P001")
    assert [line for code, line in rest if code == "P002"] == (
        ["G08 IF V0>50 AJMP LABEL2"] if "V0>50" in text else []
    )


@pytest.mark.parametrize("path", C_LOOPS, ids=lambda p: p.stem)
def test_c_loops_once_fixed_are_clean(path: Path) -> None:
    text = PLACEHOLDER.sub(lambda m: "//" + m.group(), read(path))
    fixes = [f.fix for f in check(parse_program(text)) if f.fix is not None]
    fixed = apply_fixes(text, fixes)
    assert "：" not in fixed
    assert check(parse_program(fixed), vendor_parameters()) == []
    if "V0>50" in text:
        assert "G08 IF V0>#50 AJMP LABEL2" in fixed.splitlines()


@pytest.mark.parametrize("name", ["vendor_vision.txt", "vendor_input_signal.txt", "vendor_arc.txt"])
def test_the_other_examples_are_clean(name: str) -> None:
    assert check(parse_program(read(DATA / name)), vendor_parameters()) == []


def test_reference_lines_with_placeholders_are_flagged_not_crashed() -> None:
    # `VXX`, `J#`, `XXXX` stand for values in the reference section: each such line gets a finding
    found = check(parse_program(read(DATA / "vendor_g08.txt")))
    lines = read(DATA / "vendor_g08.txt").splitlines()
    flagged = {f.line for f in found if f.is_error}
    placeholder_lines = {n for n, line in enumerate(lines, start=1) if re.search(r"VXX|#XX|FLTAB=#$", line)}
    assert placeholder_lines <= flagged
