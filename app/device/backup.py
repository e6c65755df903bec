"""Backups of a controller (parameter file, homing file, every non-empty run slot) and restoring from them.

A backup is a folder `backup-YYYYmmdd-HHMMSS` holding each body exactly as the controller sent it and a
`manifest.json` (date, firmware line, application version, encoding, and per slot: name where this PC
knows it, length, sha256, file name). `T_0` is also the run file `ST`: it is one slot, read once.
A restore writes only the slots it is given, each verified by read-back, and stops at the first failure.
"""

from __future__ import annotations

import difflib
import json
import time
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path
from typing import TYPE_CHECKING

from app import __version__
from app.device import conventions
from app.device.events import JobKind
from app.device.file_transfer import (
    batch_timings,
    expect_quiet_after,
    file_mode,
    read_in_file_mode,
    write_slot,
)
from app.device.jobs import Job, JobFailed
from app.device.protocol import Slot, SlotKind
from app.device.slot_records import SlotRecords, content_hash
from app.findings import Text
from app.robot.params.atomic_file import write_atomic

if TYPE_CHECKING:
    from app.device.session import Session

MANIFEST = "manifest.json"
FORMAT = 1
FOLDER_PREFIX = "backup-"


def backup_slots() -> tuple[Slot, ...]:
    """What a backup reads, in this order: INI, oq, T_0 … T_120."""
    return (Slot.parameters(), Slot.homing(), *(Slot.run(k) for k in conventions.RUN_SLOTS))


@dataclass(frozen=True, slots=True)
class BackupEntry:
    """One slot in a backup. An empty slot has length 0 and no file."""

    slot: Slot
    name: str | None
    length: int
    sha256: str
    file: str | None

    @property
    def empty(self) -> bool:
        return self.file is None


@dataclass(frozen=True, slots=True)
class Backup:
    """A backup folder as loaded (and checked against its manifest); `bodies` holds every non-empty slot."""

    folder: Path
    created: str  # ISO 8601, local time with offset
    firmware: str | None
    app_version: str
    encoding: str
    entries: tuple[BackupEntry, ...]
    bodies: dict[Slot, bytes]
    seconds: float | None = None  # how long the backup took, where it was just made

    def entry(self, slot: Slot) -> BackupEntry | None:
        return next((e for e in self.entries if e.slot == slot), None)

    @property
    def stored(self) -> tuple[BackupEntry, ...]:
        """The non-empty entries: the ones a restore can write."""
        return tuple(e for e in self.entries if not e.empty)


@dataclass(frozen=True, slots=True)
class RestoreItem:
    """One slot a restore could write: its bytes in the backup and on the controller (None: not read),
    whether they differ, and a unified diff of their lines (decoded with the session's encoding)."""

    slot: Slot
    name: str | None
    backup_bytes: bytes
    controller_bytes: bytes | None
    changed: bool
    diff: str


@dataclass(frozen=True, slots=True)
class RestoreResult:
    written: tuple[Slot, ...]  # each verified by read-back


class BackupError(Exception):
    """A backup folder that cannot be used: the message names the file at fault."""

    def __init__(self, text: Text) -> None:
        super().__init__(text.en)
        self.text = text


class RestoreFailed(JobFailed):
    """A restore stopped at `slot`; `written` were written (and verified) before it, the rest were not."""

    def __init__(self, slot: Slot, reason: Text, written: tuple[Slot, ...], not_written: tuple[Slot, ...]):
        done_en = ", ".join(map(str, written)) or "none"
        done_zh = "、".join(map(str, written)) or "无"
        left_en = ", ".join(map(str, not_written)) or "none"
        left_zh = "、".join(map(str, not_written)) or "无"
        super().__init__(
            Text(
                f"restore stopped at {slot}: {reason.en}. Written and verified: {done_en}; "
                f"not written: {left_en}",
                f"恢复在 {slot} 处停止：{reason.zh}。已写入并校验：{done_zh}；未写入：{left_zh}",
            )
        )
        self.slot = slot
        self.written = written
        self.not_written = not_written


