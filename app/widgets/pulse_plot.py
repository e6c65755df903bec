"""Live plots of J1–J6: pulses and speeds against time, pulled from the position history on a timer.

`PulsePlot(history)` draws the samples of the last window pulled from `history` (times in the session's
monotonic seconds, pulses (N, 6)) at 20 Hz while it is shown, from the sample before the window and held
flat from the newest one to now, or to `held_until()` (where the position turned stale). The x axis is the
local clock. The API for the window: `set_history`, `set_held_until`, `set_limits` (pulses, from
`limits_in_pulses(params)`), `set_window_minutes`, `set_paused`, `set_joint_visible`, `set_view`,
`export_csv`, `export_png` (written by `pulse_export`, whose `folder` is where its dialogs start);
`exported(Path)` and `export_failed(str)` tell how an export ended, or why none was started.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from enum import Enum
from pathlib import Path

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QEvent, QObject, QPointF, Qt, QTimer, Signal, Slot
from PySide6.QtGui import QColor, QHideEvent, QIcon, QPalette, QPixmap, QShowEvent
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QHBoxLayout,
    QLabel,
    QPushButton,
    QSizePolicy,
    QTabWidget,
    QVBoxLayout,
    QWidget,
)

from app.device.position_history import joint_speeds
from app.robot.params.model import RobotParameters
from app.widgets.pulse_export import PlotExport
from app.widgets.pulse_series import (
    JOINT_COUNT,
    PulseSource,
    WindowSamples,
    around_range,
    column_spans,
    hold_gaps,
    hold_to,
    in_range,
    peak_decimate,
    reading_at,
    reading_text,
    span_text,
    wall_time_text,
)
from app.widgets.pulse_views import PulseCurve, pulse_view

REFRESH_HZ = 20
WINDOW_MINUTES = (1, 5, 10, 30, 60)
DEFAULT_WINDOW_MINUTES = 10
# Distinct on a light and on a dark background; the check boxes show the same colours.
JOINT_COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b")
CURSOR_REACH_PX = 4  # a sample further from the cursor than this is not its value, unless polls ran on there


class PlotView(Enum):
    PULSES = 0
    SPEED = 1


def limits_in_pulses(params: RobotParameters) -> list[tuple[int, int]]:
    """Each joint's soft limits (negative, positive) in pulses, for `set_limits`."""
    return [
        (
            params.degrees_to_pulses(j, params.limit(j).negative),
            params.degrees_to_pulses(j, params.limit(j).positive),
        )
        for j in range(1, JOINT_COUNT + 1)
    ]


def _swatch(colour: str) -> QIcon:
    pixmap = QPixmap(12, 12)
    pixmap.fill(QColor(colour))
    return QIcon(pixmap)


