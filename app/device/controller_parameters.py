"""The connected controller's own parameter file, read back on connect, and its firmware line.

Everything the application computes for the arm (degrees from pulses, the host's soft-limit guard,
kinematics, the emergency stop's choice) must come from the controller's own Parameter.ini, never from
the vendor's example without saying so. These jobs fetch it: file mode, `WR=P,n`, idle again, then the
lossless document and its checks; and `G09 COPYRIGHT`, asked in debug mode (lines are ignored in idle).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import TYPE_CHECKING

from app.device import conventions, protocol
from app.device.events import JobKind, SessionState
from app.device.file_transfer import read_slot
from app.device.jobs import Job, JobCancelled, JobFailed
from app.device.messages import Message, Mode, Unknown
from app.device.protocol import Slot
from app.findings import Text
from app.robot.params.document import ParamDocument
from app.robot.params.model import RobotParameters
from app.robot.params.usable import UnusableParameters, usable_parameters

if TYPE_CHECKING:
    from app.device.session import Session


class UnusableControllerFile(JobFailed):
    """The controller holds a parameter file that must not drive the arm (it has errors): `document` is that
    file as read, for the technician to mend in the parameter form."""

    def __init__(self, message: Text, document: ParamDocument) -> None:
        super().__init__(message)
        self.document = document


@dataclass(frozen=True, slots=True)
class ControllerParameters:
    """The parameter file as the controller holds it: the document, its typed values, when it was read
    (seconds since the epoch)."""

    document: ParamDocument
    parameters: RobotParameters
    read_at: float


def read_parameters(session: Session) -> Job:
    """Read the controller's parameter file; the job's result is ControllerParameters. Fails, saying why,
    where the controller is not idle (reading needs file mode, and leaving run or homing mode would stop
    a program), gives nothing, or holds a file with errors."""
    return session.submit(JobKind.READ_PARAMETERS, lambda job: _read_parameters(session, job))


def read_parameter_file(session: Session) -> Job:
    """Read the controller's parameter file for editing: the job's result is its ParamDocument whatever it
    holds, errors too (a broken file is opened to be mended); nothing else takes it in use. Read in idle or
    debug mode (and back to it afterwards, as the technician is at work there); fails, saying why, while a
    program runs or homes or where the controller sends nothing."""

    def work(job: Job) -> ParamDocument:
        body = read_parameter_body(session, job, (Mode.IDLE, Mode.DEBUG))
        return ParamDocument.from_bytes(body, session.encoding)

    return session.submit(JobKind.READ_PARAMETERS, work)


def _read_parameters(session: Session, job: Job) -> ControllerParameters:
    body = read_parameter_body(session, job)
    document = ParamDocument.from_bytes(body, session.encoding)
    try:
        parameters = usable_parameters(document)
    except UnusableParameters as exc:
        raise UnusableControllerFile(
            Text(f"the controller's parameter file has {exc.text.en}", f"控制器的参数文件有 {exc.text.zh}"),
            document,
        ) from exc
    return ControllerParameters(document, parameters, time.time())


def read_parameter_body(session: Session, job: Job, modes: tuple[Mode, ...] = (Mode.IDLE,)) -> bytes:
    """Inside a job: the controller's parameter file as it stores it, read twice and compared, only while
    it is in one of `modes` (idle: on connect; commissioning, which uploads from debug mode anyway, adds
    debug); JobFailed saying why otherwise (or where it sends nothing). Its content is not checked."""
    try:
        return _read_parameter_body(session, job, modes)
    except JobCancelled:
        if session.state is not SessionState.LOST:
            raise
        # The loss cancelled the job: say what happened, not that someone cancelled it.
        raise JobFailed(
            Text(
                "the connection was lost while reading the controller's parameter file: read it again once "
                "the connection is back",
                "读取控制器的参数文件时连接中断：连接恢复后请重新读取",
            )
        ) from None


def _read_parameter_body(session: Session, job: Job, modes: tuple[Mode, ...]) -> bytes:
    mode = session.ask_mode(job)
    if mode is None:
        raise JobFailed(
            Text(
                "the controller does not answer 0x05, so its parameter file cannot be read",
                "控制器不应答 0x05，无法读取其参数文件",
            )
        )
    if mode not in modes:
        name = mode.name.lower()
        while_en, while_zh = (
            ("idle or in debug mode", "空闲或调试模式") if Mode.DEBUG in modes else ("idle", "空闲模式")
        )
        raise JobFailed(
            Text(
                f"the controller is in {name} mode: its parameter file is read only while it is {while_en} "
                "(bring it to idle, then retry)",
                f"控制器处于 {mode.name} 模式：只有在{while_zh}下才能读取参数文件"
                "（请先切换到空闲模式再重试）",
            )
        )
    # Read twice: a byte lost or changed on the line can turn a file that passes every check into one
    # with other values (`_j1pul=320000` read as `32000`).
    body = read_slot(session, job, Slot.parameters(), conventions.PARAMETER_READ_MAX_BYTES, twice=True)
    if not body.strip():
        raise JobFailed(
            Text(
                "the controller sent no parameter file (WR=P was answered with nothing)",
                "控制器没有发送参数文件（WR=P 没有应答）",
            )
        )
    return body


def read_firmware(session: Session) -> Job:
    """`G09 COPYRIGHT`, in debug mode only (it is a program line: idle mode ignores lines, and a mode change
    just to ask it would disturb the panels that follow the mode); the job's result is the line the
    controller answered, or None where it is in another mode or answered nothing in time."""
    return session.submit(JobKind.FIRMWARE, lambda job: _read_firmware(session, job))


def _read_firmware(session: Session, job: Job) -> str | None:
    if session.mode is not Mode.DEBUG:
        return None
    try:
        reply = session.send_and_await(
            job, protocol.copyright(), Unknown, conventions.FIRMWARE_TIMEOUT_S, NO_FIRMWARE, _is_firmware_line
        )
    except JobFailed:
        return None  # not every firmware answers it: the line stays "not known"
    return reply.text.strip()


NO_FIRMWARE = Text("no answer to G09 COPYRIGHT", "G09 COPYRIGHT 没有应答")


def _is_firmware_line(message: Message) -> bool:
    # [convention] the answer is one text line of no other kind (`ROBOTANNO 180521`).
    return isinstance(message, Unknown) and bool(message.text.strip())
