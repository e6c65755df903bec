"""The finding codes of programs (checks.md, table P) with their severities."""

from __future__ import annotations

from types import MappingProxyType

from app.findings import Severity

_WARNINGS = frozenset({"P012", "P015", "P017", "P023"})
SEVERITY = MappingProxyType(
    {f"P{n:03d}": Severity.WARNING if f"P{n:03d}" in _WARNINGS else Severity.ERROR for n in range(1, 24)}
)
