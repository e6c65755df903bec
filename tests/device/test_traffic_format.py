"""How link traffic reads in the console: records split into lines and named control bytes (fixed times)."""

from __future__ import annotations

from datetime import datetime

from hypothesis import given, settings
from hypothesis import strategies as st

from app.device.link import Direction, Origin, Traffic
from app.device.traffic_format import (
    EntryKind,
    TrafficEntry,
    TrafficSplitter,
    format_entry,
    format_time,
    line_text,
)


def _in(time: float, data: bytes) -> Traffic:
    return Traffic(time, Direction.IN, data)


def _out(time: float, data: bytes, origin: Origin = Origin.USER) -> Traffic:
    return Traffic(time, Direction.OUT, data, origin)


def _shown(entries: list[TrafficEntry]) -> list[tuple[EntryKind, str]]:
    return [(e.kind, e.text) for e in entries]


def test_a_mixed_incoming_chunk_is_split_into_mode_byte_line_and_garbage() -> None:
    splitter = TrafficSplitter()
    entries = splitter.feed(_in(10.0, b"\x14VE=1\r\n\x01\xff"), "gbk")
    assert _shown(entries) == [(EntryKind.MODE, "0x14 DEBUG"), (EntryKind.LINE, "VE=1")]
    assert [e.data for e in entries] == [b"\x14", b"VE=1\r\n"]
    assert all(e.time == 10.0 and e.direction is Direction.IN and e.origin is None for e in entries)
    # The garbage has no line end yet: it waits, then shows as it is once it has waited long enough.
    assert splitter.has_unfinished
    assert splitter.flush("gbk", before=10.0) == []
    [rest] = splitter.flush("gbk", before=10.3)
    assert (rest.kind, rest.text, rest.data, rest.time) == (EntryKind.TEXT, "\\x01\\xff", b"\x01\xff", 10.0)
    assert not splitter.has_unfinished


def test_a_line_split_over_records_is_one_entry_stamped_when_it_ended() -> None:
    splitter = TrafficSplitter()
    assert splitter.feed(_in(1.0, b"V"), "gbk") == []
    assert splitter.feed(_in(2.0, b"E=100000\r"), "gbk") == []  # an LF may still follow the CR
    entries = splitter.feed(_in(3.0, b"\n\x10"), "gbk")
    assert _shown(entries) == [(EntryKind.LINE, "VE=100000"), (EntryKind.MODE, "0x10 IDLE")]
    assert entries[0].data == b"VE=100000\r\n" and entries[0].time == 3.0


def test_a_mode_byte_inside_a_line_is_shown_before_the_line_it_interrupted() -> None:
    entries = TrafficSplitter().feed(_in(1.0, b"VE=1\x1400\r\nJ1=0\n"), "gbk")
    assert _shown(entries) == [
        (EntryKind.MODE, "0x14 DEBUG"),
        (EntryKind.LINE, "VE=100"),
        (EntryKind.LINE, "J1=0"),
    ]
    assert entries[1].data == b"VE=100\r\n"


def test_a_lone_cr_ends_a_line() -> None:
    entries = TrafficSplitter().feed(_in(1.0, b"OK\rERR x\r\n"), "gbk")
    assert _shown(entries) == [(EntryKind.LINE, "OK"), (EntryKind.LINE, "ERR x")]


def test_the_stop_control_byte_and_the_stop_line_read_differently() -> None:
    splitter = TrafficSplitter()
    [byte] = splitter.feed(_out(1.0, b"0"), "gbk")
    [line] = splitter.feed(_out(2.0, b"0\r\n"), "gbk")
    assert (byte.kind, byte.text, byte.origin) == (EntryKind.CONTROL, "0x30 STOP", Origin.USER)
    assert (line.kind, line.text) == (EntryKind.LINE, "0")
    [debug] = splitter.feed(_out(3.0, b"\x14"), "gbk")
    assert (debug.kind, debug.text, debug.hex) == (EntryKind.CONTROL, "0x14 DEBUG", "14")


def test_an_upload_sent_in_pieces_reads_as_its_lines() -> None:
    splitter = TrafficSplitter()
    pieces = [b"WR=T_5\r\npick\r\n5\r\nG", b"0", b"0\r\n"]  # a lone b"0" inside a body is not a stop byte
    entries = splitter.feed_all([_out(float(i), p, Origin.UPLOAD) for i, p in enumerate(pieces)], "gbk")
    assert _shown(entries) == [(EntryKind.LINE, t) for t in ("WR=T_5", "pick", "5", "G00")]
    assert {e.origin for e in entries} == {Origin.UPLOAD}


def test_text_cut_short_does_not_run_into_the_next_sender() -> None:
    splitter = TrafficSplitter()
    assert splitter.feed(_out(1.0, b"G00 J1=1", Origin.UPLOAD), "gbk") == []  # the upload was cancelled
    entries = splitter.feed(_out(2.0, b"P=VE\r\n"), "gbk")
    assert _shown(entries) == [(EntryKind.TEXT, "G00 J1=1"), (EntryKind.LINE, "P=VE")]
    assert [e.origin for e in entries] == [Origin.UPLOAD, Origin.USER]


