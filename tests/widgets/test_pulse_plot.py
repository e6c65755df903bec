"""The pulse plot: samples in the curves, held to now, speeds, hide and show, pause, limit lines, cursor, its
axis label, CSV and PNG."""

from __future__ import annotations

import csv
from datetime import datetime
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtCore import QPoint, QPointF, Qt
from PySide6.QtGui import QColor, QImage
from PySide6.QtTest import QTest

from app.robot.params.document import vendor_parameters
from app.widgets.pulse_plot import JOINT_COLOURS, WINDOW_MINUTES, PlotView, PulsePlot, limits_in_pulses

OFFSET = 1_780_000_000.0  # history seconds + this = the wall clock (a day in 2026)
STEP = 0.1  # the session's poll interval


class FakeHistory:
    """The one method the plot uses of app.device.position_history.PositionHistory, over a list."""

    def __init__(self) -> None:
        self.times: list[float] = []
        self.rows: list[list[float]] = []
        self.asked: list[float] = []

    def add(self, t: float, row: list[float]) -> None:
        self.times.append(t)
        self.rows.append(row)

    def window(self, seconds: float) -> tuple[np.ndarray, np.ndarray]:
        self.asked.append(seconds)
        times = np.array(self.times, dtype=np.float64)
        rows = np.array(self.rows, dtype=np.float64).reshape(-1, 6)
        if not len(times):
            return times, rows
        keep = times >= times[-1] - seconds
        return times[keep], rows[keep]


class Clock:
    def __init__(self, now: float = 1000.0) -> None:
        self.now = now

    def __call__(self) -> float:
        return self.now


def ramp(history: FakeHistory, clock: Clock, start: float, count: int, j2_rate: float = 0.0) -> None:
    """`count` samples from `start`, STEP apart: J1 at 100, J2 rising by `j2_rate` pulses/s, J3…J6 fixed."""
    for n in range(count):
        t = start + n * STEP
        history.add(t, [100.0, 5000.0 + j2_rate * n * STEP, -300.0, 0.0, 7.0, 8.0])
    clock.now = start + (count - 1) * STEP


@pytest.fixture
def clock() -> Clock:
    return Clock()


@pytest.fixture
def history() -> FakeHistory:
    return FakeHistory()


@pytest.fixture
def plot(qtbot, history, clock) -> PulsePlot:
    widget = PulsePlot(history, clock=clock, wall_offset=OFFSET)
    qtbot.addWidget(widget)
    widget.resize(800, 500)
    widget.show()
    qtbot.waitExposed(widget)
    return widget


def curve_data(plot: PulsePlot, view: PlotView, joint: int) -> tuple[np.ndarray, np.ndarray]:
    """What the curve draws, in the history's seconds (all samples in view while they are fewer than two
    a pixel)."""
    x, y = plot.curve(view, joint).getData()
    return (np.empty(0), np.empty(0)) if x is None else (np.asarray(x) - OFFSET, np.asarray(y))


def test_samples_appear_in_the_curves_on_the_plots_own_timer(qtbot, plot, history, clock):
    assert plot.refreshing
    ramp(history, clock, 1000.0, 50)
    qtbot.waitUntil(lambda: len(curve_data(plot, PlotView.PULSES, 1)[0]) == 50, timeout=2000)
    x, y = curve_data(plot, PlotView.PULSES, 1)
    np.testing.assert_allclose(x, history.times, atol=1e-6)
    np.testing.assert_array_equal(y, np.full(50, 100.0))
    np.testing.assert_array_equal(curve_data(plot, PlotView.PULSES, 3)[1], np.full(50, -300.0))
    low, high = plot.visible_time_range()
    assert high - low == pytest.approx(600.0)  # the default window: 10 minutes


def test_the_timer_runs_only_while_the_plot_is_shown(plot):
    assert plot.refreshing
    plot.hide()
    assert not plot.refreshing
    plot.show()
    assert plot.refreshing


