"""Commissioning a parameter file: back up the controller's own, show what changes, upload, prove it arrived.

Three jobs, each on the session's worker thread. `prepare_commissioning` reads the controller's INI
(idle or debug mode, twice and compared, as on connect), keeps it as a timestamped backup folder and
lists the changes by key, risky ones first. `commission` uploads the new body to INI and reads it back
byte for byte; `restore_previous` does the same with a backup's file. A failure says what failed and
what the controller holds now (ControllerFileState), found by reading INI again where the line is still
open.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from enum import Enum
from pathlib import Path
from typing import TYPE_CHECKING

from app.device import conventions
from app.device.backup import Backup, new_backup_folder, write_backup
from app.device.controller_parameters import read_parameter_body
from app.device.events import JobKind, SessionState
from app.device.file_transfer import file_mode, read_slot, write_slot
from app.device.jobs import Job, JobCancelled, JobFailed
from app.device.messages import Mode
from app.device.protocol import Slot
from app.findings import Finding, Text
from app.robot.params.document import KeyChange, ParamDocument
from app.robot.params.model import RobotParameters
from app.robot.params.risk import RiskyChange, ordered_diff
from app.robot.params.usable import UnusableParameters, usable_parameters
from app.robot.params.validate import validate

if TYPE_CHECKING:
    from app.device.session import Session

BACKUP_FOLDER_NAME = "parameter-backups"
FILE_NAME = "Parameter.ini"  # the name line of the upload, as the vendor's file names itself


def parameter_backup_folder(data_folder: Path) -> Path:
    """Where the backups of controllers' parameter files go: a folder in the user's data folder."""
    return Path(data_folder) / BACKUP_FOLDER_NAME


class ControllerFileState(Enum):
    """What the controller's INI holds after a failed upload."""

    PREVIOUS = "previous"  # the file it held before (read again and the same, or nothing was sent)
    NEW = "new"  # the file that was to be uploaded, all the same
    OTHER = "other"  # neither: a changed or partial file
    UNKNOWN = "unknown"  # it could not be read again (the connection is gone, the line disturbed)


@dataclass(frozen=True)
class Prepared:
    """The controller's file as read, its backup, and what the new file changes (risky first)."""

    current: ParamDocument
    backup: Backup
    changes: list[tuple[KeyChange, RiskyChange | None]]


@dataclass(frozen=True)
class Commissioned:
    """The parameter file the controller holds now, verified by read-back, and its typed values; when it
    was read back (seconds since the epoch)."""

    document: ParamDocument
    parameters: RobotParameters
    read_at: float


class CommissionRefused(ValueError):
    """A parameter file that must not be sent (raised at once, on the caller's thread): `text` says why
    in English and Chinese, `findings` are its R errors (empty where the reason is another)."""

    def __init__(self, text: Text, findings: tuple[Finding, ...] = ()) -> None:
        super().__init__(text.en)
        self.text = text
        self.findings = findings


class CommissionFailed(JobFailed):
    """An upload of a parameter file failed: `reason` says what failed, `state` what INI holds now (both
    in the message); `held` the bytes INI was read back as afterwards (None where it was not read)."""

    def __init__(
        self, what: Text, reason: Text, state: ControllerFileState, said: Text, held: bytes | None = None
    ) -> None:
        super().__init__(Text(f"{what.en}: {reason.en}. {said.en}", f"{what.zh}：{reason.zh}。{said.zh}"))
        self.reason = reason
        self.state = state
        self.held = held


