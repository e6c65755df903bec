"""The pulse plot on the session's history against sim:// (manual clock): a hold-jog of J2 is a ramp in J2."""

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


def test_a_jog_of_j2_shows_as_a_ramp_in_j2(qtbot, studio) -> None:
    enter_debug_mode(studio)
    session, controller = studio.session, studio.controller
    plot = PulsePlot(session.history)
    qtbot.addWidget(plot)
    plot.resize(800, 500)
    plot.show()
    plot.set_window_minutes(1)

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
