"""Benchmarks of the parameter file: the vendor's Parameter.ini parsed to typed values, and validated."""

from __future__ import annotations

from harness import benchmark, median_seconds

from app.resources import vendor_parameter_ini
from app.robot.params import ParamDocument, validate

_DATA = vendor_parameter_ini()


@benchmark("params_parse_ms", "ms", "< 5")
def params_parse_ms() -> float:
    """Bytes of the vendor's file to a document and its RobotParameters, median of 200."""
    return 1000 * median_seconds(lambda: ParamDocument.from_bytes(_DATA).parameters(), repeat=200)


@benchmark("params_validate_ms", "ms", "< 5")
def params_validate_ms() -> float:
    """All checks R001–R013 on the parsed vendor file, median of 200."""
    doc = ParamDocument.from_bytes(_DATA)
    return 1000 * median_seconds(lambda: validate(doc), repeat=200)
