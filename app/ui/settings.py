"""The application's settings: typed, with defaults, stored by QSettings; only changed keys are written."""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

from PySide6.QtCore import QByteArray, QSettings

T = TypeVar("T")


@dataclass(frozen=True)
class Setting(Generic[T]):
    """A key, its default, and how it is stored: JSON text (so types survive every QSettings backend)
    or raw bytes (window geometry and dock state)."""

    key: str
    default: T
    raw_bytes: bool = False


LAST_PORT_URL: Setting[str] = Setting("connection/last_url", "")
LAST_PORT_IDENTITY: Setting[str] = Setting("connection/last_identity", "")
ENCODING: Setting[str] = Setting("connection/encoding", "gbk")
AUTO_RECONNECT: Setting[bool] = Setting("connection/auto_reconnect", True)
WINDOW_GEOMETRY: Setting[bytes] = Setting("window/geometry", b"", raw_bytes=True)
CURRENT_LAYOUT: Setting[str] = Setting("window/current_layout", "jog_and_teach")  # a layouts.Layout value
# Each named layout's dock state as it was last left (QMainWindow.saveState); empty: its default.
LAYOUT_STATES: dict[str, Setting[bytes]] = {
    name: Setting(f"window/layouts/{name}", b"", raw_bytes=True)
    for name in ("jog_and_teach", "program", "monitor")
}
# Qt's software OpenGL (opengl32sw.dll, shipped with PySide6) for the 3D view, from the next start: where the
# PC's driver gives no usable OpenGL (a remote desktop session, an old Intel driver).
SOFTWARE_OPENGL: Setting[bool] = Setting("view/software_opengl", False)
# `P=J#` rounds per second while the arm moves (read at start; 1–50), and whether also into a running program.
POSITION_POLL_HZ: Setting[float] = Setting("positions/poll_hz", 10.0)
POSITIONS_IN_PROGRAMS: Setting[bool] = Setting("positions/poll_in_programs", False)
JOG_MODE: Setting[str] = Setting("jog/mode", "step")  # JogMode value
JOG_STEP: Setting[float] = Setting("jog/step", 1.0)
KEYBOARD_JOG: Setting[bool] = Setting("jog/keyboard", False)
MAX_HOLD_S: Setting[float] = Setting("jog/max_hold_s", 10.0)
SPEED_PRESETS: Setting[dict[str, dict[str, int]]] = Setting(
    "speed/presets",
    {
        "slow": {"VE": 5_000, "AC": 50_000, "DE": 50_000},
        "normal": {"VE": 20_000, "AC": 100_000, "DE": 100_000},
        "fast": {"VE": 60_000, "AC": 200_000, "DE": 200_000},
    },
)
CONSOLE_HISTORY: Setting[list[str]] = Setting("console/history", [])
CONSOLE_HIDE_POLLS: Setting[bool] = Setting("console/hide_polls", True)
TEACH_CARTESIAN: Setting[bool] = Setting("teach/cartesian", False)
RECENT_FILES: Setting[list[str]] = Setting("editor/recent_files", [])  # program files, newest first
# The folder of the last plot export, where the export dialogs start; empty: the user's Documents.
EXPORT_FOLDER: Setting[str] = Setting("export/last_folder", "")


class Settings:
    """Read and write Setting values. Construct with a QSettings (tests pass one on a temp file)."""

    def __init__(self, store: QSettings | None = None) -> None:
        self._store = store if store is not None else QSettings()

    def get(self, setting: Setting[T]) -> T:
        raw = self._store.value(setting.key)
        if raw is None:
            return setting.default
        if setting.raw_bytes:
            return bytes(raw.data() if isinstance(raw, QByteArray) else raw)  # type: ignore[return-value]
        try:
            value: Any = json.loads(str(raw))
        except ValueError:
            return setting.default
        if type(value) is not type(setting.default) and not (
            isinstance(setting.default, float) and isinstance(value, int)
        ):
            return setting.default  # a value of the wrong type (hand-edited, older version): the default
        return value  # type: ignore[no-any-return]

    def set(self, setting: Setting[T], value: T) -> None:
        if value == setting.default and self._store.value(setting.key) is None:
            return  # only changed keys are written
        if setting.raw_bytes:
            self._store.setValue(setting.key, QByteArray(bytes(value)))  # type: ignore[arg-type]
        else:
            self._store.setValue(setting.key, json.dumps(value, ensure_ascii=False))

    def sync(self) -> None:
        self._store.sync()