class PulsePlot(QWidget):
    """J1–J6 in pulses (one tab) and pulses/s (the other), x linked; see the module's docstring."""

    exported = Signal(object)  # Path written
    export_failed = Signal(str)  # why, in words

    def __init__(
        self,
        history: PulseSource | None = None,
        parent: QWidget | None = None,
        *,
        clock: Callable[[], float] = time.monotonic,
        wall_offset: float | None = None,
        held_until: Callable[[], float] | None = None,
    ) -> None:
        super().__init__(parent)
        self.setObjectName("pulse_plot")
        self._history = history
        self._pull = WindowSamples()
        self._clock = clock
        self._held_until = held_until
        self._until = -math.inf  # the history time the newest sample's values are held to, as last drawn
        # history times + offset = seconds since the epoch, which the date axis shows as local time
        self.wall_offset = time.time() - time.monotonic() if wall_offset is None else wall_offset
        self._window_s = DEFAULT_WINDOW_MINUTES * 60.0
        self._paused = False
        self._following = True
        self._limits: list[tuple[float, float]] | None = None
        self._times = np.empty(0)
        self._pulses = np.empty((0, JOINT_COUNT))
        self._speed_cache: tuple[np.ndarray, np.ndarray] | None = None  # derived when first needed
        self._shown_key: tuple[int, float, float] | None = None  # (count, first time, last time) drawn
        self._stale: set[PlotView] = set()  # views whose curves lag the samples (drawn when shown)
        self._cursor_x: float | None = None
        self.export = PlotExport(self)
        self.export.exported.connect(self.exported)
        self.export.export_failed.connect(self.export_failed)

        self._timer = QTimer(self)
        self._timer.setInterval(round(1000 / REFRESH_HZ))
        self._timer.timeout.connect(self.refresh)

        self._build()
        self._update_cursor_text()

    # --- building -------------------------------------------------------------------------------------
    def _build(self) -> None:
        palette = self.palette()
        background = palette.color(QPalette.ColorRole.Base)
        ink = palette.color(QPalette.ColorRole.Text)

        self._plots: dict[PlotView, pg.PlotWidget] = {}
        self._curves: dict[PlotView, list[PulseCurve]] = {}
        self._cursor_lines: dict[PlotView, pg.InfiniteLine] = {}
        self.tabs = QTabWidget(self)
        self.tabs.setDocumentMode(True)
        titles = {PlotView.PULSES: self.tr("Pulses"), PlotView.SPEED: self.tr("Speed")}
        units = {PlotView.PULSES: self.tr("pulses"), PlotView.SPEED: self.tr("pulses/s")}
        for view in PlotView:
            name = f"pulse_plot_{view.name.lower()}"
            widget, self._curves[view], self._cursor_lines[view] = pulse_view(
                name, units[view], JOINT_COLOURS, background, ink
            )
            box = widget.getPlotItem().getViewBox()
            box.sigRangeChangedManually.connect(self._on_range_changed_by_hand)
            box.sigXRangeChanged.connect(lambda *_, shown=view: self._stale.add(shown))
            box.sigResized.connect(lambda *_, shown=view: self._stale.add(shown))
            widget.scene().sigMouseMoved.connect(self._on_mouse_moved)
            widget.installEventFilter(self)  # the mouse leaving: the cursor goes
            self._plots[view] = widget
            self.tabs.addTab(widget, titles[view])
        # The time axes are linked by hand, at a change of tab: pyqtgraph's link would have the hidden view
        # clip and downsample its six curves at every move of the shown one.
        self._shown_view = PlotView.PULSES
        self.tabs.currentChanged.connect(self._on_tab_changed)

        pulses_item = self._plots[PlotView.PULSES].getPlotItem()
        self._limit_lines: list[tuple[pg.InfiniteLine, pg.InfiniteLine]] = []
        for colour in JOINT_COLOURS:
            pair = tuple(
                pg.InfiniteLine(
                    angle=0, movable=False, pen=pg.mkPen(colour, width=1, style=Qt.PenStyle.DashLine)
                )
                for _ in range(2)
            )
            for line in pair:
                line.setVisible(False)
                pulses_item.addItem(line, ignoreBounds=True)
            self._limit_lines.append(pair)  # type: ignore[arg-type]

        self.window_box = QComboBox(self)
        self.window_box.setObjectName("pulse_plot_window")
        for minutes in WINDOW_MINUTES:
            self.window_box.addItem(self.tr("{minutes} min").format(minutes=minutes), minutes)
        self.window_box.setCurrentIndex(WINDOW_MINUTES.index(DEFAULT_WINDOW_MINUTES))
        self.window_box.setToolTip(self.tr("How much of the past the plots show"))
        self.window_box.currentIndexChanged.connect(self._on_window_chosen)

        self.pause_button = QPushButton(self.tr("Pause"), self)
        self.pause_button.setCheckable(True)
        self.pause_button.setToolTip(self.tr("Freeze the plots; positions are still recorded"))
        self.pause_button.toggled.connect(self.set_paused)

        self.follow_button = QPushButton(self.tr("Follow"), self)
        self.follow_button.setCheckable(True)
        self.follow_button.setChecked(True)
        follow_tip = self.tr("Keep the newest samples in view (zooming or panning stops it)")
        self.follow_button.setToolTip(follow_tip)
        self.follow_button.toggled.connect(self.set_following)

        self.csv_button = QPushButton(self.tr("CSV…"), self)
        self.csv_button.setToolTip(self.tr("Save the samples of the visible time range as CSV"))
        self.csv_button.clicked.connect(lambda: self.export_csv())
        self.png_button = QPushButton(self.tr("PNG…"), self)
        self.png_button.setToolTip(self.tr("Save the plot as shown as a PNG image"))
        self.png_button.clicked.connect(lambda: self.export_png())

        self.joint_boxes: list[QCheckBox] = []
        joints = QHBoxLayout()
        joints.setContentsMargins(0, 0, 0, 0)
        for j, colour in enumerate(JOINT_COLOURS, start=1):
            box = QCheckBox(f"J{j}", self)
            box.setObjectName(f"pulse_plot_j{j}")
            box.setIcon(_swatch(colour))
            box.setChecked(True)
            box.setToolTip(self.tr("Show or hide J{joint}").format(joint=j))
            box.toggled.connect(lambda shown, joint=j: self.set_joint_visible(joint, shown))
            joints.addWidget(box)
            self.joint_boxes.append(box)
        joints.addStretch(1)

        controls = QHBoxLayout()
        controls.setContentsMargins(0, 0, 0, 0)
        buttons = (self.pause_button, self.follow_button, self.csv_button, self.png_button)
        for widget in (self.window_box, *buttons):
            controls.addWidget(widget)
        controls.addStretch(1)

        self.cursor_label = QLabel(self)
        self.cursor_label.setObjectName("pulse_plot_cursor")
        self.cursor_label.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.cursor_label.setSizePolicy(QSizePolicy.Policy.Ignored, QSizePolicy.Policy.Preferred)

        layout = QVBoxLayout(self)
        layout.setContentsMargins(2, 2, 2, 2)
        layout.setSpacing(2)
        layout.addLayout(controls)
        layout.addLayout(joints)
        layout.addWidget(self.tabs, 1)
        layout.addWidget(self.cursor_label)

    # --- the API for the window -------------------------------------------------------------------------
    def set_history(self, history: PulseSource | None) -> None:
        self._history = history
        self._pull.forget()
        self._shown_key = None
        if history is None:
            self._show(np.empty(0), np.empty((0, JOINT_COUNT)))
        else:
            self.refresh()

    def set_held_until(self, held_until: Callable[[], float] | None) -> None:
        """`held_until()`: the history time up to which the newest sample's values hold (from when the
        position is stale; inf: to now, as without one)."""
        self._held_until = held_until

    def set_limits(self, limits: Sequence[tuple[float, float]] | None) -> None:
        """Each joint's soft limits (negative, positive) in pulses, drawn as dashed lines; None: none."""
        self._limits = None if limits is None else [(float(n), float(p)) for n, p in limits]
        for j, pair in enumerate(self._limit_lines):
            for line, value in zip(pair, self._limits[j] if self._limits else (None, None), strict=True):
                if value is not None:
                    line.setValue(value)
            self._update_limit_visibility(j + 1)

    def limit_lines(self, joint: int) -> tuple[pg.InfiniteLine, pg.InfiniteLine]:
        return self._limit_lines[joint - 1]

    @property
    def window_seconds(self) -> float:
        return self._window_s

    def set_window_minutes(self, minutes: int) -> None:
        self.window_box.setCurrentIndex(WINDOW_MINUTES.index(minutes))  # -> _on_window_chosen

    @property
    def paused(self) -> bool:
        return self._paused

    @Slot(bool)
    def set_paused(self, paused: bool) -> None:
        """Paused, the plots keep what they show (zoom and pan still work); the history goes on recording."""
        self._paused = paused
        self.pause_button.blockSignals(True)
        self.pause_button.setChecked(paused)
        self.pause_button.blockSignals(False)
        self.pause_button.setText(self.tr("Resume") if paused else self.tr("Pause"))
        if not paused:
            self.refresh()

    @property
    def following(self) -> bool:
        return self._following

    @Slot(bool)
    def set_following(self, following: bool) -> None:
        """Following, the time axis ends at now and spans the window; zooming or panning by hand stops it."""
        self._following = following
        self.follow_button.blockSignals(True)
        self.follow_button.setChecked(following)
        self.follow_button.blockSignals(False)
        if following:
            self._follow(force=True)

    def joint_visible(self, joint: int) -> bool:
        return self.joint_boxes[joint - 1].isChecked()

    def set_joint_visible(self, joint: int, shown: bool) -> None:
        box = self.joint_boxes[joint - 1]
        if box.isChecked() != shown:
            box.setChecked(shown)  # -> here again through toggled
            return
        for view in PlotView:
            self._curves[view][joint - 1].setVisible(shown)
        self._update_limit_visibility(joint)
        self._follow(force=True)
        self._update_cursor_text()  # it lists the shown joints only

    @property
    def view(self) -> PlotView:
        return PlotView(self.tabs.currentIndex())

    def set_view(self, view: PlotView) -> None:
        self.tabs.setCurrentIndex(view.value)

    def plot_widget(self, view: PlotView) -> pg.PlotWidget:
        return self._plots[view]

    def curve(self, view: PlotView, joint: int) -> pg.PlotCurveItem:
        return self._curves[view][joint - 1]

    def shown_samples(self) -> tuple[np.ndarray, np.ndarray]:
        """The samples the plots hold now (history times, pulses), frozen while paused."""
        return self._times, self._pulses

    def visible_time_range(self) -> tuple[float, float]:
        """The x range in view, in the history's seconds."""
        low, high = self._box(self.view).viewRange()[0]
        return low - self.wall_offset, high - self.wall_offset

    def visible_samples(self) -> tuple[np.ndarray, np.ndarray]:
        """The samples shown within the visible time range: what a CSV export writes."""
        low, high = self.visible_time_range()
        return in_range(self._times, self._pulses, low, high)

    # --- pulling ----------------------------------------------------------------------------------------
    @property
    def refreshing(self) -> bool:
        """Whether the timer pulls from the history (only while the plot is shown)."""
        return self._timer.isActive()

    def showEvent(self, event: QShowEvent) -> None:
        super().showEvent(event)
        self._timer.start()
        self.refresh()

    def hideEvent(self, event: QHideEvent) -> None:
        self._timer.stop()
        super().hideEvent(event)

    @Slot()
    def refresh(self) -> None:
        """Pull the window from the history and redraw (the timer's slot). Paused, only a zoom or pan by hand
        is redrawn, from the samples held."""
        if self._paused:
            self._draw_stale()
            return
        fresh = changed = False  # fresh: a new history or window, both ranges refitted now
        now = self._clock()
        if self._history is not None:
            times, pulses = self._pull.pull(self._history, now - self._window_s)
            key = (len(times), float(times[0]), float(times[-1])) if len(times) else (0, 0.0, 0.0)
            if key != self._shown_key:
                fresh, changed = self._shown_key is None, True
                self._shown_key = key
                self._take(times, pulses)
        until = min(now, self._held_until()) if self._held_until is not None else now
        box = self._box(self.view)
        low, high = box.viewRange()[0]
        pixel = (high - low) / max(box.width(), 1.0)
        # Redrawn as the held line grows by a pixel, or once where it ends (the position turned stale then).
        if until != self._until and (until < now or abs(until - self._until) >= pixel):
            self._until = until
            self._stale = set(PlotView)
        # The range first: the curves are then cut to the range they are shown in once. A new sample
        # moves the ranges only as `_follow` says: a refit at every sample re-laid the value axis out.
        self._follow(force=fresh, changed=changed)
        self._draw_stale()

    def _show(self, times: np.ndarray, pulses: np.ndarray) -> None:
        self._take(times, pulses)
        self._follow(force=True)
        self._draw_stale()

    def _take(self, times: np.ndarray, pulses: np.ndarray) -> None:
        self._times, self._pulses = times, pulses
        self._speed_cache = None
        self._stale = set(PlotView)
        self._update_cursor_text()

    def _draw_stale(self) -> None:
        view = self.view
        if view not in self._stale:
            return
        self._stale.discard(view)
        box = self._box(view)
        low, high = box.viewRange()[0]
        samples = self._samples(view)
        times, values = around_range(*samples, low - self.wall_offset, high - self.wall_offset)
        newest = len(times) > 0 and times[-1] == samples[0][-1]
        if view is PlotView.PULSES:
            times, values = hold_gaps(times, values)
        times, values = peak_decimate(times, values, max(int(box.width()), 1))
        if newest:  # the arm stands where it was last read, to now or to when that turned stale
            times, values = hold_to(times, values, self._until)
        x = times + self.wall_offset
        if len(values):
            lows, highs = column_spans(values)  # NaN: a joint never reported in the range
            gaps = np.isnan(values).any(axis=0)
        for j, curve in enumerate(self._curves[view]):
            if not len(values):
                curve.set_points(x, np.empty(0), None, finite=True)
                continue
            bounds = None if np.isnan(lows[j]) else (float(lows[j]), float(highs[j]))
            curve.set_points(x, values[:, j], bounds, finite=not gaps[j])

    def _samples(self, view: PlotView) -> tuple[np.ndarray, np.ndarray]:
        """The samples a view shows: the pulses, or the speeds derived from them."""
        if view is PlotView.PULSES:
            return self._times, self._pulses
        if self._speed_cache is None:
            self._speed_cache = (self._times, joint_speeds(self._times, self._pulses))
        return self._speed_cache

    def _follow(self, force: bool = False, changed: bool = True) -> None:
        """While following: the time axis ends at now (to the pixel: a 10-minute window moves a pixel every
        0.75 s, not at every frame), the value axis holds the shown joints' values within it, refitted only
        when they leave it or fill less than a third of it (`force`: refitted now; not `changed`: the samples
        are those of the last call)."""
        if not self._following or self._paused:
            return
        box = self._box(self.view)
        pixel = self._window_s / max(box.width(), 1.0)
        high = math.ceil((self._clock() + self.wall_offset) / pixel) * pixel
        x_range: tuple[float, float] | None = (high - self._window_s, high)
        (x_now, y_now) = box.viewRange()
        if not force and _same(x_now, x_range, pixel):
            if not changed:
                return  # the same samples in the same range: the values' span is as it was
            x_range = None
        y_range = None
        values = self._value_span(x_range or (x_now[0], x_now[1]))
        if values is not None:
            low, high = values
            span = high - low or max(abs(high) * 0.1, 1.0)
            inside = y_now[0] <= low and high <= y_now[1]
            if force or not inside or y_now[1] - y_now[0] > 3 * span:
                y_range = (low - 0.1 * span, high + 0.1 * span)
        if x_range is not None or y_range is not None:
            box.setRange(xRange=x_range, yRange=y_range, padding=0)
            # The new transform now, before the curves are set: pyqtgraph would apply it when the paint
            # begins, and its items' changed geometry then asked for a second paint of the whole view.
            box.updateMatrix()

    def _box(self, view: PlotView) -> pg.ViewBox:
        return self._plots[view].getPlotItem().getViewBox()

    def _value_span(self, x_range: tuple[float, float]) -> tuple[float, float] | None:
        """The lowest and highest value of the shown joints in `x_range` and of the samples either side of it
        (the one before holds at the range's start); None without samples."""
        times, values = self._samples(self.view)
        shown = [j for j in range(JOINT_COUNT) if self.joint_boxes[j].isChecked()]
        _, visible = around_range(times, values, x_range[0] - self.wall_offset, x_range[1] - self.wall_offset)
        if not shown or not len(visible):
            return None
        lows, highs = column_spans(visible)  # NaN: a joint not reported in the range
        lows, highs = lows[shown], highs[shown]
        if np.isnan(lows).all():
            return None
        return float(np.fmin.reduce(lows)), float(np.fmax.reduce(highs))

    # --- the cursor -------------------------------------------------------------------------------------
    @Slot(object)
    def _on_mouse_moved(self, position: QPointF) -> None:
        item = self._plots[self.view].getPlotItem()
        box = item.getViewBox()
        if not box.sceneBoundingRect().contains(position):
            self.show_cursor_at(None)  # over an axis: no time to read
            return
        self.show_cursor_at(box.mapSceneToView(position).x())

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:
        # Not a view hidden by a change of tab: the cursor stays at its time on the other view.
        left = event.type() == QEvent.Type.Leave and isinstance(watched, QWidget) and watched.isVisible()
        if left and self._cursor_x is not None:
            self.show_cursor_at(None)
        return super().eventFilter(watched, event)

    def show_cursor_at(self, x: float | None) -> None:
        """The cursor at `x` (the axis's seconds since the epoch); None hides it."""
        self._cursor_x = x
        for line in self._cursor_lines.values():
            line.setVisible(x is not None)
            if x is not None:
                line.setValue(x)
        self._update_cursor_text()

    def cursor_text(self) -> str:
        return self.cursor_label.text()

    def _update_cursor_text(self) -> None:
        x = self._cursor_x
        if x is None:
            self.cursor_label.setText(self.tr("Move the mouse over the plot to read the values."))
            return
        speed = self.view is PlotView.SPEED
        times, values = self._samples(self.view)
        box = self._box(self.view)
        low, high = box.viewRange()[0]
        i = reading_at(times, x - self.wall_offset, CURSOR_REACH_PX * (high - low) / max(box.width(), 1.0))
        if i is None:
            self.cursor_label.setText(self.tr("{time}  no reading here").format(time=wall_time_text(x)))
            return
        moment = wall_time_text(float(times[i]) + self.wall_offset)
        shown = [j for j in range(1, JOINT_COUNT + 1) if self.joint_visible(j)]
        if not shown:
            self.cursor_label.setText(self.tr("{time}  no joint shown").format(time=moment))
            return
        numbers = "  ".join(f"J{j} {reading_text(values[i][j - 1])}" for j in shown)
        if speed:
            text = self.tr("{time}  {values} pulses/s").format(time=moment, values=numbers)
        else:
            text = self.tr("{time}  {values} pulses").format(time=moment, values=numbers)
        self.cursor_label.setText(text)

    # --- export -----------------------------------------------------------------------------------------
    def choose_csv_file(self) -> Path | None:
        """Asks where to save the CSV; tests replace it on the instance."""
        return self.export.choose_csv_file()

    def choose_png_file(self) -> Path | None:
        """Asks where to save the PNG; tests replace it on the instance."""
        return self.export.choose_png_file()

    def export_csv(self, path: Path | None = None) -> bool:
        """Writes the samples visible now (time, J1…J6) on a worker: taken before the file is asked for, as
        a following plot scrolls on meanwhile; none there: says so (`export_failed`) and asks nothing. False
        when nothing was started."""
        times, pulses = self.visible_samples()
        if not len(times):
            self.export_failed.emit(self.tr("No samples in the visible time range: nothing was exported."))
            return False
        path = path if path is not None else self.choose_csv_file()
        if path is None:
            return False
        return self.export.save_csv(path, times, pulses, self.wall_offset)

    def export_png(self, path: Path | None = None) -> bool:
        """The plot as shown now, with the shown joints' names in their colours and the date above it, as a
        PNG image written on a worker; False when nothing was started."""
        low, high = self._box(self.view).viewRange()[0]
        joints = [(f"J{j}", JOINT_COLOURS[j - 1]) for j in range(1, JOINT_COUNT + 1) if self.joint_visible(j)]
        image = self.export.render_png(self._plots[self.view].getPlotItem(), joints, span_text(low, high))
        path = path if path is not None else self.choose_png_file()
        if path is None:
            return False
        return self.export.save_png(path, image)

    # --- reactions --------------------------------------------------------------------------------------
    @Slot(int)
    def _on_window_chosen(self, index: int) -> None:
        self._window_s = WINDOW_MINUTES[index] * 60.0
        self._pull.forget()
        self._shown_key = None
        self.refresh()

    @Slot(int)
    def _on_tab_changed(self, _index: int) -> None:
        low, high = self._box(self._shown_view).viewRange()[0]
        self._shown_view = self.view
        self._box(self.view).setXRange(low, high, padding=0)
        self._follow(force=True)
        self._draw_stale()
        self._update_cursor_text()

    @Slot(object)
    def _on_range_changed_by_hand(self, _mask: object) -> None:
        if self._following:
            self.set_following(False)

    def _update_limit_visibility(self, joint: int) -> None:
        shown = self._limits is not None and self.joint_visible(joint)
        for line in self._limit_lines[joint - 1]:
            line.setVisible(shown)


def _same(now: Sequence[float], wanted: tuple[float, float], tolerance: float) -> bool:
    return abs(now[0] - wanted[0]) <= tolerance * 0.5 and abs(now[1] - wanted[1]) <= tolerance * 0.5
