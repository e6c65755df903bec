"""Findings of the program checker and the parameter-file validator: code, severity, place, message, fix."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum


class Severity(Enum):
    ERROR = "error"
    WARNING = "warning"


@dataclass(frozen=True, slots=True)
class Text:
    """A message in both languages the application ships; `pick` chooses by a language code."""

    en: str
    zh: str

    def pick(self, lang: str) -> str:
        return self.zh if lang.lower().startswith("zh") else self.en


@dataclass(frozen=True, slots=True)
class Fix:
    """A mechanical repair: replace columns [col, end_col) of one line (1-based, end exclusive)."""

    line: int
    col: int
    end_col: int
    replacement: str
    description: Text


@dataclass(frozen=True, slots=True)
class Finding:
    """One problem found in a file; line and column are 1-based and count the file as opened."""

    code: str
    severity: Severity
    line: int
    col: int
    message: Text
    fix: Fix | None = None

    @property
    def is_error(self) -> bool:
        return self.severity is Severity.ERROR

    def format(self, file: str, lang: str = "en") -> str:
        """The one-line form of the command-line tools: `FILE:LINE:COL: SEVERITY CODE message`."""
        return f"{file}:{self.line}:{self.col}: {self.severity.value} {self.code} {self.message.pick(lang)}"

    def to_json(self, file: str, lang: str = "en") -> dict[str, object]:
        return {
            "file": file,
            "line": self.line,
            "col": self.col,
            "severity": self.severity.value,
            "code": self.code,
            "message": self.message.pick(lang),
        }


def sort_findings(findings: list[Finding]) -> list[Finding]:
    return sorted(findings, key=lambda f: (f.line, f.col, f.code))
