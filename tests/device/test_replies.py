"""Matching replies to queries: the queries found in outgoing bytes, their count, and its forgetting."""

from __future__ import annotations

from app.device.messages import Mode, ModeReport, ValueReply
from app.device.replies import MODE_QUERY, MessageLog, OutstandingQueries, queries_in, value_query


class FakeClock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def _reply(name: str, value: str) -> ValueReply:
    return ValueReply(name, value, f"{name}={value}")


def test_queries_are_found_in_outgoing_bytes_in_wire_order() -> None:
    assert queries_in(b"\x05") == [MODE_QUERY]
    assert queries_in(b"P=J1\r\nP=J2\r\n") == [value_query("J1"), value_query("J2")]
    assert queries_in(b"J1+\r\n p = de // why\r\n") == [value_query("DE")]  # as the controller reads it
    assert queries_in(b"P VE=1000\r\nG00 J1=10\r\n") == []  # a setting, a move
    assert queries_in(b"P=VE") == []  # not a line yet


def test_a_reply_answers_the_oldest_query_of_its_kind() -> None:
    queries = OutstandingQueries(30.0, FakeClock())
    assert queries.sent(value_query("de")) == 0
    assert queries.sent(value_query("DE")) == 1
    assert queries.sent(MODE_QUERY) == 0
    queries.answered(value_query("DE"))
    assert queries.count(value_query("DE")) == 1
    assert queries.count(MODE_QUERY) == 1
    queries.answered(value_query("VE"))  # a reply nobody here asked for (a PRINT line) changes nothing
    assert queries.count(value_query("DE")) == 1


def test_a_query_never_answered_is_forgotten_after_a_while() -> None:
    clock = FakeClock()
    queries = OutstandingQueries(30.0, clock)
    queries.sent(value_query("J1"))
    clock.now += 20.0
    queries.sent(value_query("J1"))
    assert queries.count(value_query("J1")) == 2
    clock.now += 10.5  # the first is 30.5 s old: its reply was lost
    assert queries.count(value_query("J1")) == 1
    clock.now += 20.0
    assert queries.count(value_query("J1")) == 0
    assert queries.sent(value_query("J1")) == 0  # nothing left over: the table does not grow


def test_a_job_skips_the_replies_to_queries_ahead_of_its_own() -> None:
    log = MessageLog()
    log.ask(b"P=DE\r\n", lambda data: None)  # a query that gave up: its reply is still to come
    asked = log.ask(b"P=DE\r\n", lambda data: 7)
    assert asked.ticket == 7 and asked.kind == value_query("DE") and asked.ahead == {value_query("DE"): 1}
    log.add(ModeReport(Mode.DEBUG))
    log.add(_reply("DE", "100000"))  # late
    log.add(_reply("DE", "200000"))
    skip = asked.ahead[value_query("DE")]
    reply = log.wait_for(lambda m: isinstance(m, ValueReply), asked.mark, 0.0, lambda: False, skip=skip)
    assert reply == _reply("DE", "200000")
    assert log.unanswered(value_query("DE")) == 0


def test_a_reply_before_the_mark_is_counted_off_before_the_next_query_counts() -> None:
    log = MessageLog()
    log.ask(b"\x05", lambda data: None)
    log.add(ModeReport(Mode.IDLE))
    asked = log.ask(b"\x05", lambda data: None)
    assert asked.ahead == {MODE_QUERY: 0}
    log.forget()
    assert log.unanswered(MODE_QUERY) == 0