def test_polls_and_their_answers_are_marked() -> None:
    splitter = TrafficSplitter()
    records = [
        _out(1.0, b"\x05", Origin.POLL),
        _in(1.1, b"\x14"),  # a mode byte alone
        _out(2.0, b"P=J1\r\nP=J2\r\n", Origin.POLL),
        _out(2.0, b"\x05", Origin.POLL),
        _in(2.1, b"J1=24000\r\nJ2=0\r\n\x14"),  # answers to both polls in one read
        _out(3.0, b"P=VE\r\n"),
        _out(3.0, b"\x05", Origin.SYSTEM),
        _in(3.1, b"VE=100000\r\n\x14"),  # the user's answer, and a job's 0x05 answered with it
    ]
    entries = splitter.feed_all(records, "gbk")
    assert [(e.text, e.poll) for e in entries] == [
        ("0x05 QUERY", True),
        ("0x14 DEBUG", True),
        ("P=J1", True),
        ("P=J2", True),
        ("0x05 QUERY", True),
        ("J1=24000", True),
        ("J2=0", True),
        ("0x14 DEBUG", True),
        ("P=VE", False),
        ("0x05 QUERY", False),
        ("VE=100000", False),
        ("0x14 DEBUG", False),
    ]


def test_a_query_left_unanswered_before_0x10_does_not_take_a_later_polls_answer() -> None:
    records = [
        _out(1.0, b"\x05", Origin.SYSTEM),  # in file mode: never answered
        _out(2.0, b"\x10"),
        _out(3.0, b"\x05", Origin.POLL),
        _in(3.1, b"J1=0\r\n\x10"),
    ]
    entries = TrafficSplitter().feed_all(records, "gbk")
    assert (entries[-1].text, entries[-1].poll) == ("0x10 IDLE", True)


def test_lines_are_decoded_with_the_session_encoding_and_escaped() -> None:
    assert line_text("G00 J1=0 // 第一点\r\n".encode("gbk"), "gbk") == "G00 J1=0 // 第一点"
    assert line_text("第一点\r\n".encode(), "utf-8") == "第一点"
    assert line_text(b"A\tB\x7f\r\n", "gbk") == "A\\x09B\\x7f"
    assert line_text(b"\xff\xfe\n", "utf-8") == "\\xff\\xfe"
    [entry] = TrafficSplitter().feed(_in(1.0, "注释\r\n".encode("gbk")), "gbk")
    assert entry.text == "注释"


def test_a_row_reads_time_direction_origin_and_text_or_hex() -> None:
    wall = 1_700_000_000.123
    [entry] = TrafficSplitter().feed(_out(5.0, b"P=VE\r\n"), "gbk")
    clock = datetime.fromtimestamp(1_700_000_000).strftime("%H:%M:%S")
    assert format_entry(entry, wall - 5.0) == f"{clock}.123 OUT user   P=VE"
    assert format_entry(entry, wall - 5.0, hex_view=True) == f"{clock}.123 OUT user   50 3D 56 45 0D 0A"
    day = datetime.fromtimestamp(1_700_000_000).strftime("%Y-%m-%d")
    assert format_entry(entry, wall - 5.0, with_date=True).startswith(f"{day} {clock}.123 OUT")
    [answer] = TrafficSplitter().feed(_in(5.0, b"VE=1\r\n"), "gbk")
    assert format_entry(answer, wall - 5.0) == f"{clock}.123 IN         VE=1"


def test_time_stamps_round_to_the_millisecond() -> None:
    later = datetime.fromtimestamp(1_700_000_001).strftime("%H:%M:%S")
    assert format_time(1_700_000_000.9996) == f"{later}.000"
    assert format_time(1_700_000_000.0004).endswith(".000")
    assert format_time(1_700_000_000.0456).endswith(".046")


_STREAM = st.lists(
    st.sampled_from([b"VE=1", b"\r\n", b"\r", b"\n", b"\x10", b"\x14", b"G00 J1=0", b"\x01", "注".encode()]),
    max_size=30,
).map(b"".join)


@settings(max_examples=150, deadline=None)
@given(stream=_STREAM, cuts=st.lists(st.integers(min_value=0, max_value=400), max_size=8))
def test_any_chunking_of_incoming_bytes_reads_the_same(stream: bytes, cuts: list[int]) -> None:
    def read(chunks: list[bytes]) -> list[tuple[EntryKind, bytes, str]]:
        splitter = TrafficSplitter()
        entries = splitter.feed_all([_in(1.0, c) for c in chunks if c], "gbk") + splitter.flush("gbk")
        return [(e.kind, e.data, e.text) for e in entries]

    points = sorted({min(c, len(stream)) for c in cuts})
    chunks = [stream[a:b] for a, b in zip([0, *points], [*points, len(stream)], strict=True)]
    assert read(chunks) == read([stream])
