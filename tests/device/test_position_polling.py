"""Position polling against sim:// (manual clocks, the controller's and the session's): started by any motion
command in debug mode, the samples in the history, stopped once the arm has stood still for a second, resumed
by the next motion command; since when positions are stale."""

from __future__ import annotations

import threading
from collections.abc import Iterator

import numpy as np
import pytest
from round_trip import flushed
from session_harness import Recorded, SimSession, connected_session, wait_until

from app.device import protocol
from app.device.link import Origin
from app.device.messages import ControlByte, Mode
from app.device.position_polling import MIN_STALE_S, STILL_S, PositionPolling, stale_after_s
from app.device.session import Session, SessionOptions
from app.device.simulator.clock import ManualClock
from app.robot.params.document import vendor_parameters

POSITION_QUERY = b"P=J1\r\n"


@pytest.fixture
def sim(tmp_path) -> Iterator[SimSession]:
    bench = connected_session(f"sim://?state={tmp_path}&clock=manual", clock=ManualClock(100.0))
    yield bench
    bench.session.close()


def _let_pass(sim: SimSession, seconds: float) -> None:
    """Time on the session's clock only: the arm stands as it is."""
    assert sim.clock is not None
    sim.clock.advance(seconds)


def _advance(sim: SimSession, seconds: float) -> None:
    """Time for the arm and the session alike."""
    sim.controller.advance(seconds)
    _let_pass(sim, seconds)


def _stands_still_for_a_second(sim: SimSession) -> None:
    """Polling goes on just short of `STILL_S` on the session's clock, and ends at it."""
    _let_pass(sim, 0.9 * STILL_S)
    assert sim.session.polling_positions
    _let_pass(sim, 0.2 * STILL_S)
    assert not sim.session.polling_positions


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
    session = sim.session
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
        _advance(sim, 0.05)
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
    _stands_still_for_a_second(sim)
    flushed(session)  # a round queued before it ended has gone out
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


def test_a_program_line_spelled_gg_starts_polling(sim) -> None:
    session, controller = sim.session, sim.controller
    session.set_mode(Mode.DEBUG).result(5)
    session.send_line("GG0 J1=10")  # G00 as protocol.md section 5 lets it be written
    assert wait_until(lambda: POSITION_QUERY in sim.events.sent())
    assert controller.wait_received(len(sim.events.sent()), 5)
    _advance(sim, 0.3)
    moved = round(_j1_pulses(sim))
    assert moved > 0  # the controller took it for a move
    assert _sampled_at(sim, moved)


def test_a_request_for_positions_polls_until_they_stand_still_then_stops(sim) -> None:
    session = sim.session
    session.set_mode(Mode.DEBUG).result(5)
    assert not session.polling_positions
    mark = len(sim.events.traffic_out())
    session.request_positions()  # what the jog pad asks before a jog
    assert wait_until(lambda: POSITION_QUERY in _sent_since(sim, mark))
    assert wait_until(lambda: session.positions.complete)
    _stands_still_for_a_second(sim)
    assert session.positions.stale_since is None  # nothing was sent that moves the arm


def test_run_mode_is_polled_only_where_the_setting_says_the_controller_answers(sim, tmp_path) -> None:
    sim.session.set_mode(Mode.RUN).result(5)
    assert _no_position_polls_over_mode_polls(sim)  # the default: not into a running program
    events = Recorded()
    clock = ManualClock()
    options = SessionOptions(poll_hz=20.0, poll_positions_in_programs=True, clock=clock.now)
    session = Session(events, options, parameters=vendor_parameters())
    try:
        session.connect(f"sim://?state={tmp_path}/answering&clock=manual").result(5)
        assert wait_until(lambda: session.mode is Mode.IDLE)
        session.set_mode(Mode.RUN).result(5)
        assert wait_until(lambda: POSITION_QUERY in events.sent())
        assert wait_until(lambda: len(session.history) > 0)
        assert session.positions.complete
        # The program runs on from every reading: stale a moment later, live again at the next one.
        clock.advance(1.0)
        readings = len(session.history)
        assert wait_until(lambda: len(session.history) > readings and session.positions.stale_since is None)
    finally:
        session.close()


def test_idle_mode_is_not_polled_and_a_line_it_ignores_leaves_the_positions_current(sim) -> None:
    session = sim.session
    session.set_mode(Mode.DEBUG).result(5)
    session.request_positions()
    assert wait_until(lambda: session.positions.complete)
    _stands_still_for_a_second(sim)
    session.set_mode(Mode.IDLE).result(5)
    session.send_line("G00 J1=30")  # ignored in idle: nothing moves, nothing to poll
    assert _no_position_polls_over_mode_polls(sim)
    _let_pass(sim, 10.0)
    assert session.positions.stale_since is None  # the arm stands where it was last read


