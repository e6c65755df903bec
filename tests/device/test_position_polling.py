"""Position polling against sim:// (manual clock): started by any motion command in debug mode, the samples
in the history, stopped once the arm has stood still for a second, resumed by the next motion command."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pytest
from session_harness import Recorded, SimSession, connected_session, wait_until

from app.device import protocol
from app.device.link import Origin
from app.device.messages import ControlByte, Mode
from app.device.position_polling import STILL_S, PositionPolling
from app.device.session import Session, SessionOptions
from app.robot.params.document import vendor_parameters

POSITION_QUERY = b"P=J1\r\n"


@pytest.fixture
def sim(tmp_path) -> Iterator[SimSession]:
    bench = connected_session(f"sim://?state={tmp_path}&clock=manual")
    yield bench
    bench.session.close()


def _sent_since(sim: SimSession, mark: int) -> bytes:
    return b"".join(t.data for t in sim.events.traffic_out()[mark:])


def _mode_polls_since(sim: SimSession, mark: int) -> int:
    return sum(
        1
        for t in sim.events.traffic_out()[mark:]
        if t.origin is Origin.POLL and t.data == protocol.control(ControlByte.QUERY)
    )


def _no_position_polls_over_mode_polls(sim: SimSession, polls: int = 3) -> bool:
    """Nothing but 0x05 from the poller while `polls` mode polls (at 20 Hz in the harness) went out."""
    mark = len(sim.events.traffic_out())
    assert wait_until(lambda: _mode_polls_since(sim, mark) >= polls)
    return POSITION_QUERY not in _sent_since(sim, mark)


def _j1_pulses(sim: SimSession) -> float:
    return sim.controller.joints_pulses[0]


def _j1_sampled(sim: SimSession) -> float | None:
    latest = sim.session.history.latest()
    return None if latest is None else latest[1][0]


def _sampled_at(sim: SimSession, j1: float) -> bool:
    """The history's newest sample has J1 at `j1`: the poll after the clock's advance reached it."""
    return wait_until(lambda: _j1_sampled(sim) == j1)


def test_a_move_typed_in_debug_mode_is_polled_until_the_arm_stands_still(sim) -> None:
    session, controller = sim.session, sim.controller
    session.set_mode(Mode.DEBUG).result(5)
    assert _no_position_polls_over_mode_polls(sim)  # at rest nothing is polled
    assert not session.polling_positions

    session.send_line("G00 J1=30")
    assert wait_until(lambda: POSITION_QUERY in sim.events.sent())  # no jog, no request: the move did it
    start = _j1_pulses(sim)
    target = session.parameters.degrees_to_pulses(1, 30.0)
    for _ in range(200):
        if _j1_pulses(sim) == pytest.approx(target, abs=0.5):
            break
        controller.advance(0.05)
        assert _sampled_at(sim, round(_j1_pulses(sim)))
    else:
        pytest.fail("the move did not end")

    times, pulses = session.history.all()
    j1 = pulses[:, 0]
    assert j1[0] == pytest.approx(start) and j1[-1] == pytest.approx(target, abs=0.5)
    assert (np.diff(j1) >= 0).all()  # a ramp up to the target
    assert len(np.unique(j1)) > 10  # passing through many positions on its way
    assert (np.diff(times) >= 0).all()
    assert (pulses[:, 1:] == pulses[0, 1:]).all()  # the other joints stood
    assert session.positions.stale_since is None  # polled all the way

    # Standing still: polling ends a second after the last change, and nothing more is asked.
    assert wait_until(lambda: not session.polling_positions, timeout=STILL_S + 3)
    assert wait_until(lambda: _mode_polls_since(sim, 0) > 0)  # a round sent just before it went out
    assert _no_position_polls_over_mode_polls(sim)
    assert session.positions.stale_since is None  # it stands where it was last read

    # The next motion command resumes polling.
    mark = len(sim.events.traffic_out())
    session.send_line("G00 J1=0")
    assert wait_until(lambda: POSITION_QUERY in _sent_since(sim, mark))
    assert session.polling_positions


def test_a_jog_starts_polling_without_the_jog_pads_request(sim) -> None:
    session, controller = sim.session, sim.controller
    session.set_mode(Mode.DEBUG).result(5)
    session.jog(2, protocol.JogDirection.PLUS)
    assert wait_until(lambda: POSITION_QUERY in sim.events.sent())
    assert controller.wait_received(len(sim.events.sent()), 5)
    controller.advance(0.5)
    moved = round(controller.joints_pulses[1])
    assert moved > 0
    assert wait_until(lambda: (latest := session.history.latest()) is not None and latest[1][1] == moved)


def test_the_request_keeps_polling_at_rest(sim) -> None:
    session = sim.session
    session.set_mode(Mode.DEBUG).result(5)
    session.poll_positions(True)
    mark = len(sim.events.traffic_out())
    assert wait_until(lambda: POSITION_QUERY in _sent_since(sim, mark))
    session.poll_positions(False)
    assert wait_until(lambda: not session.polling_positions)


def test_a_request_for_positions_polls_until_they_stand_still_then_stops(sim) -> None:
    session = sim.session
    session.set_mode(Mode.DEBUG).result(5)
    assert wait_until(lambda: not session.polling_positions, timeout=5)
    mark = len(sim.events.traffic_out())
    session.request_positions()  # what the jog pad asks before a jog
    assert wait_until(lambda: POSITION_QUERY in _sent_since(sim, mark))
    assert wait_until(lambda: not session.polling_positions, timeout=5)  # nothing moved for a second
    assert session.positions.complete


def test_run_mode_is_polled_only_where_the_setting_says_the_controller_answers(sim, tmp_path) -> None:
    sim.session.set_mode(Mode.RUN).result(5)
    assert _no_position_polls_over_mode_polls(sim)  # the default: not into a running program
    events = Recorded()
    options = SessionOptions(poll_hz=20.0, poll_positions_in_programs=True)
    session = Session(events, options, parameters=vendor_parameters())
    try:
        session.connect(f"sim://?state={tmp_path}/answering&clock=manual").result(5)
        assert wait_until(lambda: session.mode is Mode.IDLE)
        session.set_mode(Mode.RUN).result(5)
        assert wait_until(lambda: POSITION_QUERY in events.sent())
        assert wait_until(lambda: len(session.history) > 0)
        assert session.positions.complete and session.positions.stale_since is None
    finally:
        session.close()


def test_idle_mode_is_not_polled(sim) -> None:
    assert sim.session.mode is Mode.IDLE
    sim.session.send_line("G00 J1=30")  # ignored in idle: nothing moves, nothing to poll
    assert _no_position_polls_over_mode_polls(sim)


class _Clocks:
    def __init__(self) -> None:
        self.t = 100.0

    def mono(self) -> float:
        return self.t

    def wall(self) -> float:
        return 1_000_000.0 + self.t


def test_stale_since_the_arm_may_have_moved_without_a_reading() -> None:
    clocks = _Clocks()
    polling = PositionPolling(clocks.mono, clocks.wall)
    polling.mode_seen(Mode.DEBUG)
    polling.reading((1, 2, 3, 4, 5, 6), polled=True)
    clocks.t += 10
    assert polling.stale_since() is None  # at rest since it was read
    polling.motion_sent()
    moved_at = clocks.wall()
    assert polling.should_poll(Mode.DEBUG)
    clocks.t += 0.2
    assert polling.stale_since() is None  # a moment's grace for the first reading
    clocks.t += 0.5
    assert polling.stale_since() == moved_at  # no reading came: stale since the command
    polling.reading((2, 2, 3, 4, 5, 6), polled=True)
    read_at = clocks.wall()
    assert polling.stale_since() is None
    clocks.t += 0.6
    assert polling.stale_since() == read_at  # moving, and no reading since that one
    polling.reading((2, 2, 3, 4, 5, 6), polled=True)
    clocks.t += STILL_S
    assert not polling.should_poll(Mode.DEBUG)  # stood still for a second
    assert polling.stale_since() is None


def test_a_program_mode_that_never_answers_is_no_longer_polled() -> None:
    clocks = _Clocks()
    polling = PositionPolling(clocks.mono, clocks.wall, poll_programs=True)
    polling.mode_seen(Mode.RUN)
    for _ in range(5):
        assert polling.should_poll(Mode.RUN)
        polling.round_sent()
    assert not polling.should_poll(Mode.RUN)
    polling.reading((0,) * 6, polled=False)  # an echoed line: still not an answer to the polls
    assert not polling.should_poll(Mode.RUN)
    clocks.t += 1
    assert polling.stale_since() is not None  # the program runs on from the echoed line
    polling.mode_seen(Mode.IDLE)
    polling.mode_seen(Mode.RUN)
    assert polling.should_poll(Mode.RUN)  # asked again in a new run