def test_a_ramp_in_j2_shows_in_j2s_curves_only(plot, history, clock):
    ramp(history, clock, 1000.0, 40, j2_rate=250.0)
    plot.refresh()
    _, j2 = curve_data(plot, PlotView.PULSES, 2)
    assert len(j2) == 40 and np.all(np.diff(j2) > 0) and j2[-1] - j2[0] == pytest.approx(250.0 * 3.9)
    for joint in (1, 3, 4, 5, 6):
        assert np.ptp(curve_data(plot, PlotView.PULSES, joint)[1]) == 0
    plot.set_view(PlotView.SPEED)  # drawn once shown
    _, speed = curve_data(plot, PlotView.SPEED, 2)
    np.testing.assert_allclose(speed, np.full(40, 250.0))
    for joint in (1, 3, 4, 5, 6):
        np.testing.assert_array_equal(curve_data(plot, PlotView.SPEED, joint)[1], np.zeros(40))


def test_a_pause_in_polling_is_drawn_as_the_arm_standing_still(plot, history, clock):
    ramp(history, clock, 1000.0, 10, j2_rate=100.0)  # J2 at 5090 at t=1000.9
    history.add(1010.0, [100.0, 6000.0, -300.0, 0.0, 7.0, 8.0])  # the next motion, 9 s later
    clock.now = 1010.0
    plot.refresh()
    x, j2 = curve_data(plot, PlotView.PULSES, 2)
    # J2 held at its last value until one poll interval before the next sample
    assert x[-2] == pytest.approx(1010.0 - STEP) and j2[-2] == pytest.approx(5090.0)
    assert plot.shown_samples()[0].size == 11  # the held point is drawn, never exported


def test_a_full_window_is_drawn_at_two_points_a_pixel_with_its_peaks_and_in_full_when_zoomed(
    plot, history, clock
):
    ramp(history, clock, 1000.0, 6000)  # ten minutes at 10 Hz
    history.rows[2345][3] = 90_000.0  # one poll of J4 far off
    plot.refresh()
    width = plot.plot_widget(PlotView.PULSES).getPlotItem().getViewBox().width()
    x, j4 = curve_data(plot, PlotView.PULSES, 4)
    assert len(x) <= 2 * width + 20
    assert j4.max() == 90_000.0 and j4.min() == 0.0
    # Zoomed in by hand to 20 s: every sample there is drawn as it is.
    plot.set_following(False)
    spike = history.times[2345]
    plot.plot_widget(PlotView.PULSES).setXRange(OFFSET + spike - 10, OFFSET + spike + 10, padding=0)
    plot.refresh()
    x, j4 = curve_data(plot, PlotView.PULSES, 4)
    inside = [t for t in history.times if spike - 10 <= t <= spike + 10]
    np.testing.assert_allclose(x[1:-1], inside, atol=1e-6)  # and one each side, to the edges
    assert list(j4).count(90_000.0) == 1


def test_joints_not_reported_yet_start_at_their_first_reading(plot, history, clock, tmp_path):
    nan = float("nan")
    for n in range(10):  # J4…J6 answer from the sixth poll on
        history.add(1000.0 + n * STEP, [1.0, 2.0, 3.0, *([nan] * 3 if n < 5 else [4.0, 5.0, 6.0])])
    clock.now = 1000.9
    plot.refresh()
    _, j5 = curve_data(plot, PlotView.PULSES, 5)
    assert np.isnan(j5[:5]).all() and list(j5[5:]) == [5.0] * 5
    low, high = plot.plot_widget(PlotView.PULSES).getPlotItem().getViewBox().viewRange()[1]
    assert low < 1.0 and high > 6.0
    plot.set_view(PlotView.SPEED)
    plot.plot_widget(PlotView.SPEED).grab()  # the speeds of unknown joints are NaN too
    widget = plot.plot_widget(PlotView.PULSES)
    plot.set_view(PlotView.PULSES)
    plot.show_cursor_at(OFFSET + 1000.1)
    assert plot.cursor_text().endswith("J1 1  J2 2  J3 3  J4 —  J5 —  J6 — pulses")
    widget.grab()


