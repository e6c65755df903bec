"""Parameter.ini: the lossless document, its typed values, and its validation."""

from app.robot.params.document import (
    Entry,
    KeyChange,
    Line,
    ParamDocument,
    diff,
    vendor_document,
    vendor_parameters,
)
from app.robot.params.header import FileHeader, HeaderKind
from app.robot.params.syntax import LineKind
from app.robot.params.validate import validate

__all__ = [
    "Entry",
    "FileHeader",
    "HeaderKind",
    "KeyChange",
    "Line",
    "LineKind",
    "ParamDocument",
    "diff",
    "validate",
    "vendor_document",
    "vendor_parameters",
]