# --- backup -------------------------------------------------------------------------------------
def backup(
    session: Session,
    folder: Path,
    firmware: str | None,
    records: SlotRecords | None,
) -> Job:
    """Read INI (twice, compared, as the parameter reader does), oq and T_0 … T_120 into a new folder
    `folder/backup-YYYYmmdd-HHMMSS` with its manifest; the job's result is the Backup. Progress counts
    slots read of all, each report naming the slot (JobProgress.detail). Names come from `records`,
    which notes each slot read. The mode is restored afterwards (file_transfer.file_mode)."""
    folder = Path(folder)

    def work(job: Job) -> Backup:
        start = time.monotonic()
        slots = backup_slots()
        bodies: dict[Slot, bytes] = {}
        with file_mode(session, job):
            timings = batch_timings(session, job)
            for i, slot in enumerate(slots):
                session.progress(job, i, len(slots), slot.wire_name)
                if slot.kind is SlotKind.PARAMETERS:
                    n, twice = conventions.PARAMETER_READ_MAX_BYTES, True
                else:
                    n, twice = conventions.SLOT_READ_MAX_BYTES, False
                bodies[slot] = read_in_file_mode(
                    session, job, slot, n, timings, twice=twice, byte_progress=False
                )
            expect_quiet_after(session, job, slots[-1], timings)
            session.progress(job, len(slots), len(slots))
        target = new_backup_folder(folder)
        made = write_backup(target, bodies, firmware, records, session.encoding)
        if records is not None:
            for slot, body in bodies.items():
                if body:
                    records.note_read(slot, body)
        return Backup(
            made.folder,
            made.created,
            made.firmware,
            made.app_version,
            made.encoding,
            made.entries,
            made.bodies,
            time.monotonic() - start,
        )

    return session.submit(JobKind.BACKUP, work)


def new_backup_folder(parent: Path) -> Path:
    """A name for a new backup folder in `parent`: `backup-YYYYmmdd-HHMMSS` (local time), not yet taken."""
    stamp = datetime.now().strftime("%Y%m%d-%H%M%S")
    target = parent / f"{FOLDER_PREFIX}{stamp}"
    n = 2
    while target.exists():  # two backups within one second
        target = parent / f"{FOLDER_PREFIX}{stamp}-{n}"
        n += 1
    return target


def _file_name(slot: Slot) -> str:
    if slot.kind is SlotKind.PARAMETERS:
        return "Parameter.ini"
    return f"{slot.wire_name}.txt"


def write_backup(
    target: Path,
    bodies: dict[Slot, bytes],
    firmware: str | None,
    records: SlotRecords | None,
    encoding: str,
) -> Backup:
    """Write `bodies` (b"" for an empty slot) and the manifest into the new folder `target`."""
    try:
        target.mkdir(parents=True, exist_ok=False)
    except OSError as exc:
        raise JobFailed(
            Text(f"cannot make the backup folder {target}: {exc}", f"无法创建备份文件夹 {target}：{exc}")
        ) from exc
    created = datetime.now().astimezone().isoformat(timespec="seconds")
    entries: list[BackupEntry] = []
    for slot, body in bodies.items():
        record = records.get(slot) if records is not None else None
        sha = content_hash(body)
        name = record.name if record is not None and record.sha256 == sha else None
        file = _file_name(slot) if body else None
        if file is not None:
            try:
                write_atomic(target / file, body, keep_backup=False)
            except OSError as exc:
                raise JobFailed(
                    Text(f"cannot write {target / file}: {exc}", f"无法写入 {target / file}：{exc}")
                ) from exc
        entries.append(BackupEntry(slot, name, len(body), sha, file))
    manifest = {
        "format": FORMAT,
        "created": created,
        "firmware": firmware,
        "app_version": __version__,
        "encoding": encoding,
        "entries": [
            {
                "slot": e.slot.wire_name,
                "name": e.name,
                "length": e.length,
                "sha256": e.sha256,
                "file": e.file,
                "empty": e.empty,
            }
            for e in entries
        ],
    }
    text = json.dumps(manifest, indent=1, ensure_ascii=False).encode("utf-8")
    write_atomic(target / MANIFEST, text, keep_backup=False)
    return Backup(
        target,
        created,
        firmware,
        __version__,
        encoding,
        tuple(entries),
        {slot: body for slot, body in bodies.items() if body},
    )


# --- loading ------------------------------------------------------------------------------------
def load_backup(folder: Path) -> Backup:
    """The backup in `folder`, each file checked against the manifest: BackupError naming the file that
    is missing or changed (or the manifest where it cannot be read)."""
    folder = Path(folder)
    path = folder / MANIFEST
    try:
        data = json.loads(path.read_bytes().decode("utf-8"))
    except FileNotFoundError:
        raise BackupError(
            Text(
                f"{path} is missing: {folder} is not a backup folder", f"缺少 {path}：{folder} 不是备份文件夹"
            )
        ) from None
    except (OSError, ValueError) as exc:
        raise BackupError(Text(f"{path} cannot be read: {exc}", f"无法读取 {path}：{exc}")) from exc
    try:
        entries = _entries(data)
        created, firmware = str(data["created"]), data.get("firmware")
        app_version, encoding = str(data.get("app_version", "")), str(data.get("encoding", "gbk"))
        conventions.checked_encoding(encoding)
        if firmware is not None and not isinstance(firmware, str):
            raise ValueError(f"firmware must be text, not {firmware!r}")
    except (KeyError, TypeError, ValueError) as exc:
        raise BackupError(
            Text(f"{path} is not a valid backup manifest: {exc}", f"{path} 不是有效的备份清单：{exc}")
        ) from exc
    bodies: dict[Slot, bytes] = {}
    for entry in entries:
        if entry.file is None:
            continue
        file = folder / entry.file
        try:
            body = file.read_bytes()
        except OSError as exc:
            raise BackupError(
                Text(
                    f"{file} ({entry.slot}) is missing from the backup: {exc.strerror or exc}",
                    f"备份中缺少 {file}（{entry.slot}）：{exc.strerror or exc}",
                )
            ) from exc
        if len(body) != entry.length or content_hash(body) != entry.sha256:
            raise BackupError(
                Text(
                    f"{file} ({entry.slot}) was changed since the backup: {len(body)} bytes, the manifest "
                    f"says {entry.length} with another hash",
                    f"{file}（{entry.slot}）在备份后被修改：{len(body)} 字节，"
                    f"清单记录为 {entry.length} 字节且哈希不同",
                )
            )
        bodies[entry.slot] = body
    return Backup(folder, created, firmware, app_version, encoding, entries, bodies)