def test_hide_and_show_a_joint(qtbot, plot, history, clock):
    ramp(history, clock, 1000.0, 20)
    plot.set_limits(limits_in_pulses(vendor_parameters()))
    plot.refresh()
    box = plot.joint_boxes[1]
    assert box.text() == "J2" and box.isChecked()
    box.click()
    assert not plot.joint_visible(2)
    assert not plot.curve(PlotView.PULSES, 2).isVisible() and not plot.curve(PlotView.SPEED, 2).isVisible()
    assert not any(line.isVisible() for line in plot.limit_lines(2))
    assert plot.curve(PlotView.PULSES, 1).isVisible() and all(
        line.isVisible() for line in plot.limit_lines(1)
    )
    plot.set_joint_visible(2, True)
    assert box.isChecked() and plot.curve(PlotView.PULSES, 2).isVisible()
    assert all(line.isVisible() for line in plot.limit_lines(2))


def test_a_pause_keeps_the_shown_data_while_samples_arrive(plot, history, clock):
    ramp(history, clock, 1000.0, 20, j2_rate=100.0)
    plot.refresh()
    before = curve_data(plot, PlotView.PULSES, 2)
    plot.pause_button.click()
    assert plot.paused and plot.pause_button.text() == "Resume"
    ramp(history, clock, 1002.0, 20, j2_rate=-100.0)
    plot.refresh()
    after = curve_data(plot, PlotView.PULSES, 2)
    np.testing.assert_array_equal(after[0], before[0])
    np.testing.assert_array_equal(after[1], before[1])
    plot.pause_button.click()
    assert not plot.paused and plot.pause_button.text() == "Pause"
    assert len(curve_data(plot, PlotView.PULSES, 2)[0]) == 40  # resumed: everything recorded meanwhile


def test_the_window_box_changes_the_window_and_the_time_axis(plot, history, clock):
    assert [plot.window_box.itemData(i) for i in range(plot.window_box.count())] == list(WINDOW_MINUTES)
    assert plot.window_box.currentText() == "10 min"
    ramp(history, clock, 1000.0, 20)
    plot.window_box.setCurrentIndex(0)
    low, high = plot.visible_time_range()
    pixel = 60.0 / plot.plot_widget(PlotView.PULSES).getPlotItem().getViewBox().width()
    assert high - low == pytest.approx(60.0)
    assert clock.now <= high <= clock.now + pixel  # it moves by whole pixels


def test_the_two_views_share_their_time_axis(plot, history, clock):
    ramp(history, clock, 1000.0, 20)
    plot.set_following(False)
    plot.plot_widget(PlotView.PULSES).setXRange(OFFSET + 1000.5, OFFSET + 1001.0, padding=0)
    plot.set_view(PlotView.SPEED)
    low, high = plot.plot_widget(PlotView.SPEED).getPlotItem().getViewBox().viewRange()[0]
    assert (low, high) == (pytest.approx(OFFSET + 1000.5), pytest.approx(OFFSET + 1001.0))


def test_panning_by_hand_stops_following(qtbot, plot, history, clock):
    ramp(history, clock, 1000.0, 20)
    plot.refresh()
    assert plot.following
    view = plot.plot_widget(PlotView.PULSES)
    centre = view.viewport().rect().center()
    QTest.mousePress(view.viewport(), Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, centre)
    for dx in range(5, 60, 5):
        QTest.mouseMove(view.viewport(), centre + QPoint(dx, 0))
    QTest.mouseRelease(
        view.viewport(), Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, centre + QPoint(60, 0)
    )
    qtbot.waitUntil(lambda: not plot.following, timeout=2000)
    assert not plot.follow_button.isChecked()
    panned = plot.visible_time_range()
    clock.now += 5.0
    plot.refresh()
    assert plot.visible_time_range() == panned
    plot.follow_button.click()
    pixel = plot.window_seconds / view.getPlotItem().getViewBox().width()
    assert clock.now <= plot.visible_time_range()[1] <= clock.now + pixel


def rows_of(image: QImage, colour: str) -> list[int]:
    wanted = QColor(colour).rgb()
    return [
        y
        for y in range(image.height())
        if sum(image.pixelColor(x, y).rgb() == wanted for x in range(0, image.width(), 2)) > 20
    ]


