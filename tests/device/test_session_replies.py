"""Replies belong to their query: a late answer is taken by nobody, the poller's answers are not a job's,
and queries are answered while a move runs (the session against sim://)."""

from __future__ import annotations

import pytest
from session_harness import SimSession, connected_session, wait_until

from app.device.events import MessageReceived
from app.device.jobs import JobFailed
from app.device.messages import Mode, ValueReply
from app.device.positions import POSITION_QUERY_NAMES
from app.device.replies import value_query


def _debug_session(tmp_path, clock: str) -> SimSession:
    bench = connected_session(f"sim://?state={tmp_path}&clock={clock}", poll_hz=2.0)
    assert bench.session.set_mode(Mode.DEBUG).result(5) is Mode.DEBUG
    return bench


def _values(bench: SimSession, name: str) -> list[str]:
    return [
        e.message.value
        for e in bench.events.of(MessageReceived)
        if isinstance(e.message, ValueReply) and e.message.name == name
    ]


@pytest.mark.parametrize("clock", ["manual", "wall"])
def test_a_query_that_gave_up_during_a_move_leaves_its_late_answer_to_nobody(tmp_path, clock: str) -> None:
    bench = _debug_session(tmp_path, clock)
    session, controller = bench.session, bench.controller
    try:
        session.set_value("DE", 100_000)
        assert session.query("DE").result(5).number == 100_000
        session.move_joints({1: 0.5})  # about 0.15 s at VE 10,000
        assert wait_until(lambda: b"G00 J1=0.500\r\n" in bench.events.sent())
        assert controller.wait_received(len(bench.events.sent()), 5)  # the move has begun
        # Holding the controller's lock, as a controller does that answers a query only once its move
        # has ended: nothing the host writes is taken in until the block ends, then all of it in order.
        with controller.lock:
            with pytest.raises(JobFailed, match="no reply to P=DE"):
                session.query("DE", timeout=0.3).result(5)
            if clock == "manual":
                controller.advance(1.0)  # the move ends (on the wall clock it has, by now)
            session.set_value("DE", 200_000)
            asked = session.query("DE", timeout=5.0)
            # The second query is on its way behind the first, whose answer has not come yet.
            assert wait_until(lambda: session.log.unanswered(value_query("DE")) == 2)
        assert asked.result(5).number == 200_000
        assert wait_until(lambda: _values(bench, "DE")[-2:] == ["100000", "200000"])  # the late one came
        assert controller.at_rest and controller.joints_deg[0] == pytest.approx(0.5)
        assert session.log.unanswered(value_query("DE")) == 0
    finally:
        session.close()


def test_a_query_takes_its_own_answer_not_the_pollers_before_it(tmp_path) -> None:
    bench = _debug_session(tmp_path, "manual")
    session, controller = bench.session, bench.controller
    try:
        with controller.lock:
            session.request_positions()
            assert wait_until(lambda: session.log.unanswered(value_query("J1")) >= 1)
            session.set_value("J1", 5000)  # the poll before it is answered 0, the query after it 5000
            asked = session.query("J1")
            assert wait_until(lambda: session.log.unanswered(value_query("J1")) >= 2)
        assert asked.result(5).number == 5000
        assert wait_until(lambda: session.positions.pulses[0] == 5000)  # the poller's answers fed it too
        assert "0" in _values(bench, "J1")
    finally:
        session.close()


def test_positions_are_read_while_a_move_runs(tmp_path) -> None:
    bench = _debug_session(tmp_path, "manual")
    session, controller = bench.session, bench.controller
    try:
        session.move_joints({1: 90})  # about 8 s at VE 10,000
        assert wait_until(lambda: b"G00 J1=90.000\r\n" in bench.events.sent())
        assert controller.wait_received(len(bench.events.sent()), 5)
        controller.advance(2.0)
        jobs = [session.query(name, timeout=1.0) for name in POSITION_QUERY_NAMES]
        replies = [job.result(5) for job in jobs]  # the manual clock stands still: answered at once
        assert [r.name for r in replies] == list(POSITION_QUERY_NAMES)
        j1 = session.positions.degrees(session.parameters)[0]
        assert j1 is not None and 0.0 < j1 < 90.0
        assert j1 == pytest.approx(controller.joints_deg[0], abs=0.01)
        assert not controller.at_rest
    finally:
        session.close()
