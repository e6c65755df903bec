"""A parameter file good enough to drive the arm by: no R error, every listed key readable."""

from __future__ import annotations

from app.findings import Text
from app.robot.params.document import ParamDocument
from app.robot.params.model import ParameterError, RobotParameters
from app.robot.params.validate import validate

FINDINGS_NAMED = 3  # a message names at most this many errors of the file


class UnusableParameters(ValueError):
    """Why a parameter file must not be used, in English and Chinese (`text`); str() is the English."""

    def __init__(self, text: Text) -> None:
        self.text = text
        super().__init__(text.en)


def usable_parameters(document: ParamDocument) -> RobotParameters:
    """The typed values of `document`; UnusableParameters naming the first errors (line, code, message)."""
    errors = [f for f in validate(document) if f.is_error]
    if errors:
        named = errors[:FINDINGS_NAMED]
        more = len(errors) - len(named)
        en = "; ".join(f"line {f.line}: {f.code} {f.message.en}" for f in named)
        zh = "；".join(f"第 {f.line} 行：{f.code} {f.message.zh}" for f in named)
        raise UnusableParameters(
            Text(
                f"{len(errors)} error(s): {en}" + (f" (and {more} more)" if more else ""),
                f"{len(errors)} 处错误：{zh}" + (f"（另有 {more} 处）" if more else ""),
            )
        )
    try:
        return document.parameters()
    except ParameterError as exc:  # validate() reports these first; kept so a gap there cannot crash
        raise UnusableParameters(Text(str(exc), str(exc))) from exc
