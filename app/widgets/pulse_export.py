"""A pulse plot's exports: the visible samples as CSV, the plot as a PNG image, written on a worker; where to
save them asked in a file dialog."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pyqtgraph as pg
from pyqtgraph.exporters import ImageExporter
from PySide6.QtCore import QObject, Signal, Slot
from PySide6.QtGui import QImage
from PySide6.QtWidgets import QFileDialog, QWidget

from app.widgets.background import BackgroundCall, Outcome
from app.widgets.pulse_series import write_csv


class PlotExport(QObject):
    """Writes one export at a time for the plot widget `owner`; `exported(Path)` or `export_failed(str)`
    says how each ended (the failure in words, naming the file)."""

    exported = Signal(object)  # Path written
    export_failed = Signal(str)  # why, in words

    def __init__(self, owner: QWidget) -> None:
        super().__init__(owner)
        self._owner = owner
        self._saver = BackgroundCall("plot-export", self)
        self._saver.finished.connect(self._on_saved)
        self._path: Path | None = None

    def choose_csv_file(self) -> Path | None:
        path, _ = QFileDialog.getSaveFileName(
            self._owner,
            self.tr("Export the visible samples"),
            "joint-pulses.csv",
            self.tr("CSV files (*.csv)"),
        )
        return Path(path) if path else None

    def choose_png_file(self) -> Path | None:
        path, _ = QFileDialog.getSaveFileName(
            self._owner,
            self.tr("Export the plot as an image"),
            "joint-pulses.png",
            self.tr("PNG images (*.png)"),
        )
        return Path(path) if path else None

    def save_csv(self, path: Path, times: np.ndarray, pulses: np.ndarray, wall_offset: float) -> bool:
        """Writes `times` (+ `wall_offset`: seconds since the epoch) and `pulses` (N, 6); False when an export
        is still being written."""
        times, pulses = times.copy(), pulses.copy()  # the plot's arrays go on changing meanwhile
        return self._start(path, lambda: write_csv(path, times, pulses, wall_offset))

    def save_png(self, path: Path, plot: pg.PlotItem) -> bool:
        """Renders `plot` as shown (here: Qt paints on the GUI thread only) and saves it on the worker."""
        exporter = ImageExporter(plot)
        exporter.parameters()["antialias"] = False  # as on the screen (and 1 px lines stay their colour)
        image = exporter.export(toBytes=True)
        assert isinstance(image, QImage)
        return self._start(path, lambda: _save_image(image, path))

    def _start(self, path: Path, fn: Callable[[], Path]) -> bool:
        if not self._saver.start(fn):
            self.export_failed.emit(self.tr("An export is still being written."))
            return False
        self._path = path
        return True

    @Slot(object)
    def _on_saved(self, outcome: Outcome) -> None:
        if outcome.error is not None:
            text = self.tr("Could not save {file}: {reason}")
            self.export_failed.emit(text.format(file=self._path, reason=outcome.error))
        else:
            self.exported.emit(outcome.value)


def _save_image(image: QImage, path: Path) -> Path:
    if not image.save(str(path), "PNG"):
        raise OSError(f"{path} could not be written")
    return path
