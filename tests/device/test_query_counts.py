"""Counts of value queries that will never be answered are forgotten: a `P=` sent in idle mode, one the
emergency stop dropped from the queue, one the controller took after leaving debug mode by itself."""

from __future__ import annotations

from session_harness import SimSession, connected_session, wait_until

from app.device.messages import ControlByte, Mode
from app.device.replies import value_query

DE = value_query("DE")


def _bench(tmp_path) -> SimSession:
    return connected_session(f"sim://?state={tmp_path}&clock=manual", poll_hz=2.0)


def _queries_in_debug_are_answered(bench: SimSession) -> None:
    session = bench.session
    assert session.set_mode(Mode.DEBUG).result(5) is Mode.DEBUG
    for _ in range(5):
        assert session.query("DE").result(5).name == "DE"
    assert session.log.unanswered(DE) == 0


def test_a_query_sent_in_idle_mode_is_not_waited_for(tmp_path) -> None:
    bench = _bench(tmp_path)
    session = bench.session
    try:
        assert session.mode is Mode.IDLE
        link = session.link
        assert link.wait_sent(session.send_line("P=DE"), 5)  # the console, in idle: the line is ignored
        assert session.log.unanswered(DE) == 0
        _queries_in_debug_are_answered(bench)
    finally:
        session.close()


def test_a_query_the_emergency_stop_dropped_is_not_waited_for(tmp_path) -> None:
    bench = _bench(tmp_path)
    session, controller = bench.session, bench.controller
    try:
        assert session.set_mode(Mode.DEBUG).result(5) is Mode.DEBUG
        written = len(bench.events.traffic_out())
        with controller.lock:  # the writer is held up in its next write: what follows stays queued
            session.send_line("P VE=10000")
            # that write is this line, or a poll queued just before it (both wait for the lock)
            assert wait_until(lambda: len(bench.events.traffic_out()) > written)
            session.send_line("P=DE")
            assert session.log.unanswered(DE) == 1
            session.emergency_stop()  # drops the queued `P=DE`: it never reaches the controller
            assert session.log.unanswered(DE) == 0
        assert wait_until(lambda: session.mode is Mode.IDLE)
        assert b"P=DE" not in bench.events.sent()
        _queries_in_debug_are_answered(bench)
    finally:
        session.close()


def test_a_query_taken_after_the_controller_went_idle_by_itself_is_forgotten_in_idle(tmp_path) -> None:
    bench = _bench(tmp_path)
    session, controller = bench.session, bench.controller
    try:
        assert session.set_mode(Mode.DEBUG).result(5) is Mode.DEBUG
        with controller.lock:
            controller.receive(bytes([ControlByte.IDLE]))  # its own button: the session still says debug
            session.send_line("P=DE")  # counted (debug answers it), taken in idle (ignored)
            assert session.log.unanswered(DE) == 1
        assert wait_until(lambda: session.mode is Mode.IDLE)  # the next poll shows idle
        assert session.log.unanswered(DE) == 0
        _queries_in_debug_are_answered(bench)
    finally:
        session.close()