def test_a_position_round_is_checked_and_queued_in_one_hold_of_the_sessions_lock(sim) -> None:
    """`suspend` takes the same lock: a round checked just before a job suspends polling cannot be queued
    after the job's 0x11 (where the controller would take `P=J1` for file text), however long the poller
    thread stalls between the two."""
    session = sim.session
    session.set_mode(Mode.DEBUG).result(5)
    held: list[bool] = []
    ask = session.log.ask

    def probing_ask(data, send):
        if POSITION_QUERY in data:

            def probe() -> None:  # another thread, as a job's `suspend`: it must not get the lock now
                got = session._lock.acquire(blocking=False)
                if got:
                    session._lock.release()
                held.append(not got)

            prober = threading.Thread(target=probe)
            prober.start()
            prober.join()
        return ask(data, send)

    session.log.ask = probing_ask
    session.request_positions()
    assert wait_until(lambda: len(held) >= 2)
    assert all(held)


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


def test_staleness_waits_a_few_poll_periods_at_a_low_rate() -> None:
    assert stale_after_s(0.1) == MIN_STALE_S  # 10 Hz: half a second all the same
    assert stale_after_s(1.0) == pytest.approx(2.5)
    clocks = _Clocks()
    polling = PositionPolling(clocks.mono, clocks.wall, period_s=1.0)  # 1 Hz
    polling.mode_seen(Mode.DEBUG)
    polling.motion_sent()
    polling.reading((1, 2, 3, 4, 5, 6), polled=True)
    read_at = clocks.wall()
    clocks.t += 1.0
    assert polling.stale_since() is None  # between two polls: no flicker
    polling.reading((2, 2, 3, 4, 5, 6), polled=True)
    read_at = clocks.wall()
    clocks.t += 2.0
    assert polling.stale_since() is None  # one reply late
    clocks.t += 0.6
    assert polling.stale_since() == read_at


@pytest.mark.parametrize("mode", [Mode.IDLE, Mode.FILE], ids=["idle", "file"])
def test_a_motion_line_in_a_mode_that_ignores_it_moves_nothing(mode) -> None:
    clocks = _Clocks()
    polling = PositionPolling(clocks.mono, clocks.wall)
    polling.mode_seen(Mode.DEBUG)
    polling.reading((1, 2, 3, 4, 5, 6), polled=True)
    polling.mode_seen(mode)
    polling.motion_sent()
    assert not polling.should_poll(mode)
    clocks.t += 10
    assert polling.stale_since() is None  # the reading still holds
    polling.mode_seen(Mode.DEBUG)
    assert not polling.should_poll(Mode.DEBUG)  # nothing moved meanwhile: nothing to poll


@pytest.mark.parametrize("mode", [None, Mode.DEBUG], ids=["not known", "debug"])
def test_a_motion_line_where_it_may_move_the_arm_makes_the_reading_stale(mode) -> None:
    clocks = _Clocks()
    polling = PositionPolling(clocks.mono, clocks.wall)
    polling.mode_seen(Mode.DEBUG)
    polling.reading((1, 2, 3, 4, 5, 6), polled=True)
    polling.mode_seen(mode)
    polling.reading((1, 2, 3, 4, 5, 6), polled=False)  # teach output: current as of now
    sent_at = clocks.wall()
    polling.motion_sent()
    clocks.t += 1
    assert polling.stale_since() == sent_at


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


class _TickingClocks(_Clocks):
    """A clock that never reads the same twice, as a real monotonic clock (manual ones may)."""

    def mono(self) -> float:
        self.t += 1e-6
        return self.t


def test_an_arm_at_rest_after_a_move_is_current_on_a_clock_that_always_ticks() -> None:
    clocks = _TickingClocks()
    polling = PositionPolling(clocks.mono, clocks.wall)
    polling.mode_seen(Mode.DEBUG)
    polling.motion_sent()
    polling.reading((1, 2, 3, 4, 5, 6), polled=True)
    clocks.t += STILL_S
    polling.reading((1, 2, 3, 4, 5, 6), polled=True)
    assert not polling.should_poll(Mode.DEBUG)  # stood still: polling ends
    clocks.t += 60
    assert polling.stale_since() is None  # and the last reading holds: nothing moves
