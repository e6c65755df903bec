"""The emergency stop where the mode the session knows is not the whole story: a file mode the controller
left by itself, run and homing mode left paused by the stop, file mode followed by polling, "not homed"
kept across connections."""

from __future__ import annotations

import pytest
from round_trip import PollWitness
from session_harness import Recorded, SimSession, wait_until
from test_emergency_stop import HOMING_FILE, LONG_PROGRAM, controller_with, open_bench

from app.device.emergency_stop import EStopPart
from app.device.events import JobFinished, JobKind
from app.device.file_transfer import read_back, upload
from app.device.jobs import JobCancelled
from app.device.link import Origin
from app.device.messages import ControlByte, Mode
from app.device.position_trust import PositionTrust
from app.device.protocol import Slot
from app.device.session import Session, SessionOptions

UNKNOWN_MODE_STOP = (EStopPart.STOP_BYTE, EStopPart.STOP_LINE, EStopPart.IDLE)


def open_quiet_bench(folder, flag_soft_rst: int) -> SimSession:
    """As `open_bench`, with mode polls too rare to come during a test: the session learns the mode only
    from jobs, so a mode the controller changed by itself stays unknown to it."""
    params = controller_with(folder, flag_soft_rst)
    events = Recorded()
    session = Session(events, SessionOptions(poll_hz=0.01), parameters=params)
    session.connect(f"sim://?state={folder}&clock=manual").result(5)
    assert session.link is not None
    assert wait_until(lambda: session.mode is Mode.IDLE)
    return SimSession(session, events, session.link.port.controller)


def advance(bench: SimSession, seconds: float) -> None:
    assert bench.controller.wait_received(len(bench.events.sent()), 5.0)
    bench.controller.advance(seconds)


def advance_until(bench: SimSession, done, timeout: float = 10.0) -> bool:
    """Let simulated time pass in 0.1 s steps until `done()`, while a job on the wall clock does its part."""

    def step() -> bool:
        if done():
            return True
        advance(bench, 0.1)
        return done()

    return wait_until(step, timeout)


def test_a_file_mode_the_controller_left_by_itself_still_gets_the_stops(tmp_path) -> None:
    bench = open_quiet_bench(tmp_path, 0)
    session, controller = bench.session, bench.controller
    try:
        assert upload(session, Slot.run(0), "long", LONG_PROGRAM).result(10).verified
        assert session.set_mode(Mode.FILE).result(5) is Mode.FILE  # the technician picked File
        # The console's !IDLE then !RUN: the controller leaves file mode and runs; the session, which
        # sees no 0x05 answer yet, still believes file mode.
        link = session.link
        session.send_control(ControlByte.IDLE)
        assert link.wait_sent(session.send_control(ControlByte.RUN), 5)
        advance(bench, 0.5)
        moved = controller.joints_deg
        assert controller.mode is Mode.RUN and moved[0] > 1.0
        assert session.mode is Mode.FILE
        assert session.emergency_stop() == UNKNOWN_MODE_STOP  # no transfer runs: file mode is not trusted
        assert advance_until(bench, lambda: controller.mode is Mode.IDLE)
        stopped = controller.joints_deg
        assert stopped[0] < 150.0 and controller.at_rest
        advance(bench, 2.0)
        assert controller.joints_deg == stopped
    finally:
        session.close()


def test_during_a_transfer_file_mode_is_trusted(tmp_path) -> None:
    bench = open_quiet_bench(tmp_path, 0)
    session, controller = bench.session, bench.controller
    try:
        assert upload(session, Slot.run(3), "x", "G06 T=1\n").result(10).verified
        assert session.set_mode(Mode.FILE).result(5) is Mode.FILE
        with controller.lock:  # the read-back's request cannot arrive: the job stays in its transfer
            before = len(bench.events.sent())
            job = read_back(session, Slot.run(3), 100)
            assert wait_until(lambda: b"WR=H_3" in bench.events.sent()[before:])
            assert session.emergency_stop() == (EStopPart.IDLE,)  # a `0` would be read as file text
        with pytest.raises(JobCancelled):
            job.result(5)
    finally:
        session.close()


@pytest.mark.parametrize("mode", [Mode.RUN, Mode.HOMING])
def test_after_the_stop_in_run_or_homing_mode_the_controller_is_brought_to_idle(tmp_path, mode) -> None:
    bench = open_bench(tmp_path, 0)
    session, controller = bench.session, bench.controller
    try:
        if mode is Mode.RUN:
            assert upload(session, Slot.run(0), "long", LONG_PROGRAM).result(10).verified
        else:
            assert upload(session, Slot.homing(), "homing", HOMING_FILE).result(10).verified
        assert session.set_mode(mode).result(5) is mode
        advance(bench, 0.5)
        assert controller.joints_deg[0] > 1.0
        assert session.emergency_stop() == (EStopPart.STOP_BYTE, EStopPart.IDLE)  # 0x18 is off
        # The 0x10 right after the pause was ignored while the arm braked; a job repeats it until idle.
        assert advance_until(bench, lambda: controller.mode is Mode.IDLE)
        assert wait_until(lambda: session.mode is Mode.IDLE)
        assert wait_until(
            lambda: any(e.kind is JobKind.MODE_CHANGE and e.ok for e in bench.events.of(JobFinished))
        )
        stopped = controller.joints_deg
        session.resume()  # Continue (F8): nothing to continue in idle
        advance(bench, 1.0)
        assert controller.mode is Mode.IDLE
        assert controller.joints_deg == stopped
    finally:
        session.close()


