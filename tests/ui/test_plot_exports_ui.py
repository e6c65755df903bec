"""In the window, a plot export says how it ended on the status bar: the file written, or why it was not."""

from __future__ import annotations


def test_a_csv_export_names_the_file_on_the_status_bar(qtbot, window, tmp_path) -> None:
    target = tmp_path / "pulses.csv"
    window.monitor.plot.export_csv(target)
    bar = window.statusBar()
    qtbot.waitUntil(lambda: str(target) in bar.currentMessage(), timeout=5000)
    assert bar.currentMessage() == f"Plot exported to {target}"
    assert target.exists()


def test_an_export_that_cannot_be_written_says_why_on_the_status_bar(qtbot, window, tmp_path) -> None:
    target = tmp_path / "missing" / "pulses.png"
    window.monitor.plot.export_png(target)
    bar = window.statusBar()
    qtbot.waitUntil(lambda: str(target) in bar.currentMessage(), timeout=5000)
    assert bar.currentMessage().startswith(f"Could not save {target}: ")
