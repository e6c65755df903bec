"""Mode changes as protocol.md section 2 requires them: stop first where needed, through idle, confirmed."""

from __future__ import annotations

import time
from typing import TYPE_CHECKING

from app.device import conventions, protocol
from app.device.jobs import Job, JobFailed
from app.device.link import Link, Origin
from app.device.messages import ControlByte, Mode
from app.findings import Text

if TYPE_CHECKING:
    from app.device.session import Session

# How long a mode may take to show itself: run/homing decelerate after 0x30; reset drives home.
_LEAVE_TIMEOUT_S = 10.0
_RESET_TIMEOUT_S = 120.0
_RETRY_S = 0.2
_FILE_SILENCE_S = 0.3


def change_mode(session: Session, job: Job, target: Mode) -> Mode:
    """Bring the controller to `target` and confirm it; returns the mode reached, raises JobFailed."""
    current = session.mode if session.mode is Mode.FILE else session.ask_mode(job)
    if current is None:
        raise JobFailed(
            Text(
                "the controller does not answer 0x05: check the cable and that it is powered",
                "控制器不应答 0x05：请检查串口线和电源",
            )
        )
    if current is target:
        return current
    if current is not Mode.IDLE:
        _leave(session, job, current)
    if target is Mode.IDLE:
        return Mode.IDLE
    link = session.require_link()
    if target is Mode.FILE:
        session.suspend_polling(job)
        try:  # polling resumes also where the job is cancelled or fails here
            _enter_file_mode(session, job, link)
        finally:
            session.resume_polling()
        return Mode.FILE
    _send_mode_byte(job, link, ControlByte(target.value))
    # Reset may be over (and back in idle) before the first 0x05.
    wanted = {target, Mode.IDLE} if target is Mode.RESET else {target}
    reached = _await_mode(session, job, wanted, conventions.MODE_CONFIRM_TIMEOUT_S)
    if reached is None:
        raise JobFailed(
            Text(
                f"the controller did not confirm {target.name.lower()} mode",
                f"控制器没有确认进入 {target.name} 模式",
            )
        )
    return reached


def _enter_file_mode(session: Session, job: Job, link: Link) -> None:
    """0x11, confirmed by silence to 0x05. The session counts file mode from the moment 0x11 may be on its
    way: a cancel or an emergency stop during the silence (0x05 is not answered there) must find file mode
    noted, so that the stop sends no `0` (a header byte there) and the job's way out sends 0x10 (a mode
    report that does come puts the session right)."""
    job.check_cancelled()
    session.note_mode(Mode.FILE)
    try:
        _send_mode_byte(job, link, ControlByte.FILE)
        answer = session.ask_mode(job, _FILE_SILENCE_S)
    finally:
        if session.mode is Mode.FILE:
            session.note_mode(Mode.FILE)  # the 0x05 that file mode left unanswered is answered by nobody
    if answer is not None:  # file mode is silent to 0x05
        raise JobFailed(Text("the controller did not enter file mode", "控制器没有进入文件模式"))


def _leave(session: Session, job: Job, current: Mode) -> None:
    """From `current` to idle."""
    link = session.require_link()
    if current is Mode.RESET:
        if _await_mode(session, job, {Mode.IDLE}, _RESET_TIMEOUT_S) is None:
            raise JobFailed(Text("reset did not end in idle", "复位没有回到空闲模式"))
        return
    if current in (Mode.RUN, Mode.HOMING):
        # 0x10 takes effect only after a 0x30 pause, once the arm has stopped: repeat it until idle.
        link.send_urgent(protocol.control(ControlByte.STOP), Origin.USER)
        deadline = time.monotonic() + _LEAVE_TIMEOUT_S
        while time.monotonic() < deadline:
            _send_mode_byte(job, link, ControlByte.IDLE)
            if session.ask_mode(job, _RETRY_S) is Mode.IDLE:
                return
            job.check_cancelled()
        raise JobFailed(
            Text(
                f"the controller stayed in {current.name.lower()} mode after stop and 0x10",
                f"发送停止和 0x10 后控制器仍处于 {current.name} 模式",
            )
        )
    _send_mode_byte(job, link, ControlByte.IDLE)
    if current is Mode.FILE:
        session.note_mode(None)  # 0x05 answers again from here on
    if _await_mode(session, job, {Mode.IDLE}, conventions.MODE_CONFIRM_TIMEOUT_S) is None:
        raise JobFailed(
            Text(
                f"the controller did not leave {current.name.lower()} mode",
                f"控制器没有退出 {current.name} 模式",
            )
        )


def _send_mode_byte(job: Job, link: Link, byte: ControlByte) -> None:
    # An emergency stop cancels the job: a mode byte sent after it would undo its 0x10 (or start a mode).
    job.check_cancelled()
    link.send(protocol.control(byte), Origin.USER)


def _await_mode(session: Session, job: Job, wanted: set[Mode], timeout: float) -> Mode | None:
    deadline = time.monotonic() + timeout
    while True:
        mode = session.ask_mode(job, min(0.5, max(0.05, deadline - time.monotonic())))
        if mode in wanted:
            return mode
        if time.monotonic() >= deadline:
            return None
        time.sleep(_RETRY_S if mode is not None else 0)
