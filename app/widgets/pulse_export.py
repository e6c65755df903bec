"""A pulse plot's exports: the visible samples as CSV, the plot as a PNG image with a legend, written on a
worker; where to save them asked in a file dialog that starts in `folder`."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
import pyqtgraph as pg
from pyqtgraph.exporters import ImageExporter
from PySide6.QtCore import QObject, QPointF, QRectF, Qt, Signal, Slot
from PySide6.QtGui import QColor, QFontMetricsF, QImage, QPainter, QPalette, QPen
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
        self.folder: Path | None = None  # where the dialogs start (None: the process's working folder)

    def choose_csv_file(self) -> Path | None:
        path, _ = QFileDialog.getSaveFileName(
            self._owner,
            self.tr("Export the visible samples"),
            self._suggested("joint-pulses.csv"),
            self.tr("CSV files (*.csv)"),
        )
        return Path(path) if path else None

    def choose_png_file(self) -> Path | None:
        path, _ = QFileDialog.getSaveFileName(
            self._owner,
            self.tr("Export the plot as an image"),
            self._suggested("joint-pulses.png"),
            self.tr("PNG images (*.png)"),
        )
        return Path(path) if path else None

    def _suggested(self, name: str) -> str:
        return name if self.folder is None else str(self.folder / name)

    def save_csv(self, path: Path, times: np.ndarray, pulses: np.ndarray, wall_offset: float) -> bool:
        """Writes `times` (+ `wall_offset`: seconds since the epoch) and `pulses` (N, 6); False when an export
        is still being written."""
        times, pulses = times.copy(), pulses.copy()  # the plot's arrays go on changing meanwhile
        return self._start(path, lambda: write_csv(path, times, pulses, wall_offset))

    def render_png(self, plot: pg.PlotItem, joints: Sequence[tuple[str, str]], caption: str) -> QImage:
        """`plot` as shown (Qt paints on the GUI thread only) under a line naming `joints` (name, colour) in
        their colours and `caption` (the time range with its date)."""
        exporter = ImageExporter(plot)
        exporter.parameters()["antialias"] = False  # as on the screen (and 1 px lines stay their colour)
        image = exporter.export(toBytes=True)
        assert isinstance(image, QImage)
        return _with_legend(image, joints, caption, self._owner)

    def save_png(self, path: Path, image: QImage) -> bool:
        """Saves `image` (from `render_png`) on the worker."""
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


def _with_legend(plot: QImage, joints: Sequence[tuple[str, str]], caption: str, owner: QWidget) -> QImage:
    """`plot` under a line: a short stroke and the name of each joint in its colour, then `caption`."""
    metrics = QFontMetricsF(owner.font())
    line = metrics.height()
    margin = round(line / 2)
    strip = round(line) + margin
    image = QImage(plot.width(), plot.height() + strip, QImage.Format.Format_ARGB32)
    image.fill(owner.palette().color(QPalette.ColorRole.Base))
    painter = QPainter(image)
    try:
        painter.setFont(owner.font())
        ink = owner.palette().color(QPalette.ColorRole.Text)
        x, middle = float(margin), margin / 2 + line / 2
        for name, colour in joints:
            painter.setPen(QPen(QColor(colour), 2))
            painter.drawLine(QPointF(x, middle), QPointF(x + 16, middle))
            x += 20
            painter.setPen(ink)
            box = QRectF(x, margin / 2, metrics.horizontalAdvance(name) + 1, line)
            painter.drawText(box, Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignVCenter, name)
            x += box.width() + margin
        painter.setPen(ink)
        room = QRectF(x + margin, margin / 2, max(image.width() - x - 2 * margin, 0.0), line)
        text = metrics.elidedText(caption, Qt.TextElideMode.ElideLeft, room.width())
        painter.drawText(room, Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter, text)
        painter.drawImage(0, strip, plot)
    finally:
        painter.end()
    return image


def _save_image(image: QImage, path: Path) -> Path:
    if not image.save(str(path), "PNG"):
        raise OSError(f"{path} could not be written")
    return path
