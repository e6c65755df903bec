"""In the window, a plot export says how it ended on the status bar: the file written, why it was not, or that
the plot held nothing to export; its dialogs start in the folder of the last export, at first in Documents."""

from __future__ import annotations

import time
from pathlib import Path

from PySide6.QtCore import QStandardPaths
from studio_fixtures import close_window, open_window

from app.ui import settings as keys
from app.ui.main_window import MainWindow
from app.widgets import pulse_export


def _a_sample_in_view(window: MainWindow) -> None:
    """A reading in the session's history, as a poll round leaves one, and the plot pulled since."""
    window.context.session.history.append(time.monotonic(), [100, 200, 300, 400, 500, 600])
    window.monitor.plot.refresh()


def test_a_csv_export_names_the_file_on_the_status_bar(qtbot, window, tmp_path) -> None:
    _a_sample_in_view(window)
    target = tmp_path / "pulses.csv"
    window.monitor.plot.export_csv(target)
    bar = window.statusBar()
    qtbot.waitUntil(lambda: str(target) in bar.currentMessage(), timeout=5000)
    assert bar.currentMessage() == f"Plot exported to {target}"
    assert target.read_text(encoding="utf-8").splitlines()[1].endswith(",100,200,300,400,500,600")


def test_a_csv_export_of_a_plot_without_samples_says_so_and_writes_nothing(qtbot, window, tmp_path) -> None:
    target = tmp_path / "pulses.csv"
    assert not window.monitor.plot.export_csv(target)
    said = window.statusBar().currentMessage()
    assert said == "No samples in the visible time range: nothing was exported."
    assert not target.exists()


def test_an_export_that_cannot_be_written_says_why_on_the_status_bar(qtbot, window, tmp_path) -> None:
    target = tmp_path / "missing" / "pulses.png"
    window.monitor.plot.export_png(target)
    bar = window.statusBar()
    qtbot.waitUntil(lambda: str(target) in bar.currentMessage(), timeout=5000)
    assert bar.currentMessage().startswith(f"Could not save {target}: ")


class FakeDialog:
    """QFileDialog's one static method the exports use: records where the dialog would start, cancels."""

    def __init__(self) -> None:
        self.starts: list[str] = []

    def getSaveFileName(self, _parent, _title, start, _filters) -> tuple[str, str]:
        self.starts.append(start)
        return "", ""


def test_the_export_dialogs_start_in_documents_then_where_the_last_export_went(
    qtbot, tmp_path, monkeypatch
) -> None:
    dialog = FakeDialog()
    monkeypatch.setattr(pulse_export, "QFileDialog", dialog)
    documents = Path(QStandardPaths.writableLocation(QStandardPaths.StandardLocation.DocumentsLocation))
    folder = tmp_path / "exports"
    folder.mkdir()
    window = open_window(qtbot, tmp_path)
    try:
        plot = window.monitor.plot
        _a_sample_in_view(window)
        plot.png_button.click()
        assert dialog.starts == [str(documents / "joint-pulses.png")]
        with qtbot.waitSignal(plot.exported, timeout=5000):
            plot.export_csv(folder / "first.csv")
        assert window.context.settings.get(keys.EXPORT_FOLDER) == str(folder.resolve())
        plot.csv_button.click()
        assert dialog.starts[-1] == str(folder.resolve() / "joint-pulses.csv")
    finally:
        close_window(window)
    window = open_window(qtbot, tmp_path)  # the same settings file: the next start remembers it
    try:
        _a_sample_in_view(window)
        window.monitor.plot.png_button.click()
        assert dialog.starts[-1] == str(folder.resolve() / "joint-pulses.png")
    finally:
        close_window(window)
