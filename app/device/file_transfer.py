"""Uploads to a controller slot and read-backs, as jobs: progress, cancel, and verification by read-back.

A slot is never left half-written by us: a cancelled upload stops sending, and the controller drops the
incomplete body after its timeout with `ERR timeout`, keeping what the slot held before. Every transfer
enters file mode for the technician and afterwards returns to the mode it found (idle or debug); it is
refused at once while a program runs or homes, since entering file mode would stop it.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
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
_SEND_TIMEOUT_S = 5.0  # a request of a few bytes that has not left the link by then: the port is stuck


@dataclass(frozen=True, slots=True)
class ReadTimings:
    """When a read-back is taken as over: `empty_s` with no byte at all after the request has gone out
    (an empty slot sends nothing), `end_s` with no further byte after the last one."""

    empty_s: float
    end_s: float


# One slot read on its own: patient (a slow controller costs nothing but time).
SINGLE_READ = ReadTimings(conventions.FILE_TIMEOUT_S, _READ_QUIET_S)
# Many slots in a row (backup, read all): 121 slots at 2 s each would take four minutes. The least: a
# controller that answers later gets longer ones (`batch_timings`).
BATCH_READ = ReadTimings(conventions.READ_EMPTY_QUIET_S, conventions.READ_END_QUIET_S)
_BATCH_MARGIN = 3.0  # a batch waits this many times the delay the parameter file's answer took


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
    restore_mode: bool = True,
) -> Job:
    """Upload `body` to `slot`. The job's result is an UploadResult; progress counts bytes of the message.
    Afterwards the controller is brought back to the mode it was in (idle or debug) where `restore_mode`,
    else left in idle; `leave_file_mode=False` keeps it in file mode."""
    encoding = session.encoding
    # Raises ValueError at once, on the caller's thread, for a body that must not be sent.
    protocol.upload(slot, name, body, encoding)

    def work(job: Job) -> UploadResult:
        with file_mode(session, job, restore_mode=restore_mode, leave=leave_file_mode):
            return write_slot(session, job, slot, name, body, verify=verify)

    return session.submit(JobKind.UPLOAD, work)


def write_slot(
    session: Session,
    job: Job,
    slot: Slot,
    name: str,
    body: str | bytes,
    *,
    verify: bool = True,
    progress: Callable[[int, int], None] | None = None,
) -> UploadResult:
    """Inside a job, in file mode (`file_mode`): send `body` to `slot`, wait for its OK and, with `verify`,
    read it back and compare byte for byte. `progress(done, total)` counts bytes of the message (default:
    the job's progress)."""
    data = protocol.upload(slot, name, body, session.encoding)
    body_bytes = protocol.upload_body(body, session.encoding)
    try:
        return _send(session, job, slot, data, body_bytes, verify, progress)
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


def _send(
    session: Session,
    job: Job,
    slot: Slot,
    data: bytes,
    body_bytes: bytes,
    verify: bool,
    progress: Callable[[int, int], None] | None,
) -> UploadResult:
    report = progress if progress is not None else lambda done, total: session.progress(job, done, total)
    link = session.require_link()
    mark = session.log.mark()
    ticket = link.send(data, Origin.UPLOAD)
    _follow(session, job, ticket, len(data), mark, report)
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
        # One byte more than sent: a slot that kept a longer file (an OK for a write that did not happen)
        # whose start is the new body, the old file less its last lines, must not pass.
        back = _read(session, job, slot, len(body_bytes) + 1, SINGLE_READ, _no_progress)
        if back != body_bytes:
            raise VerifyFailed(slot, body_bytes, back)
        verified = True
    return UploadResult(slot, len(data), verified)


class VerifyFailed(JobFailed):
    """The read-back differs from what was sent: both are kept, for a diff."""

    def __init__(self, slot: Slot, sent: bytes, back: bytes) -> None:
        if len(back) > len(sent):  # read one byte beyond what was sent: it holds more, how much is not known
            text = Text(
                f"verification failed: {slot} holds more than the {len(sent)} bytes sent",
                f"校验失败：{slot} 中的内容多于发送的 {len(sent)} 字节",
            )
        else:
            text = Text(
                f"verification failed: {slot} holds {len(back)} bytes that differ from the {len(sent)} sent",
                f"校验失败：{slot} 中的 {len(back)} 字节与发送的 {len(sent)} 字节不一致",
            )
        super().__init__(text)
        self.slot = slot
        self.sent = sent
        self.back = back


def read_back(
    session: Session, slot: Slot, n: int, *, leave_file_mode: bool = True, restore_mode: bool = True
) -> Job:
    """Read up to `n` bytes of a slot's stored body; the job's result is the bytes. The mode is restored
    afterwards as by `upload`."""

    return session.submit(
        JobKind.READ_BACK,
        lambda job: read_slot(session, job, slot, n, leave_file_mode, restore_mode=restore_mode),
    )


def read_slots(session: Session, slots: list[Slot], n: int, *, restore_mode: bool = True) -> Job:
    """Read every slot of `slots` (up to `n` bytes each) in one visit to file mode, with batch timings
    (an empty slot costs `conventions.READ_EMPTY_QUIET_S`); the job's result is a dict slot -> bytes (b""
    for an empty slot). Progress counts slots, each report naming the slot being read."""

    def work(job: Job) -> dict[Slot, bytes]:
        out: dict[Slot, bytes] = {}
        with file_mode(session, job, restore_mode=restore_mode):
            timings = batch_timings(session, job)
            for i, slot in enumerate(slots):
                session.progress(job, i, len(slots), slot.wire_name)
                out[slot] = read_in_file_mode(session, job, slot, n, timings, byte_progress=False)
            if slots:
                expect_quiet_after(session, job, slots[-1], timings)
            session.progress(job, len(slots), len(slots))
        return out

    return session.submit(JobKind.READ_BACK, work)


def read_slot(
    session: Session,
    job: Job,
    slot: Slot,
    n: int,
    leave_file_mode: bool = True,
    *,
    twice: bool = False,
    restore_mode: bool = True,
) -> bytes:
    """Inside a job: file mode, up to `n` bytes of `slot`, then the mode before again (unless told
    otherwise). `twice`: read it a second time and fail where the two differ (a byte lost or changed on
    the line)."""
    with file_mode(session, job, restore_mode=restore_mode, leave=leave_file_mode):
        return read_in_file_mode(session, job, slot, n, SINGLE_READ, twice=twice)


def read_in_file_mode(
    session: Session,
    job: Job,
    slot: Slot,
    n: int,
    timings: ReadTimings = SINGLE_READ,
    *,
    twice: bool = False,
    byte_progress: bool = True,
) -> bytes:
    """Inside a job, in file mode: up to `n` bytes of `slot` (see `read_slot`). `byte_progress`: the job's
    progress counts the bytes of this read (off where the job counts slots)."""
    report = None if byte_progress else _no_progress
    body = _read(session, job, slot, n, timings, report)
    if twice:
        again = _read(session, job, slot, n, timings, report)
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


def batch_timings(session: Session, job: Job) -> ReadTimings:
    """Inside a job, in file mode: the quiet times for reading many slots of this controller. With the
    fixed BATCH_READ, a controller whose answer starts later would have each slot taken as empty and its
    late bytes read as the next slot's (a program shown, backed up and restored under another slot). So
    the parameter file, never empty on a controller, is read patiently first and the delay to its first
    byte measured: a batch waits `_BATCH_MARGIN` times that, at least BATCH_READ. A controller that sends
    no parameter file gets the patient single-read timings."""
    delays: list[float] = []
    _read(
        session,
        job,
        Slot.parameters(),
        conventions.PARAMETER_READ_MAX_BYTES,
        SINGLE_READ,
        _no_progress,
        delays,
    )
    if not delays:
        return SINGLE_READ
    wait = _BATCH_MARGIN * delays[0]
    return ReadTimings(max(BATCH_READ.empty_s, wait), max(BATCH_READ.end_s, wait))


def expect_quiet_after(session: Session, job: Job, last: Slot, timings: ReadTimings) -> None:
    """Inside a job, after the last slot of a batch read with `timings`: one more quiet period, in which no
    byte may come. A slot's answer that came later than the batch waited was taken as an empty slot (or
    as the next slot's bytes); where that happened at the last slot, its bytes arrive now: JobFailed
    naming it, rather than a backup that holds nothing for a slot that has a program."""
    session.expect_raw(conventions.SLOT_READ_MAX_BYTES)  # as raw bytes: a body need not end in CR LF
    try:
        mark = session.log.mark()
        if session.wait_for(job, lambda m: isinstance(m, RawData), mark, timings.empty_s) is None:
            return
        stray = sum(len(m.data) for _, m in session.log.since(mark) if isinstance(m, RawData))
    finally:
        session.end_raw()
    wait = timings.empty_s
    raise JobFailed(
        Text(
            f"{stray} more byte(s) came from the controller after {last} (the last slot read) had been taken "
            f"as complete: an answer came later than this batch waits ({wait:.2f} s), so a slot may have "
            "been read as empty or given another slot's bytes; retry",
            f"{last}（最后读取的文件槽）读取完毕后，控制器又发来 {stray} 字节：有应答晚于本次批量读取的"
            f"等待时间（{wait:.2f} 秒），某个文件槽可能被读成空的或得到了其他文件槽的内容；请重试",
        )
    )


@contextmanager
def file_mode(session: Session, job: Job, *, restore_mode: bool = True, leave: bool = True) -> Iterator[Mode]:
    """Inside a job: file mode for the block, then back to the mode found before it (idle or debug) where
    `restore_mode`, else idle; `leave=False` stays in file mode. Yields the mode found. Refused at once
    (JobFailed) in run or homing mode: entering file mode would stop the program."""
    before = _mode_before(session, job)
    try:
        # Inside: a cancel or a stop while 0x11 waits for its confirmation leaves the controller in file
        # mode, which the way out leaves (nothing is sent where the session knows another mode).
        change_mode(session, job, Mode.FILE)
        yield before
    finally:
        if leave:
            _leave_file_mode(session, job, before if restore_mode else Mode.IDLE)


def _mode_before(session: Session, job: Job) -> Mode:
    mode = session.mode if session.mode is Mode.FILE else session.ask_mode(job)
    if mode is None:
        raise JobFailed(
            Text(
                "the controller does not answer 0x05: check the cable and that it is powered",
                "控制器不应答 0x05：请检查串口线和电源",
            )
        )
    if mode in (Mode.RUN, Mode.HOMING):
        what = "running a program" if mode is Mode.RUN else "homing"
        zh = "正在运行程序" if mode is Mode.RUN else "正在回零"
        raise JobFailed(
            Text(
                f"the controller is {what} ({mode.name.lower()} mode): a file transfer needs file mode, and "
                "entering it would stop the program. Stop it first (or wait for the end), then retry",
                f"控制器{zh}（{mode.name} 模式）：文件传输需要文件模式，进入文件模式会停止程序。"
                "请先停止（或等待结束）后重试",
            )
        )
    # Reset drives home and ends in idle by itself (change_mode waits for it): idle is what to go back to.
    return Mode.IDLE if mode is Mode.RESET else mode


def _no_progress(done: int, total: int) -> None:
    pass


def _is_file_reply(message: Message) -> bool:
    return isinstance(message, Ok | ErrorReply)


def _follow(
    session: Session, job: Job, ticket: int, total: int, mark: int, report: Callable[[int, int], None]
) -> None:
    """Report progress while the link writes the message; cancel stops the rest of it."""
    link = session.require_link()
    while not link.wait_sent(ticket, _PROGRESS_EVERY_S):
        report(link.sent_bytes(ticket), total)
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
    report(total, total)


def _read(
    session: Session,
    job: Job,
    slot: Slot,
    n: int,
    timings: ReadTimings,
    report: Callable[[int, int], None] | None = None,
    first_byte_delays: list[float] | None = None,
) -> bytes:
    """`WR=…,n` and the bytes that answer it: over `timings.empty_s` after the request has gone out with
    none come (an empty slot), or `timings.end_s` after the last one (min(n, stored length) bytes). The
    seconds from the request's leaving to its first byte are appended to `first_byte_delays`."""
    if report is None:
        report = lambda done, total: session.progress(job, done, total)  # noqa: E731
    link = session.require_link()
    chunks: list[bytes] = []
    got = 0
    session.expect_raw(n)
    try:
        mark = session.log.mark()
        ticket = link.send(protocol.read_back(slot, n), Origin.UPLOAD)
        # The quiet time counts from when the request has left: a queue ahead of it is not the slot's.
        if not link.wait_sent(ticket, _SEND_TIMEOUT_S):
            raise JobFailed(
                Text(f"the request to read {slot} could not be sent", f"无法发送读取 {slot} 的请求")
            )
        job.check_cancelled()
        sent_at = time.monotonic()
        while got < n:
            quiet = timings.end_s if got else timings.empty_s
            if session.wait_for(job, lambda m: isinstance(m, RawData), mark, quiet) is None:
                break  # nothing (an empty slot) or no more: a shorter file has simply ended
            if first_byte_delays is not None and not got:
                first_byte_delays.append(time.monotonic() - sent_at)
            for seq, message in session.log.since(mark):
                mark = seq
                if isinstance(message, RawData):
                    chunks.append(message.data)
                    got += len(message.data)
            report(got, n)
        return b"".join(chunks)
    finally:
        session.end_raw()


def _leave_file_mode(session: Session, job: Job, back_to: Mode) -> None:
    """0x10, and 0x14 after it where debug mode is to be restored (also after the technician's cancel).
    Not after an emergency stop (the job is then halted): a mode byte sent after its 0x10 would undo it."""
    link = session.link
    if link is None or session.mode is not Mode.FILE:
        return
    if back_to is Mode.FILE and not job.cancelled:
        return  # it was in file mode before the job (a mode change, or a transfer told to stay there)
    link.send(protocol.control(ControlByte.IDLE), Origin.UPLOAD)
    session.note_mode(None)  # polling resumes and learns the mode
    if back_to is Mode.DEBUG and not job.halted and session.state.is_open:
        ticket = link.send(protocol.control(ControlByte.DEBUG), Origin.UPLOAD)
        # A stop that came between the check and the send: its discard of the queue may have missed it.
        if job.halted:
            link.cancel(ticket)
