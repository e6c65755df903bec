"""One view of the pulse plot: a pyqtgraph plot of six curves against a date axis, set up to be redrawn at
20 Hz (curves told their bounds, axes cached, no scene index), with room for its value axis's label."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import Qt
from PySide6.QtGui import QColor
from PySide6.QtWidgets import QGraphicsItem, QGraphicsScene, QGraphicsView

# Pixels left of the value axis: pyqtgraph puts its rotated label's top 5 px left of the axis, which cut off
# the top of Chinese glyphs at the plot's edge.
LABEL_ROOM_PX = 6


class PulseCurve(pg.PlotCurveItem):
    """A curve told its data bounds with its points: pyqtgraph's own nanmin/nanmax per curve and axis,
    at every redraw, took about a fifth of the frame (tests/benchmarks/bench_plot.py)."""

    _known: tuple[tuple[float, float], tuple[float, float]] | None = None

    def set_points(
        self, x: np.ndarray, y: np.ndarray, y_bounds: tuple[float, float] | None, finite: bool
    ) -> None:
        """`y_bounds`: y's lowest and highest number (None: pyqtgraph finds them); `finite`: no NaN in y."""
        self._known = ((float(x[0]), float(x[-1])), y_bounds) if len(x) and y_bounds is not None else None
        if finite:
            self.setData(x, y, connect="all", skipFiniteCheck=True)
        else:  # a joint not reported yet: its line starts at its first reading
            self.setData(x, y, connect="finite", skipFiniteCheck=False)

    def dataBounds(
        self, ax: int, frac: float = 1.0, orthoRange: object = None
    ) -> tuple[float | None, float | None]:
        if self._known is not None and frac >= 1.0 and orthoRange is None and ax in (0, 1):
            return self._known[ax]
        return super().dataBounds(ax, frac, orthoRange)


def pulse_view(
    name: str, unit: str, colours: Sequence[str], background: QColor, ink: QColor
) -> tuple[pg.PlotWidget, list[PulseCurve], pg.InfiniteLine]:
    """The plot widget (object name `name`, `unit` on its value axis), a curve per colour (J1, J2, …) and
    the cursor's dotted vertical line, hidden; the ranges are left to the caller (no auto-range)."""
    widget = pg.PlotWidget(axisItems={"bottom": pg.DateAxisItem(orientation="bottom")})
    widget.setObjectName(name)
    widget.setBackground(background)
    widget.setMinimumSize(160, 100)
    item = widget.getPlotItem()
    for side in ("left", "bottom"):
        axis = item.getAxis(side)
        axis.setPen(ink)
        axis.setTextPen(ink)
        # Painted again (ticks, labels, grid) only when its range changes, not at every redraw of the curves
        # under it: a pixmap blit in between.
        axis.setCacheMode(QGraphicsItem.CacheMode.DeviceCoordinateCache)
    item.setLabel("left", unit)
    item.layout.setContentsMargins(LABEL_ROOM_PX, 1, 1, 1)
    item.showGrid(x=True, y=True, alpha=0.25)
    item.setMenuEnabled(False)
    item.hideButtons()  # its auto-range would fit the drawn slice; Follow brings the window back
    item.getViewBox().disableAutoRange()  # the plot sets both ranges: pyqtgraph's bounds cost ms a frame
    # Curves of what is in view only, peak-decimated to two points a pixel by the plot for all six joints at
    # once: a fifth of the time PlotDataItem's clipToView and peak downsampling took per curve (measured in
    # tests/benchmarks/bench_plot.py).
    curves = [
        PulseCurve(pen=pg.mkPen(colour, width=1), skipFiniteCheck=True, name=f"J{j}")
        for j, colour in enumerate(colours, start=1)
    ]
    for curve in curves:
        item.addItem(curve)
    line = pg.InfiniteLine(angle=90, movable=False, pen=pg.mkPen(ink, width=1, style=Qt.PenStyle.DotLine))
    line.setVisible(False)
    item.addItem(line, ignoreBounds=True)
    # Every curve changes its shape at each redraw: a scene index only costs time here.
    widget.scene().setItemIndexMethod(QGraphicsScene.ItemIndexMethod.NoIndex)
    # Every item sets its own painter state; the curves are drawn without antialiasing.
    widget.setOptimizationFlag(QGraphicsView.OptimizationFlag.DontSavePainterState, True)
    widget.setOptimizationFlag(QGraphicsView.OptimizationFlag.DontAdjustForAntialiasing, True)
    return widget, curves, line