# --- checks on the caller's thread ----------------------------------------------------------------
def wire_body(new: ParamDocument, encoding: str) -> bytes:
    """The body of `new` as it is sent to INI on a line of `encoding`: CommissionRefused for a file with R
    errors, one the model cannot read, or one that cannot be sent or read back whole."""
    errors = tuple(f for f in validate(new) if f.is_error)
    try:
        usable_parameters(new)
    except UnusableParameters as exc:
        raise CommissionRefused(
            Text(f"the parameter file has {exc.text.en}: not sent", f"参数文件有 {exc.text.zh}：未发送"),
            errors,
        ) from exc
    body = new.body_bytes()
    wire = conventions.checked_encoding(encoding)
    if body.isascii() or wire == new.encoding:
        data = body
    else:
        # The controller reads the file in the line's encoding: Chinese comments of a UTF-8 file sent as
        # they are would come back as other characters on a GBK controller.
        try:
            data = body.decode(new.encoding).encode(wire)
        except UnicodeError as exc:
            raise CommissionRefused(
                Text(
                    f"the parameter file ({new.encoding}) holds text that cannot be written in {wire}, the "
                    f"controller's encoding: not sent ({exc.reason})",
                    f"参数文件（{new.encoding}）中有无法用控制器的编码 {wire} 表示的文字："
                    f"未发送（{exc.reason}）",
                )
            ) from exc
    if b"\x18" in data:
        raise CommissionRefused(
            Text(
                "the parameter file holds byte 0x18, which would reset the controller: not sent",
                "参数文件中含有字节 0x18，会使控制器复位：未发送",
            )
        )
    most = conventions.PARAMETER_READ_MAX_BYTES
    if len(data) > most:
        raise CommissionRefused(
            Text(
                f"the parameter file has {len(data)} bytes, more than the {most} a read-back asks for: it "
                "could not be verified, so it is not sent",
                f"参数文件有 {len(data)} 字节，超过读回时请求的 {most} 字节：无法校验，因此未发送",
            )
        )
    return data


# --- the jobs ---------------------------------------------------------------------------------------
def prepare_commissioning(
    session: Session, new: ParamDocument, backup_parent: Path, firmware: str | None
) -> Job:
    """Read the controller's parameter file (idle or debug mode, twice and compared), write it as a backup
    folder `backup_parent/backup-YYYYmmdd-HHMMSS` (one entry, INI, with `firmware`), and compare: the
    job's result is Prepared. Raises CommissionRefused at once for a `new` that must not be sent."""
    wire_body(new, session.encoding)
    parent = Path(backup_parent)

    def work(job: Job) -> Prepared:
        body = read_parameter_body(session, job, (Mode.IDLE, Mode.DEBUG))  # back to debug afterwards
        made = write_backup(
            new_backup_folder(parent), {Slot.parameters(): body}, firmware, None, session.encoding
        )
        current = ParamDocument.from_bytes(body, session.encoding)
        return Prepared(current, made, ordered_diff(current, new))

    return session.submit(JobKind.READ_PARAMETERS, work)


def commission(session: Session, new: ParamDocument, previous: bytes | None = None) -> Job:
    """Upload `new` to INI and read it back byte for byte; the job's result is Commissioned. A failure is
    CommissionFailed, whose state compares INI read again with `previous` (the file it held before: the
    backup's body) and the new one. A cancel (the technician's, an emergency stop) is JobCancelled, as
    for every upload. The mode is restored afterwards. Raises CommissionRefused at once for a `new` that
    must not be sent."""
    body = wire_body(new, session.encoding)
    return session.submit(JobKind.UPLOAD, lambda job: _write(session, job, body, previous, _COMMISSION))


def restore_previous(session: Session, backup: Backup, replaced: bytes | None = None) -> Job:
    """Upload the backup's parameter file to INI the way `commission` does; the job's result is
    Commissioned. `replaced`: what INI holds now (the commissioned file), for the failure's state.
    Raises CommissionRefused at once where the backup holds no parameter file."""
    body = backup.bodies.get(Slot.parameters())
    if not body:
        raise CommissionRefused(
            Text(
                f"the backup {backup.folder} holds no parameter file",
                f"备份 {backup.folder} 中没有参数文件",
            )
        )
    return session.submit(JobKind.RESTORE, lambda job: _write(session, job, body, replaced, _RESTORE))


# --- inside a job -----------------------------------------------------------------------------------
@dataclass(frozen=True)
class _Words:
    """How a failure of one of the two uploads is told: what failed, and each state of INI."""

    failed: Text
    previous: Text
    new: Text
    other: Text


