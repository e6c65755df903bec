"""A StudioContext and main window against the simulated controller, for GUI tests (imported explicitly)."""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QSettings

from app.ui.application import build_context, build_window, create_application
from app.ui.main_window import MainWindow
from app.ui.settings import Settings


def studio_settings(tmp_path: Path) -> Settings:
    return Settings(QSettings(str(tmp_path / "settings.ini"), QSettings.Format.IniFormat))


def open_window(qtbot, tmp_path: Path, connect: str | None = None) -> MainWindow:
    """A shown main window with its own settings file; `connect` as `--connect` takes it."""
    create_application([])
    context = build_context(studio_settings(tmp_path))
    window = build_window(context, connect)
    qtbot.addWidget(window)
    window.show()
    return window


def close_window(window: MainWindow) -> None:
    window.close()
    window.context.session.close()