def _entries(data: object) -> tuple[BackupEntry, ...]:
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise ValueError(f"not a backup manifest of format {FORMAT}")
    out: list[BackupEntry] = []
    seen: set[Slot] = set()
    for item in data["entries"]:
        slot = Slot.parse(str(item["slot"]))
        if slot in seen:
            raise ValueError(f"slot {slot} listed twice")
        seen.add(slot)
        length, sha, file, name = item["length"], item["sha256"], item.get("file"), item.get("name")
        if not isinstance(length, int) or isinstance(length, bool) or length < 0:
            raise ValueError(f"bad length {length!r} for {slot}")
        if not isinstance(sha, str) or len(sha) != 64:
            raise ValueError(f"bad sha256 for {slot}")
        if file is not None and (not isinstance(file, str) or Path(file).name != file or file == MANIFEST):
            raise ValueError(f"bad file name {file!r} for {slot}")
        if (file is None) != (length == 0):
            raise ValueError(f"{slot}: a file is listed exactly for a non-empty slot")
        if name is not None and not isinstance(name, str):
            raise ValueError(f"bad name {name!r} for {slot}")
        out.append(BackupEntry(slot, name, length, sha, file))
    return tuple(out)


# --- restore ------------------------------------------------------------------------------------
def restore_plan(
    backup: Backup, current: dict[Slot, bytes], encoding: str | None = None
) -> list[RestoreItem]:
    """Per non-empty slot of the backup: what would change on the controller, whose slots read now are
    `current` (a slot missing there was not read: changed, with a diff against nothing). `encoding`
    decodes lines for the diff (default: the backup's)."""
    enc = encoding or backup.encoding
    items: list[RestoreItem] = []
    for entry in backup.stored:
        ours = backup.bodies[entry.slot]
        theirs = current.get(entry.slot)
        changed = theirs != ours
        diff = _diff(entry.slot, ours, theirs, enc) if changed else ""
        items.append(RestoreItem(entry.slot, entry.name, ours, theirs, changed, diff))
    return items


def _diff(slot: Slot, ours: bytes, theirs: bytes | None, encoding: str) -> str:
    old = (theirs or b"").decode(encoding, errors="replace").splitlines()
    new = ours.decode(encoding, errors="replace").splitlines()
    lines = difflib.unified_diff(old, new, f"{slot} (controller)", f"{slot} (backup)", lineterm="")
    return "\n".join(lines)


def restore(session: Session, backup: Backup, slots: list[Slot], records: SlotRecords | None = None) -> Job:
    """Write the backup's bodies of `slots` (only those), in the order given, each verified by read-back;
    the job's result is a RestoreResult. Stops at the first failure with RestoreFailed naming the slot and
    which were written. Progress counts slots written of all, naming the slot. Raises ValueError at once
    for a slot the backup does not hold."""
    missing = [s for s in slots if s not in backup.bodies]
    if missing:
        raise ValueError(f"the backup holds nothing for {', '.join(map(str, missing))}")
    order = list(dict.fromkeys(slots))

    def work(job: Job) -> RestoreResult:
        written: list[Slot] = []
        with file_mode(session, job):
            for i, slot in enumerate(order):
                session.progress(job, i, len(order), slot.wire_name)
                entry = backup.entry(slot)
                name = (entry.name if entry is not None else None) or _default_name(slot)
                body = backup.bodies[slot]
                try:
                    write_slot(session, job, slot, name, body, progress=lambda done, total: None)
                except (JobFailed, ValueError) as exc:
                    reason = exc.text if isinstance(exc, JobFailed) else Text(str(exc), str(exc))
                    raise RestoreFailed(slot, reason, tuple(written), tuple(order[i + 1 :])) from exc
                written.append(slot)
                if records is not None:
                    records.note_written(slot, name, body, None)
            session.progress(job, len(order), len(order))
        return RestoreResult(tuple(written))

    return session.submit(JobKind.RESTORE, work)


def _default_name(slot: Slot) -> str:
    return "Parameter.ini" if slot.kind is SlotKind.PARAMETERS else slot.wire_name