def test_with_soft_reset_on_no_idle_job_follows_the_stop(tmp_path) -> None:
    bench = open_bench(tmp_path, 1)
    session, controller = bench.session, bench.controller
    try:
        assert upload(session, Slot.run(0), "long", LONG_PROGRAM).result(10).verified
        assert session.set_mode(Mode.RUN).result(5) is Mode.RUN
        advance(bench, 0.5)
        finished = len(bench.events.of(JobFinished))
        assert session.emergency_stop()[-1] is EStopPart.SOFT_RESET
        assert wait_until(lambda: session.mode is Mode.IDLE)  # the reset left run mode
        probe = session.submit(JobKind.QUERY, lambda job: None)  # jobs run in order: past any follow-up
        probe.result(5)
        assert [e.kind for e in bench.events.of(JobFinished)[finished:]] == [JobKind.QUERY]
        assert controller.soft_resets == 1
    finally:
        session.close()


# --- file mode is polled while no transfer runs ---------------------------------------------------
def test_file_mode_left_by_the_controller_shows_in_the_next_poll(tmp_path) -> None:
    bench = open_bench(tmp_path, 0)
    session, controller = bench.session, bench.controller
    try:
        assert session.set_mode(Mode.FILE).result(5) is Mode.FILE
        polls = _polls(bench, 0)
        assert wait_until(lambda: _polls(bench, 0) > polls)
        assert session.mode is Mode.FILE  # unanswered in file mode: not taken for a silent controller
        assert session.state.is_open and session.health[1] == 0
        with controller.lock:
            controller.receive(bytes([ControlByte.IDLE]))  # its own button
        assert wait_until(lambda: session.mode is Mode.IDLE)
    finally:
        session.close()


def test_no_poll_goes_out_during_a_transfer(tmp_path) -> None:
    bench = open_bench(tmp_path, 0)
    session = bench.session
    try:
        assert session.set_mode(Mode.FILE).result(5) is Mode.FILE
        body = "G06 T=1 // " + "z" * 3000 + "\n"
        assert upload(session, Slot.run(4), "big", body, leave_file_mode=False).result(10).verified
        out = bench.events.traffic_out()
        first = next(i for i, t in enumerate(out) if b"WR=T_4" in t.data)
        last = max(i for i, t in enumerate(out) if b"WR=H_4" in t.data)
        assert not [t for t in out[first : last + 1] if t.origin is Origin.POLL]
    finally:
        session.close()


def test_text_sent_in_file_mode_stops_the_polls_there(tmp_path) -> None:
    """A technician typing a file's header and body by hand in the console: a 0x05 would land in the body."""
    bench = open_bench(tmp_path, 0)
    session, controller = bench.session, bench.controller
    try:
        assert session.set_mode(Mode.FILE).result(5) is Mode.FILE
        assert wait_until(lambda: _polls(bench, 0) > 0)  # file mode alone is polled
        link = session.link
        for line in ("WR=T_6", "by hand", "9"):
            assert link.wait_sent(session.send_line(line), 5)
        header_sent = len(bench.events.traffic_out())
        witness = PollWitness(poll_hz=20.0)  # as the bench's session
        try:
            witness.wait_polls(4)  # three poll periods and more: none may go out
        finally:
            witness.close()
        assert _polls(bench, header_sent) == 0
        assert link.wait_sent(session.send(b"G06 T=1\r\n"), 5)
        assert controller.wait_received(len(bench.events.sent()), 5)
        stored = controller.slot("T_6")
        assert stored is not None and stored.body == b"G06 T=1\r\n"
    finally:
        session.close()


def _polls(bench: SimSession, since: int) -> int:
    return sum(t.origin is Origin.POLL for t in bench.events.traffic_out()[since:])


# --- not homed, across connections ----------------------------------------------------------------
def test_reconnecting_keeps_not_homed_and_a_new_session_starts_trusted(tmp_path) -> None:
    bench = open_bench(tmp_path, 1)
    session = bench.session
    try:
        session.emergency_stop()
        assert wait_until(lambda: session.position_trust is PositionTrust.NOT_HOMED)
        session.disconnect()
        session.connect(f"sim://?state={tmp_path}&clock=manual").result(5)
        assert wait_until(lambda: session.mode is Mode.IDLE)
        # The counters restarted wherever the arm stood: another connection does not make them true.
        assert session.position_trust is PositionTrust.NOT_HOMED
    finally:
        session.close()
    fresh = Session(Recorded(), parameters=controller_with(tmp_path, 1))
    try:
        assert fresh.position_trust is PositionTrust.TRUSTED
    finally:
        fresh.close()
