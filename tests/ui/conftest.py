"""The main-window fixture that the window tests share."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from studio_fixtures import close_window, open_window

from app.ui.main_window import MainWindow


@pytest.fixture
def window(qtbot, tmp_path) -> Iterator[MainWindow]:
    """A shown main window with its own settings, not connected; closed with its session afterwards."""
    win = open_window(qtbot, tmp_path)
    yield win
    close_window(win)
