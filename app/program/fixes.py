"""Applying the mechanical fixes of findings to a program's text, line ends kept as they are."""

from __future__ import annotations

import re
from collections.abc import Iterable

from app.findings import Fix

_LINE_END = re.compile(r"\r\n|\r|\n")


def apply_fixes(text: str, fixes: Iterable[Fix]) -> str:
    """The text with each fix applied (lines and columns as the checker counts them). Where two fixes
    overlap only the first (by line, then column) is applied; a fix outside the text is skipped."""
    by_line: dict[int, list[Fix]] = {}
    for fix in sorted(fixes, key=lambda f: (f.line, f.col, f.end_col)):
        by_line.setdefault(fix.line, []).append(fix)
    if not by_line:
        return text
    parts = _LINE_END.split(text)
    ends = [*_LINE_END.findall(text), ""]
    for number, line_fixes in by_line.items():
        index = number - 1
        if not 0 <= index < len(parts):
            continue
        line = parts[index]
        chosen: list[Fix] = []
        for fix in line_fixes:
            if 1 <= fix.col <= fix.end_col <= len(line) + 1 and (not chosen or fix.col >= chosen[-1].end_col):
                chosen.append(fix)
        for fix in reversed(chosen):
            line = line[: fix.col - 1] + fix.replacement + line[fix.end_col - 1 :]
        parts[index] = line
    return "".join(part + end for part, end in zip(parts, ends, strict=True))