_COMMISSION = _Words(
    Text("the parameter file was not commissioned", "参数文件未能下发"),
    Text("The controller still holds its previous parameter file", "控制器仍保存着原来的参数文件"),
    Text(
        "The controller holds the new parameter file all the same (read again twice, the same)",
        "控制器仍然保存了新的参数文件（重新读取两次，结果一致）",
    ),
    Text(
        "The controller holds a parameter file that is neither its previous one nor the new one: upload "
        "again, or restore the previous one",
        "控制器保存的参数文件既不是原来的，也不是新的：请重新上传，或恢复原来的参数文件",
    ),
)
_RESTORE = _Words(
    Text("the previous parameter file was not restored", "未能恢复原来的参数文件"),
    Text(
        "The controller still holds the file it held before the restore", "控制器仍保存着恢复之前的参数文件"
    ),
    Text(
        "The controller holds the backup's parameter file all the same (read again twice, the same)",
        "控制器仍然保存了备份中的参数文件（重新读取两次，结果一致）",
    ),
    Text(
        "The controller holds a parameter file that is neither the backup's nor the one it held before: "
        "restore again",
        "控制器保存的参数文件既不是备份中的，也不是恢复之前的：请再次恢复",
    ),
)
_OTHER_THAN_NEW = Text(
    "The controller holds a parameter file other than the one sent: upload it again",
    "控制器保存的参数文件与发送的不同：请重新上传",
)
_NOTHING_SENT = Text(" (nothing was sent)", "（未发送任何内容）")
_CONNECTION_GONE = Text(
    "What it holds now is not known: check the controller's parameter file once the connection is back",
    "控制器现在保存的内容未知：连接恢复后请检查控制器的参数文件",
)
_LOST = Text("the connection was lost", "连接中断")


def _write(session: Session, job: Job, body: bytes, previous: bytes | None, words: _Words) -> Commissioned:
    started = False
    try:
        with file_mode(session, job):
            started = True
            write_slot(session, job, Slot.parameters(), FILE_NAME, body, verify=True)
    except JobCancelled as exc:
        if session.state is not SessionState.LOST:
            raise
        raise CommissionFailed(words.failed, _LOST, ControllerFileState.UNKNOWN, _CONNECTION_GONE) from exc
    except JobFailed as exc:
        if not started:  # refused before file mode was reached (a program running, no answer)
            said = Text(words.previous.en + _NOTHING_SENT.en, words.previous.zh + _NOTHING_SENT.zh)
            raise CommissionFailed(words.failed, exc.text, ControllerFileState.PREVIOUS, said) from exc
        state, said, held = _state_now(session, job, body, previous, words)
        raise CommissionFailed(words.failed, exc.text, state, said, held) from exc
    document = ParamDocument.from_bytes(body, session.encoding)
    try:
        parameters = usable_parameters(document)
    except UnusableParameters as exc:  # a backup's file may be one the model cannot read
        said = Text(
            "The controller holds the file sent (verified by read-back)",
            "控制器已保存发送的文件（已读回校验）",
        )
        reason = Text(f"the file has {exc.text.en}", f"该文件有 {exc.text.zh}")
        raise CommissionFailed(words.failed, reason, ControllerFileState.NEW, said, body) from exc
    return Commissioned(document, parameters, time.time())


def _state_now(
    session: Session, job: Job, body: bytes, previous: bytes | None, words: _Words
) -> tuple[ControllerFileState, Text, bytes | None]:
    """After a failure: INI read again, twice and compared (a disturbed line is what may have failed the
    upload, and one read could be disturbed the same way), and named against the new and the previous."""
    if not session.state.is_open or job.halted:
        return ControllerFileState.UNKNOWN, _CONNECTION_GONE, None
    try:
        held = read_slot(session, job, Slot.parameters(), conventions.PARAMETER_READ_MAX_BYTES, twice=True)
    except (JobFailed, JobCancelled) as exc:
        if not session.state.is_open:
            return ControllerFileState.UNKNOWN, _CONNECTION_GONE, None
        said = Text(
            f"What it holds now is not known: reading it again failed ({exc.text.en}); read the "
            "controller's parameter file again once the line is sound",
            f"控制器现在保存的内容未知：重新读取失败（{exc.text.zh}）；线路正常后请重新读取控制器的参数文件",
        )
        return ControllerFileState.UNKNOWN, said, None
    if held == body:
        return ControllerFileState.NEW, words.new, held
    if previous is not None and held == previous:
        return ControllerFileState.PREVIOUS, words.previous, held
    return ControllerFileState.OTHER, words.other if previous is not None else _OTHER_THAN_NEW, held
