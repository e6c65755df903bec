"""What the command line's upload checks before it sends: the wire can carry the file, and the program
passes the checker against a parameter file (one given, else the controller's own)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from app.device import protocol
from app.device.jobs import JobCancelled, JobFailed
from app.device.protocol import Slot
from app.findings import Finding, Text
from app.robot.params.model import RobotParameters

if TYPE_CHECKING:
    from app.device.session import Session

NO_LIMITS_CHECKED = Text(
    "checked without soft limits and reach: no parameter file (--params, or the controller's own)",
    "未检查软限位和可达范围：没有参数文件（--params 或控制器自身的参数文件）",
)


class UploadRefused(Exception):
    """A file or a parameter file that cannot be used; `text` says why, in both languages."""

    def __init__(self, text: Text) -> None:
        super().__init__(text.en)
        self.text = text


def refuse_unsendable(slot: Slot, name: str, text: str, encoding: str) -> None:
    """UploadRefused where the name or body cannot go on the wire (protocol.py says why in English only;
    the technician reads it in Chinese too)."""
    try:
        protocol.upload(slot, name, text, encoding)
    except ValueError as exc:
        raise UploadRefused(_unsendable_text(exc, name, text, encoding)) from exc


def _unsendable_text(exc: ValueError, name: str, text: str, encoding: str) -> Text:
    body = protocol.normalise_line_ends(text)
    for zh_what, value in (("文件名", name), ("文件内容", body)):
        try:
            value.encode(encoding)
        except UnicodeEncodeError as bad:
            before = value[: bad.start]
            line = before.count("\n") + 1
            column = bad.start - (before.rfind("\n") + 1) + 1
            char = value[bad.start : bad.end]
            return Text(
                str(exc),
                f"{zh_what}第 {line} 行第 {column} 列的字符 {char!r} 无法用 {encoding} 编码：请替换它，"
                "或用 --encoding 选择其他编码",
            )
        except LookupError:
            break
    if "\x18" in body:
        at = body.index("\x18")
        return Text(str(exc), f"文件内容在第 {at} 个字符处含有字节 0x18：它会使控制器复位")
    if not name:
        return Text(str(exc), "文件名为空：控制器会把长度行当作文件名")
    return Text(str(exc), f"文件名 {name!r} 含有控制字符：它会提前结束该行")


def load_parameter_file(path: str) -> RobotParameters:
    """A Parameter.ini from disk (`--params`), as `lint` reads it; UploadRefused where it gives none."""
    from app.robot.params.document import ParamDocument
    from app.robot.params.model import ParameterError

    try:
        return ParamDocument.load(path).parameters()
    except OSError as exc:
        reason = exc.strerror or str(exc)
        raise UploadRefused(Text(f"{path}: cannot read: {reason}", f"{path}：无法读取：{reason}")) from exc
    except ParameterError as exc:
        raise UploadRefused(
            Text(f"{path}: the parameter file gives no parameters: {exc}", f"{path}：参数文件无法使用：{exc}")
        ) from exc


def controller_parameters(session: Session, timeout: float) -> tuple[RobotParameters | None, Text | None]:
    """The connected controller's own parameter file, made the session's (the emergency stop's choice, as
    in the window); else None and a warning saying why: the program is then checked without limits."""
    from app.device.controller_parameters import read_parameters

    try:
        read = read_parameters(session).result(timeout)
    except (JobFailed, JobCancelled) as exc:
        reason = exc.text
    except TimeoutError:
        reason = Text("no answer in time", "未在规定时间内应答")
    else:
        session.parameters = read.parameters
        return read.parameters, None
    return None, Text(
        f"warning: the controller's parameter file cannot be read ({reason.en}); {NO_LIMITS_CHECKED.en}",
        f"警告：无法读取控制器的参数文件（{reason.zh}）；{NO_LIMITS_CHECKED.zh}",
    )


def check_program(text: str, encoding: str, params: RobotParameters | None) -> list[Finding]:
    """The checker's findings, with the soft-limit and reach checks where `params` is given."""
    from app.program.checker import check
    from app.program.parser import parse_program
    from app.robot.kinematics import make_kinematics

    kinematics = None if params is None else make_kinematics(params)
    return check(parse_program(text), params, kinematics, encoding)