def test_soft_limits_are_dashed_lines_at_their_pulses(qtbot, plot):
    params = vendor_parameters()
    limits = limits_in_pulses(params)
    assert limits[0] == (
        params.degrees_to_pulses(1, params.limit(1).negative),
        params.degrees_to_pulses(1, params.limit(1).positive),
    )
    plot.set_limits(limits)
    for joint, (negative, positive) in enumerate(limits, start=1):
        assert [line.value() for line in plot.limit_lines(joint)] == [negative, positive]
        assert all(line.isVisible() for line in plot.limit_lines(joint))

    # Drawn where the axis puts those pulses: J1's limits alone, on a range a little wider than them.
    for joint in range(2, 7):
        plot.set_joint_visible(joint, False)
    negative, positive = limits[0]
    widget = plot.plot_widget(PlotView.PULSES)
    widget.setYRange(negative * 1.2, positive * 1.2, padding=0)
    qtbot.wait(1)  # the range applies on the next event loop turn
    box = widget.getPlotItem().getViewBox()
    image = widget.grab().toImage()
    ratio = image.height() / widget.height()
    drawn = rows_of(image, JOINT_COLOURS[0])
    for value in (negative, positive):
        expected = widget.mapFromScene(box.mapViewToScene(QPointF(0, value))).y() * ratio
        assert any(abs(row - expected) <= 1.5 for row in drawn), (value, expected, drawn)
    plot.set_limits(None)
    assert not any(line.isVisible() for line in plot.limit_lines(1))


def test_the_cursor_shows_the_time_and_the_six_values_under_it(qtbot, plot, history, clock):
    ramp(history, clock, 1000.0, 40, j2_rate=250.0)
    plot.refresh()
    assert "Move the mouse" in plot.cursor_text()
    widget = plot.plot_widget(PlotView.PULSES)
    plot.set_following(False)
    widget.setXRange(OFFSET + 1000.0, OFFSET + 1004.0, padding=0)  # 40 samples over 800 px
    box = widget.getPlotItem().getViewBox()
    target = 1000.0 + 20 * STEP  # the 21st sample: J2 at 5000 + 250 · 2.0
    low, high = box.viewRange()[1]
    point = widget.mapFromScene(box.mapViewToScene(QPointF(OFFSET + target, (low + high) / 2)))
    QTest.mouseMove(widget.viewport(), point)
    qtbot.waitUntil(lambda: "J2 5500" in plot.cursor_text(), timeout=2000)
    moment = datetime.fromtimestamp(OFFSET + target).astimezone().strftime("%H:%M:%S.%f")[:-3]
    assert plot.cursor_text() == f"{moment}  J1 100  J2 5500  J3 -300  J4 0  J5 7  J6 8 pulses"

    plot.set_view(PlotView.SPEED)
    assert plot.cursor_text() == f"{moment}  J1 0  J2 250  J3 0  J4 0  J5 0  J6 0 pulses/s"


def read_csv(path: Path) -> list[list[str]]:
    with path.open(encoding="utf-8", newline="") as f:
        return list(csv.reader(f))


def test_csv_export_holds_exactly_the_samples_of_the_visible_range(qtbot, plot, history, clock, tmp_path):
    ramp(history, clock, 1000.0, 100, j2_rate=10.0)
    plot.refresh()
    plot.set_following(False)
    plot.plot_widget(PlotView.PULSES).setXRange(OFFSET + 1002.05, OFFSET + 1004.05, padding=0)
    target = tmp_path / "pulses.csv"
    plot.choose_csv_file = lambda: target
    with qtbot.waitSignal(plot.exported, timeout=5000) as written:
        plot.csv_button.click()
    assert written.args == [target]
    rows = read_csv(target)
    assert rows[0] == ["time", "J1", "J2", "J3", "J4", "J5", "J6"]
    expected = [(t, r) for t, r in zip(history.times, history.rows, strict=True) if 1002.05 <= t <= 1004.05]
    assert len(rows) - 1 == len(expected) == 20
    for row, (t, values) in zip(rows[1:], expected, strict=True):
        assert datetime.fromisoformat(row[0]).timestamp() == pytest.approx(OFFSET + t, abs=1e-3)
        assert [float(v) for v in row[1:]] == pytest.approx(values)


