"""The language the window speaks, for messages the Qt-free layers give in both languages (`Text.pick`)."""

from __future__ import annotations

from PySide6.QtCore import QLocale


def message_language() -> str:
    """`zh_CN` once the Chinese translation is installed (application.install_translator sets the default
    locale with it), else the English of the source strings."""
    return QLocale().name()
