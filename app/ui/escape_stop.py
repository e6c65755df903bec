"""Esc is the emergency stop wherever the focus is, also while a modal question blocks the window.

The window's Esc action is an application shortcut, but Qt delivers no shortcut to a window that a modal
dialog blocks, and the dialog takes Esc as Cancel. While such a dialog is open and a controller is
connected, this filter takes Esc from it and stops the arm instead; the question stays open, to be
answered with its buttons. Without a connection Esc closes dialogs as usual.
"""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import QEvent, QObject, Qt
from PySide6.QtGui import QKeyEvent
from PySide6.QtWidgets import QApplication


class EscapeStop(QObject):
    """Install on the QApplication (`app.installEventFilter(...)`) with the stop to call and a test of
    whether a controller is connected."""

    def __init__(self, stop: Callable[[], None], connected: Callable[[], bool], parent: QObject) -> None:
        super().__init__(parent)
        self._stop = stop
        self._connected = connected

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:
        kind = event.type()
        if kind not in (QEvent.Type.KeyPress, QEvent.Type.ShortcutOverride):
            return False
        if not isinstance(event, QKeyEvent) or event.key() != Qt.Key.Key_Escape:
            return False
        if QApplication.activeModalWidget() is None or not self._connected():
            return False  # the window's own Esc action stops the arm; no dialog stands in the way
        if kind == QEvent.Type.KeyPress and not event.isAutoRepeat():
            self._stop()
        event.accept()
        return True  # the dialog never sees this Esc: it must not answer the question
