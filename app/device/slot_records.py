"""What this PC knows of each controller slot: what it last wrote or read there, when, and from which file.

The controller keeps no names or dates we can read back, so the slot manager's names, hashes and the
"drifted" mark come from here. One small JSON file, replaced atomically; a corrupt one is set aside (kept
as NAME.corrupt-<time>) and reported in `problem`, never a crash: records are a convenience, not data.
"""

from __future__ import annotations

import hashlib
import json
import threading
from dataclasses import asdict, dataclass
from datetime import datetime
from enum import Enum
from pathlib import Path

from app.device.protocol import Slot
from app.findings import Text
from app.robot.params.atomic_file import write_atomic

FORMAT = 1
SHORT_HASH_CHARS = 12


class SlotAction(Enum):
    READ = "read"
    WRITTEN = "written"


@dataclass(frozen=True, slots=True)
class SlotRecord:
    """The last thing this PC did with `slot`: `size` bytes of hash `sha256` read or written at `when`
    (ISO 8601, local time with offset); a write names the file it came from where there was one."""

    slot: Slot
    name: str | None
    size: int
    sha256: str
    when: str
    action: SlotAction
    source_path: str | None = None
    source_sha256: str | None = None

    @property
    def short_hash(self) -> str:
        return short_hash(self.sha256)


def content_hash(body: bytes) -> str:
    """sha256 of `body`, hex (64 characters); `short_hash` for display."""
    return hashlib.sha256(body).hexdigest()


def short_hash(sha256_hex: str) -> str:
    return sha256_hex[:SHORT_HASH_CHARS]


def _now() -> str:
    return datetime.now().astimezone().isoformat(timespec="seconds")


class SlotRecords:
    """The records in `path` (created on the first note). Safe to use from the job thread and the GUI."""

    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        self._lock = threading.Lock()
        self.problem: Text | None = None  # why the file on disk could not be used (it was set aside)
        self._records: dict[Slot, SlotRecord] = self._load()

    # --- queries --------------------------------------------------------------------------------
    def get(self, slot: Slot) -> SlotRecord | None:
        with self._lock:
            return self._records.get(slot)

    def all(self) -> dict[Slot, SlotRecord]:
        with self._lock:
            return dict(self._records)

    def drift(self, slot: Slot, controller_bytes: bytes) -> bool:
        """True where the controller's copy differs from what this PC last wrote or read there; False
        where it matches or this PC has no record of the slot."""
        record = self.get(slot)
        return record is not None and record.sha256 != content_hash(controller_bytes)

    # --- notes ----------------------------------------------------------------------------------
    def note_written(
        self, slot: Slot, name: str | None, body: bytes, source_path: Path | str | None = None
    ) -> SlotRecord:
        """`body` (the bytes as sent, without header) was written to `slot` and verified. The source file's
        own hash is that of the file on disk as it is now (it may carry a header or other line ends)."""
        source_sha = None
        if source_path is not None:
            try:
                source_sha = content_hash(Path(source_path).read_bytes())
            except OSError:
                source_sha = None
        record = SlotRecord(
            slot,
            name,
            len(body),
            content_hash(body),
            _now(),
            SlotAction.WRITTEN,
            None if source_path is None else str(source_path),
            source_sha,
        )
        self._put(record)
        return record

    def note_read(self, slot: Slot, body: bytes) -> SlotRecord:
        """`body` was read from `slot`. The name of an earlier record is kept where the content is the same
        (the controller's read-back carries no name)."""
        old = self.get(slot)
        sha = content_hash(body)
        same = old is not None and old.sha256 == sha
        record = SlotRecord(
            slot,
            old.name if same and old is not None else None,
            len(body),
            sha,
            _now(),
            SlotAction.READ,
            old.source_path if same and old is not None else None,
            old.source_sha256 if same and old is not None else None,
        )
        self._put(record)
        return record

    # --- the file -------------------------------------------------------------------------------
    def _put(self, record: SlotRecord) -> None:
        with self._lock:
            self._records[record.slot] = record
            data = {
                "format": FORMAT,
                "slots": [_to_json(r) for r in sorted(self._records.values(), key=_order)],
            }
            self.path.parent.mkdir(parents=True, exist_ok=True)
            write_atomic(self.path, json.dumps(data, indent=1, ensure_ascii=False).encode("utf-8"), False)

    def _load(self) -> dict[Slot, SlotRecord]:
        try:
            raw = self.path.read_bytes()
        except FileNotFoundError:
            return {}
        except OSError as exc:
            self.problem = Text(
                f"the slot records {self.path} cannot be read ({exc}): starting without them",
                f"无法读取文件槽记录 {self.path}（{exc}）：将不使用这些记录",
            )
            return {}
        try:
            data = json.loads(raw.decode("utf-8"))
            if not isinstance(data, dict) or data.get("format") != FORMAT:
                raise ValueError("not a slot records file of format 1")
            records = [_from_json(item) for item in data["slots"]]
        except (ValueError, KeyError, TypeError, AttributeError) as exc:
            aside = self.path.with_name(f"{self.path.name}.corrupt-{datetime.now():%Y%m%d-%H%M%S}")
            try:
                self.path.replace(aside)
                where = str(aside)
            except OSError:
                where = str(self.path)
            self.problem = Text(
                f"the slot records file was damaged ({exc}); it was set aside as {where} and new "
                "records begin",
                f"文件槽记录文件已损坏（{exc}）；已另存为 {where}，将重新开始记录",
            )
            return {}
        return {r.slot: r for r in records}


def _order(record: SlotRecord) -> tuple[int, int]:
    return (record.slot.kind.value != "run", record.slot.index or 0)


def _to_json(record: SlotRecord) -> dict[str, object]:
    data = asdict(record)
    data["slot"] = record.slot.wire_name
    data["action"] = record.action.value
    return data


def _from_json(item: object) -> SlotRecord:
    if not isinstance(item, dict):
        raise ValueError(f"a slot record must be an object, not {item!r}")
    size = item["size"]
    if not isinstance(size, int) or isinstance(size, bool) or size < 0:
        raise ValueError(f"bad size {size!r}")
    sha = item["sha256"]
    if not isinstance(sha, str) or len(sha) != 64:
        raise ValueError(f"bad sha256 {sha!r}")
    for key in ("name", "source_path", "source_sha256"):
        if item.get(key) is not None and not isinstance(item[key], str):
            raise ValueError(f"bad {key} {item[key]!r}")
    return SlotRecord(
        Slot.parse(str(item["slot"])),
        item.get("name"),
        size,
        sha,
        str(item["when"]),
        SlotAction(item["action"]),
        item.get("source_path"),
        item.get("source_sha256"),
    )