def test_csv_export_cancelled_writes_nothing(plot, tmp_path):
    plot.choose_csv_file = lambda: None
    assert not plot.export_csv()
    assert list(tmp_path.iterdir()) == []


def test_png_export_writes_the_plot(qtbot, plot, history, clock, tmp_path):
    ramp(history, clock, 1000.0, 50, j2_rate=100.0)
    plot.refresh()
    plot.set_following(False)
    plot.plot_widget(PlotView.PULSES).setXRange(OFFSET + 1000.0, OFFSET + 1005.0, padding=0)
    target = tmp_path / "pulses.png"
    plot.choose_png_file = lambda: target
    with qtbot.waitSignal(plot.exported, timeout=5000):
        plot.png_button.click()
    image = QImage(str(target))
    assert not image.isNull()
    widget = plot.plot_widget(PlotView.PULSES)
    assert image.width() == widget.width() and image.height() > widget.height()  # the legend's line above
    assert rows_of(image, JOINT_COLOURS[2])  # J3's constant line is in it, as on the screen


def test_an_export_that_cannot_be_written_says_why(qtbot, plot, history, clock, tmp_path):
    ramp(history, clock, 1000.0, 10)
    plot.refresh()
    with qtbot.waitSignal(plot.export_failed, timeout=5000) as failed:
        plot.export_csv(tmp_path / "missing" / "pulses.csv")
    assert "Could not save" in failed.args[0]


def test_an_arm_standing_longer_than_the_window_is_drawn_flat_across_it_to_now(plot, history, clock):
    ramp(history, clock, 1000.0, 10, j2_rate=100.0)  # J2 ends at 5090 at 1000.9
    clock.now = 1000.9 + 700.0  # standing still for longer than the 10-minute window: no sample in it
    plot.refresh()
    low, _ = plot.visible_time_range()
    for joint, value in ((1, 100.0), (2, 5090.0), (3, -300.0)):
        x, y = curve_data(plot, PlotView.PULSES, joint)
        assert x[0] < low and x[-1] == pytest.approx(clock.now)  # from before the window's start to now
        assert set(y) == {value}
    y_low, y_high = plot.plot_widget(PlotView.PULSES).getPlotItem().getViewBox().viewRange()[1]
    assert y_low < -300.0 and y_high > 5090.0  # in view
    plot.set_view(PlotView.SPEED)
    x, speed = curve_data(plot, PlotView.SPEED, 2)
    assert x[-1] == pytest.approx(clock.now) and not speed.any()


def test_the_sample_before_the_window_gives_the_value_at_its_start(plot, history, clock):
    ramp(history, clock, 1000.0, 10, j2_rate=100.0)  # J2 at 5090 from 1000.9
    history.add(1650.0, [100.0, 6000.0, -300.0, 0.0, 7.0, 8.0])  # one reading eleven minutes on (a teach)
    clock.now = 1690.0
    plot.refresh()
    low, _ = plot.visible_time_range()
    assert low > 1000.9  # the ramp is before the window
    x, j2 = curve_data(plot, PlotView.PULSES, 2)
    assert np.interp(low, x, j2) == pytest.approx(5090.0)
    assert np.interp(1650.0 - 2 * STEP, x, j2) == pytest.approx(5090.0)  # held until just before the reading
    assert (x[-1], j2[-1]) == (pytest.approx(1690.0), 6000.0)  # and that one held to now


