"""Uploads to a controller slot and read-backs, as jobs: progress, cancel, and verification by read-back.

A slot is never left half-written by us: a cancelled upload stops sending, and the controller drops the
incomplete body after its timeout with `ERR timeout`, keeping what the slot held before.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import TYPE_CHECKING

from app.device import conventions, protocol
from app.device.events import JobKind, SessionState
from app.device.jobs import Job, JobCancelled, JobFailed
from app.device.link import Origin
from app.device.messages import ControlByte, ErrorReply, Message, Mode, Ok, RawData
from app.device.mode_change import change_mode
from app.device.protocol import Slot
from app.findings import Text

if TYPE_CHECKING:
    from app.device.session import Session

_READ_QUIET_S = 0.5  # a read-back has ended when nothing more arrives for this long
_PROGRESS_EVERY_S = 0.05


class VerificationFailed(JobFailed):
    """The read-back differs from what was sent; both are kept, for a diff."""

    def __init__(self, message: Text, sent: bytes, received: bytes) -> None:
        super().__init__(message)
        self.sent = sent
        self.received = received


@dataclass(frozen=True, slots=True)
class UploadResult:
    slot: Slot
    bytes_sent: int
    verified: bool


def upload(
    session: Session,
    slot: Slot,
    name: str,
    body: str | bytes,
    *,
    verify: bool = True,
    leave_file_mode: bool = True,
) -> Job:
    """Upload `body` to `slot`. The job's result is an UploadResult; progress counts bytes of the message."""
    encoding = session.encoding
    # Raises ValueError at once, on the caller's thread, for a body that must not be sent.
    data = protocol.upload(slot, name, body, encoding)
    body_bytes = protocol.upload_body(body, encoding)

    def work(job: Job) -> UploadResult:
        try:
            return send(job)
        except JobCancelled:
            if session.state is not SessionState.LOST:
                raise
            # The loss cancelled the job: say what happened, not that someone cancelled it.
            raise JobFailed(
                Text(
                    f"the connection was lost during the upload to {slot}: upload again once it is back",
                    f"上传到 {slot} 时连接中断：连接恢复后请重新上传",
                )
            ) from None

    def send(job: Job) -> UploadResult:
        change_mode(session, job, Mode.FILE)
        try:
            link = session.require_link()
            mark = session.log.mark()
            ticket = link.send(data, Origin.UPLOAD)
            _follow(session, job, ticket, len(data), mark)
            reply = session.wait_for(job, _is_file_reply, mark, conventions.FILE_TIMEOUT_S + 1.0)
            if reply is None:
                raise JobFailed(
                    Text(
                        f"no answer after uploading {slot}: the controller did not say OK",
                        f"上传 {slot} 后没有应答：控制器没有回复 OK",
                    )
                )
            if isinstance(reply, ErrorReply):
                raise JobFailed(
                    Text(
                        f"the controller refused the upload to {slot}: ERR {reply.detail}",
                        f"控制器拒绝了上传到 {slot}：ERR {reply.detail}",
                    )
                )
            verified = False
            if verify:
                back = _read(session, job, slot, len(body_bytes))
                if back != body_bytes:
                    raise VerificationFailed(
                        Text(
                            f"verification failed: {slot} holds {len(back)} bytes that differ from the "
                            f"{len(body_bytes)} sent",
                            f"校验失败：{slot} 中的 {len(back)} 字节与发送的 {len(body_bytes)} 字节不一致",
                        ),
                        body_bytes,
                        back,
                    )
                verified = True
            return UploadResult(slot, len(data), verified)
        finally:
            if leave_file_mode:
                _leave_file_mode(session)

    return session.submit(JobKind.UPLOAD, work)


def read_back(session: Session, slot: Slot, n: int, *, leave_file_mode: bool = True) -> Job:
    """Read up to `n` bytes of a slot's stored body; the job's result is the bytes."""

    return session.submit(JobKind.READ_BACK, lambda job: read_slot(session, job, slot, n, leave_file_mode))


def read_slot(
    session: Session, job: Job, slot: Slot, n: int, leave_file_mode: bool = True, *, twice: bool = False
) -> bytes:
    """Inside a job: file mode, up to `n` bytes of `slot`, then idle again (unless told otherwise). `twice`:
    read it a second time and fail where the two differ (a byte lost or changed on the line)."""
    change_mode(session, job, Mode.FILE)
    try:
        body = _read(session, job, slot, n)
        if twice:
            again = _read(session, job, slot, n)
            if again != body:
                raise JobFailed(
                    Text(
                        f"two reads of {slot} differ ({len(body)} and {len(again)} bytes): the line is "
                        "disturbed (cable, shield, baud rate); retry",
                        f"两次读取 {slot} 的结果不同（{len(body)} 与 {len(again)} 字节）：通信线路受到干扰"
                        "（串口线、屏蔽、波特率）；请重试",
                    )
                )
        return body
    finally:
        if leave_file_mode:
            _leave_file_mode(session)


def _is_file_reply(message: Message) -> bool:
    return isinstance(message, Ok | ErrorReply)


def _follow(session: Session, job: Job, ticket: int, total: int, mark: int) -> None:
    """Report progress while the link writes the message; cancel stops the rest of it."""
    link = session.require_link()
    while not link.wait_sent(ticket, _PROGRESS_EVERY_S):
        session.progress(job, link.sent_bytes(ticket), total)
        if job.cancelled:
            link.cancel(ticket)
            # The controller drops the incomplete body after its timeout and keeps the old slot. Until
            # then every byte it gets is a body byte: a 0x10 (or a poll) sent sooner would not leave file
            # mode, and would keep the transfer alive. So file mode is left once its ERR has come.
            session.log.wait_for(
                _is_file_reply, mark, conventions.FILE_TIMEOUT_S + 1.0, lambda: not link.is_open
            )
            raise JobCancelled(
                Text("upload cancelled: the slot keeps what it held before", "上传已取消：文件槽保持原有内容")
            )
    session.progress(job, total, total)


def _read(session: Session, job: Job, slot: Slot, n: int) -> bytes:
    link = session.require_link()
    chunks: list[bytes] = []
    got = 0
    session.expect_raw(n)
    try:
        mark = session.log.mark()
        link.send(protocol.read_back(slot, n), Origin.UPLOAD)
        deadline = time.monotonic() + conventions.FILE_TIMEOUT_S
        while got < n:
            if session.wait_for(job, lambda m: isinstance(m, RawData), mark, _READ_QUIET_S) is None:
                if got or time.monotonic() > deadline:
                    break  # min(n, stored length) bytes: a shorter file has simply ended
                continue
            for seq, message in session.log.since(mark):
                mark = seq
                if isinstance(message, RawData):
                    chunks.append(message.data)
                    got += len(message.data)
            session.progress(job, got, n)
        return b"".join(chunks)
    finally:
        session.end_raw()


def _leave_file_mode(session: Session) -> None:
    link = session.link
    if link is not None and session.mode is Mode.FILE:
        link.send(protocol.control(ControlByte.IDLE), Origin.UPLOAD)
        session.note_mode(None)  # polling resumes and learns the mode
