"""What the controller keeps over a restart: its slots and parameters (flash) and the arm's position.

In memory, or in a state folder whose every file is replaced atomically."""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

from app.device.simulator.slots import Slot
from app.robot.params.atomic_file import write_atomic
from app.robot.params.model import JOINTS, RobotParameters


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
    cannot be read counts as absent: the controller then starts from its defaults for it."""

    def __init__(self, folder: str | Path) -> None:
        self.folder = Path(folder)
        (self.folder / "slots").mkdir(parents=True, exist_ok=True)
        self._last_position: tuple[float, ...] | None = None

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
        write_atomic(self._slot_path(slot), file.name + b"\n" + file.body, keep_backup=False)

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
        position = tuple(float(v) for v in joints_deg)
        if position == self._last_position:
            return
        self._write_json("position.json", {"joints_deg": list(position)})
        self._last_position = position

    def _read_json(self, name: str) -> object:
        try:
            return json.loads((self.folder / name).read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return None

    def _write_json(self, name: str, data: object) -> None:
        write_atomic(self.folder / name, json.dumps(data, indent=1).encode("utf-8"), keep_backup=False)