def test_the_values_are_held_only_until_the_position_turned_stale(plot, history, clock):
    ramp(history, clock, 1000.0, 10)
    clock.now = 1100.0
    plot.set_held_until(lambda: 1030.0)  # e.g. the link was lost then
    plot.refresh()
    assert curve_data(plot, PlotView.PULSES, 1)[0][-1] == pytest.approx(1030.0)
    plot.set_held_until(lambda: 900.0)  # stale before the newest sample: nothing held
    plot.refresh()
    assert curve_data(plot, PlotView.PULSES, 1)[0][-1] == pytest.approx(1000.9)
    plot.set_held_until(None)
    clock.now = 1101.0
    plot.refresh()
    assert curve_data(plot, PlotView.PULSES, 1)[0][-1] == pytest.approx(1101.0)


def test_after_the_first_pull_the_plot_asks_the_history_for_about_its_window_only(plot, history, clock):
    ramp(history, clock, 1000.0, 10)
    history.add(2990.0, [200.0, 5000.0, -300.0, 0.0, 7.0, 8.0])
    clock.now = 3000.0
    plot.refresh()  # the first pull looks for the sample before the window in the whole history
    history.asked.clear()
    for _ in range(30):  # the one at 2990 scrolls out of the window: it holds at the start from then on
        clock.now += 30.0
        plot.refresh()
    assert history.asked and max(history.asked) <= plot.window_seconds + 2.0
    x, j1 = curve_data(plot, PlotView.PULSES, 1)
    assert x[-1] == pytest.approx(clock.now) and set(j1) == {200.0}


def test_csv_export_writes_the_samples_in_view_when_csv_was_clicked(qtbot, plot, history, clock, tmp_path):
    plot.set_window_minutes(1)
    ramp(history, clock, 1000.0, 50, j2_rate=10.0)
    plot.refresh()
    target = tmp_path / "pulses.csv"

    def choose() -> Path:  # the dialog stays open two minutes: the plot follows on, the samples scroll out
        clock.now += 120.0
        plot.refresh()
        assert not len(plot.visible_samples()[0])
        return target

    plot.choose_csv_file = choose
    with qtbot.waitSignal(plot.exported, timeout=5000):
        plot.csv_button.click()
    rows = read_csv(target)
    assert len(rows) - 1 == 50 and float(rows[-1][2]) == pytest.approx(5000.0 + 10.0 * 4.9)


def test_csv_export_of_a_range_without_samples_says_so_and_writes_nothing(
    qtbot, plot, history, clock, tmp_path
):
    ramp(history, clock, 1000.0, 10)
    plot.refresh()
    plot.set_following(False)
    plot.plot_widget(PlotView.PULSES).setXRange(OFFSET + 900.0, OFFSET + 950.0, padding=0)
    asked: list[bool] = []
    plot.choose_csv_file = lambda: asked.append(True) or tmp_path / "pulses.csv"
    with qtbot.waitSignal(plot.export_failed, timeout=5000) as failed:
        plot.csv_button.click()
    assert failed.args == ["No samples in the visible time range: nothing was exported."]
    assert not asked and list(tmp_path.iterdir()) == []


def colour_count(image: QImage, colour: str) -> int:
    wanted = QColor(colour).rgb()
    return sum(
        image.pixelColor(x, y).rgb() == wanted for y in range(image.height()) for x in range(image.width())
    )


def test_the_png_names_the_shown_joints_in_their_colours_above_the_plot(
    qtbot, plot, history, clock, tmp_path
):
    ramp(history, clock, 1000.0, 50, j2_rate=100.0)
    plot.refresh()
    plot.set_joint_visible(4, False)
    target = tmp_path / "pulses.png"
    plot.choose_png_file = lambda: target
    with qtbot.waitSignal(plot.exported, timeout=5000):
        plot.png_button.click()
    image = QImage(str(target))
    strip = image.copy(0, 0, image.width(), image.height() - plot.plot_widget(PlotView.PULSES).height())
    assert strip.height() >= 12
    for joint, colour in enumerate(JOINT_COLOURS, start=1):
        assert (colour_count(strip, colour) >= 16) == (joint != 4), joint  # a stroke beside each name shown
    assert colour_count(strip, plot.palette().color(plot.palette().ColorRole.Text).name()) > 20  # the names


