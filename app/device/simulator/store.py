"""What the controller keeps over a restart: its slots and parameters (flash) and the arm's position.

In memory, or in a state folder whose every file is replaced atomically. A replace that fails for a moment
(on Windows an antivirus scanner holding the file) is tried again; the position, written from the clock's
thread, is then left for its next chance instead of stopping the clock."""

from __future__ import annotations

import json
import logging
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

from app.device.faults import FaultWatch
from app.device.simulator.slots import Slot
from app.robot.params.atomic_file import write_atomic
from app.robot.params.model import JOINTS, RobotParameters

RETRY_PAUSES_S = (0.005, 0.01)  # three attempts, short pauses: the controller's lock is held meanwhile
POSITION_RETRY_S = 0.5  # after a position write failed every attempt, on the controller's clock
_log = logging.getLogger(__name__)


@dataclass(frozen=True, slots=True)
class StoredFile:
    """A slot's content: the name line of its upload header and its body bytes."""

    name: bytes
    body: bytes


class StateStore(Protocol):
    def load_slot(self, slot: Slot) -> StoredFile | None: ...

    def save_slot(self, slot: Slot, file: StoredFile) -> None: ...

    def load_parameters(self) -> dict[str, str] | None: ...

    def save_parameters(self, values: Mapping[str, str]) -> None: ...

    def load_position(self) -> tuple[float, ...] | None: ...

    def save_position(self, joints_deg: Sequence[float]) -> None: ...


def parameter_values(params: RobotParameters) -> dict[str, str]:
    """The listed keys with the values in force (a file read with unreadable keys keeps older values,
    so the stored INI body alone does not say what is in force)."""
    return params.values()


class MemoryStore:
    """Everything in memory: gone with the process."""

    def __init__(self) -> None:
        self._slots: dict[Slot, StoredFile] = {}
        self._parameters: dict[str, str] | None = None
        self._position: tuple[float, ...] | None = None

    def load_slot(self, slot: Slot) -> StoredFile | None:
        return self._slots.get(slot)

    def save_slot(self, slot: Slot, file: StoredFile) -> None:
        self._slots[slot] = file

    def load_parameters(self) -> dict[str, str] | None:
        return None if self._parameters is None else dict(self._parameters)

    def save_parameters(self, values: Mapping[str, str]) -> None:
        self._parameters = dict(values)

    def load_position(self) -> tuple[float, ...] | None:
        return self._position

    def save_position(self, joints_deg: Sequence[float]) -> None:
        self._position = tuple(joints_deg)


class FolderStore:
    """`DIR/slots/T_5.slot` (name line, LF, body), `DIR/parameters.json`, `DIR/position.json`. A file that
    cannot be read counts as absent: the controller then starts from its defaults for it. `clock` is the
    controller's (seconds): a position that could not be written waits `POSITION_RETRY_S` of it."""

    def __init__(self, folder: str | Path, clock: Callable[[], float] = time.monotonic) -> None:
        self.folder = Path(folder)
        (self.folder / "slots").mkdir(parents=True, exist_ok=True)
        self._last_position: tuple[float, ...] | None = None
        self._clock = clock
        self._position_retry_at: float | None = None
        self._position_failures = 0
        self._faults = FaultWatch(_log)

    def _slot_path(self, slot: Slot) -> Path:
        return self.folder / "slots" / f"{slot.wire_name}.slot"

    def load_slot(self, slot: Slot) -> StoredFile | None:
        try:
            data = self._slot_path(slot).read_bytes()
        except OSError:
            return None
        name, sep, body = data.partition(b"\n")
        return StoredFile(name, body) if sep else None

    def save_slot(self, slot: Slot, file: StoredFile) -> None:
        _write_retrying(self._slot_path(slot), file.name + b"\n" + file.body)

    def load_parameters(self) -> dict[str, str] | None:
        data = self._read_json("parameters.json")
        if not isinstance(data, dict) or not all(isinstance(v, str) for v in data.values()):
            return None
        return {str(k): v for k, v in data.items()}

    def save_parameters(self, values: Mapping[str, str]) -> None:
        self._write_json("parameters.json", dict(values))

    def load_position(self) -> tuple[float, ...] | None:
        data = self._read_json("position.json")
        joints = data.get("joints_deg") if isinstance(data, dict) else None
        if not isinstance(joints, list) or len(joints) != JOINTS:
            return None
        if not all(isinstance(v, int | float) for v in joints):
            return None
        self._last_position = tuple(float(v) for v in joints)
        return self._last_position

    def save_position(self, joints_deg: Sequence[float]) -> None:
        """Called on every tick at rest: a failed write is logged once and tried again at the first call
        `POSITION_RETRY_S` later, with the position of that moment; it never raises."""
        position = tuple(float(v) for v in joints_deg)
        if position == self._last_position:
            return
        if self._position_retry_at is not None and self._clock() < self._position_retry_at:
            return
        try:
            self._write_json("position.json", {"joints_deg": list(position)})
        except OSError as exc:
            self._position_failures += 1
            self._position_retry_at = self._clock() + POSITION_RETRY_S
            self._faults.caught(f"simulator: writing {self.folder / 'position.json'}", exc)
            return
        if self._position_failures:
            _log.info("simulator: position.json written again after %d failed tries", self._position_failures)
        self._position_failures = 0
        self._position_retry_at = None
        self._last_position = position

    def _read_json(self, name: str) -> object:
        try:
            return json.loads((self.folder / name).read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return None

    def _write_json(self, name: str, data: object) -> None:
        _write_retrying(self.folder / name, json.dumps(data, indent=1).encode("utf-8"))


def _write_retrying(path: Path, data: bytes) -> None:
    """`write_atomic`, tried again after each pause; the last OSError propagates (the file is left whole)."""
    for pause in (*RETRY_PAUSES_S, None):
        try:
            write_atomic(path, data, keep_backup=False)
            return
        except OSError:
            if pause is None:
                raise
            time.sleep(pause)
