"""The pulse plot on the session's history against sim:// (manual clock): a hold-jog of J2 is a ramp in J2,
and the lines run on flat to now once the arm stands."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pytest
from motion_fixtures import MotionStudio, enter_debug_mode, open_studio

from app.device import protocol
from app.widgets.pulse_plot import PlotView, PulsePlot


@pytest.fixture
def studio(qtbot, tmp_path) -> Iterator[MotionStudio]:
    bench = open_studio(tmp_path)
    yield bench
    bench.close()


def _j2_sampled(studio: MotionStudio) -> float | None:
    latest = studio.session.history.latest()
    return None if latest is None else latest[1][1]


def _plot(qtbot, studio: MotionStudio) -> PulsePlot:
    plot = PulsePlot(studio.session.history)
    qtbot.addWidget(plot)
    plot.resize(800, 500)
    plot.show()
    plot.set_window_minutes(1)
    return plot


def _jog_j2(qtbot, studio: MotionStudio) -> int:
    """A hold-jog of J2 for three seconds, every poll recorded; where J2 ended (pulses)."""
    enter_debug_mode(studio)
    session, controller = studio.session, studio.controller
    session.jog(2, protocol.JogDirection.PLUS)  # held: the pad sends J2+ once and J20 on release
    for _ in range(12):
        studio.advance(0.25)
        moved = round(controller.joints_pulses[1])
        # the next poll after the advance has been answered and recorded
        qtbot.waitUntil(lambda m=moved: _j2_sampled(studio) == m, timeout=5000)
    session.jog_stop(2)
    studio.advance(0.25)
    end = round(controller.joints_pulses[1])
    qtbot.waitUntil(lambda: _j2_sampled(studio) == end, timeout=5000)
    return end


def test_a_jog_of_j2_shows_as_a_ramp_in_j2(qtbot, studio) -> None:
    plot = _plot(qtbot, studio)
    end = _jog_j2(qtbot, studio)

    def j2_drawn() -> np.ndarray:
        return plot.curve(PlotView.PULSES, 2).getData()[1]

    qtbot.waitUntil(lambda: j2_drawn() is not None and j2_drawn()[-1] == end, timeout=2000)  # its timer
    j2 = j2_drawn()
    assert np.all(np.diff(j2) >= 0) and len(np.unique(j2)) >= 12 and j2[-1] > j2[0]
    for joint in (1, 3, 4, 5, 6):
        assert np.ptp(plot.curve(PlotView.PULSES, joint).getData()[1]) == 0  # the others stood

    plot.set_view(PlotView.SPEED)
    speed = plot.curve(PlotView.SPEED, 2).getData()[1]
    assert speed.max() > 0 and speed.min() >= 0
    assert not plot.curve(PlotView.SPEED, 1).getData()[1].any()


def test_once_the_arm_stands_its_lines_run_on_flat_to_now(qtbot, studio) -> None:
    plot = _plot(qtbot, studio)
    end = _jog_j2(qtbot, studio)
    qtbot.waitUntil(lambda: not studio.session.polling_positions, timeout=5000)  # a second at rest
    newest, _ = studio.session.history.latest()

    def held() -> bool:  # on the plot's own timer, as time passes with no poll
        x, y = plot.curve(PlotView.PULSES, 2).getData()
        return x is not None and x[-1] - plot.wall_offset > newest + 0.3 and y[-1] == end

    qtbot.waitUntil(held, timeout=5000)
    x, y = plot.curve(PlotView.PULSES, 2).getData()
    assert x[-2] - plot.wall_offset == pytest.approx(newest) and y[-2] == end  # the newest sample, then held