class FakeDialog:
    """QFileDialog's one static method the exports use: records where the dialog would start, cancels."""

    def __init__(self) -> None:
        self.starts: list[str] = []

    def getSaveFileName(self, _parent, _title, start, _filters) -> tuple[str, str]:
        self.starts.append(start)
        return "", ""


def test_the_export_dialogs_start_in_the_folder_given(plot, tmp_path, monkeypatch):
    from app.widgets import pulse_export

    dialog = FakeDialog()
    monkeypatch.setattr(pulse_export, "QFileDialog", dialog)
    plot.export.folder = tmp_path
    assert plot.choose_csv_file() is None and plot.choose_png_file() is None
    assert dialog.starts == [str(tmp_path / "joint-pulses.csv"), str(tmp_path / "joint-pulses.png")]


def zoomed_on_a_ramp(plot: PulsePlot, history: FakeHistory, clock: Clock, seconds: float) -> None:
    """40 samples from 1000 s (J2 rising 250 pulses/s), the time axis at 1000 … 1000 + `seconds`."""
    ramp(history, clock, 1000.0, 40, j2_rate=250.0)
    plot.refresh()
    plot.set_following(False)
    plot.plot_widget(PlotView.PULSES).setXRange(OFFSET + 1000.0, OFFSET + 1000.0 + seconds, padding=0)


def test_the_cursor_readout_goes_when_the_mouse_leaves_the_plot(qtbot, plot, history, clock):
    zoomed_on_a_ramp(plot, history, clock, 4.0)
    widget = plot.plot_widget(PlotView.PULSES)
    centre = widget.viewport().rect().center()
    for point in (centre + QPoint(0, 10), centre):  # a move, wherever an earlier test left the pointer
        QTest.mouseMove(widget.viewport(), point)
    qtbot.waitUntil(lambda: "J2 " in plot.cursor_text(), timeout=2000)  # between two polls: the nearest
    QTest.mouseMove(plot.pause_button, plot.pause_button.rect().center())
    qtbot.waitUntil(lambda: "Move the mouse" in plot.cursor_text(), timeout=2000)
    assert plot.cursor_text() == "Move the mouse over the plot to read the values."
    assert not plot._cursor_lines[PlotView.PULSES].isVisible()


def test_the_cursor_quotes_only_a_sample_within_a_few_pixels_and_the_joints_shown(plot, history, clock):
    zoomed_on_a_ramp(plot, history, clock, 10.0)  # about 80 px a second
    history.add(1009.0, [100.0, 9000.0, -300.0, 0.0, 7.0, 8.0])  # the next motion, five seconds later
    plot.refresh()
    plot.show_cursor_at(OFFSET + 1006.0)  # in between: the arm stood, no poll came
    far = datetime.fromtimestamp(OFFSET + 1006.0).astimezone().strftime("%H:%M:%S.%f")[:-3]
    assert plot.cursor_text() == f"{far}  no reading here"
    plot.show_cursor_at(OFFSET + 1009.5)  # past the newest sample by some 40 px
    assert plot.cursor_text().endswith("  no reading here")
    plot.show_cursor_at(OFFSET + 1002.0)
    moment = datetime.fromtimestamp(OFFSET + 1002.0).astimezone().strftime("%H:%M:%S.%f")[:-3]
    plot.set_joint_visible(3, False)
    assert plot.cursor_text() == f"{moment}  J1 100  J2 5500  J4 0  J5 7  J6 8 pulses"
    for joint in (1, 2, 4, 5, 6):
        plot.set_joint_visible(joint, False)
    assert plot.cursor_text() == f"{moment}  no joint shown"


@pytest.mark.parametrize("label", ["pulses", "脉冲", "脉冲/秒"])
def test_the_value_axis_label_lies_wholly_inside_the_plot(qtbot, plot, label):
    for view in PlotView:
        plot.set_view(view)
        axis = plot.plot_widget(view).getPlotItem().getAxis("left")
        axis.setLabel(label)
        qtbot.wait(1)  # laid out on the next turn of the event loop
        text = axis.label
        rect = text.mapRectToScene(text.boundingRect())  # its glyphs and their margin, rotated
        assert rect.left() >= 0.0, (view, rect)
