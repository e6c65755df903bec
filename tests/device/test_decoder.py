"""The streaming decoder turns controller bytes into the same typed messages under any chunking."""

from __future__ import annotations

import itertools

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from app.device.decoder import Decoder
from app.device.messages import (
    Alarm,
    EchoLine,
    ErrorReply,
    Message,
    Mode,
    ModeReport,
    Ok,
    RawData,
    TeachForm,
    TeachPosition,
    Unknown,
    ValueReply,
)

_ERR_CHINESE = "ERR G00 J1=abc //中文".encode("gbk")

# A debug and run session as the controller sends it, each piece beside what it must decode to.
SESSION: list[tuple[bytes, list[Message]]] = [
    (b"\x00\x00\x07", []),  # noise while the adapter powers up, reported once text follows
    (b"OK\r\n", [Unknown("\x00\x00\x07", b"\x00\x00\x07"), Ok()]),
    (b"\x10", [ModeReport(Mode.IDLE)]),
    (b"\x14", [ModeReport(Mode.DEBUG)]),
    (b"ROBOTANNO 180521\r\n", [Unknown("ROBOTANNO 180521", b"ROBOTANNO 180521")]),
    (b"VE=100000\r\n", [ValueReply("VE", "100000", "VE=100000")]),
    (b"CYCP1=800000\r\n", [ValueReply("CYCP1", "800000", "CYCP1=800000")]),
    (b"H2=260.000\r\n", [ValueReply("H2", "260.000", "H2=260.000")]),
    (b"J1=-24000  \r\n", [ValueReply("J1", "-24000", "J1=-24000")]),
    (b"\r\n\r\n", []),
    (
        b"G00 J1=0.000 J2=12.500 J3=-90.000 J4=0.000 J5=-90.000 J6=0.000\r\n",
        [
            TeachPosition(
                TeachForm.JOINT,
                (0.0, 12.5, -90.0, 0.0, -90.0, 0.0),
                "G00 J1=0.000 J2=12.500 J3=-90.000 J4=0.000 J5=-90.000 J6=0.000",
            )
        ],
    ),
    (b"\x14", [ModeReport(Mode.DEBUG)]),
    (
        b"G20 X=368.000 Y=0.000 Z=438.500 A=0.000 B=180.000 C=0.000 D=0.000\r\n",
        [
            TeachPosition(
                TeachForm.CARTESIAN,
                (368.0, 0.0, 438.5, 0.0, 180.0, 0.0, 0.0),
                "G20 X=368.000 Y=0.000 Z=438.500 A=0.000 B=180.000 C=0.000 D=0.000",
            )
        ],
    ),
    (b"ALM LIMIT J2+\r\n", [Alarm("LIMIT J2+", "ALM LIMIT J2+", 2, 1)]),
    (b"ALM LIMIT J6-\r\n", [Alarm("LIMIT J6-", "ALM LIMIT J6-", 6, -1)]),
    (b"ALM LIMIT TX+\r\n", [Alarm("LIMIT TX+", "ALM LIMIT TX+", None, None)]),
    (b"ERR SERVO OFF\r\n", [ErrorReply("SERVO OFF", "ERR SERVO OFF")]),
    (_ERR_CHINESE + b"\r\n", [ErrorReply("G00 J1=abc //中文", "ERR G00 J1=abc //中文")]),
    (b"\x11", [ModeReport(Mode.FILE)]),
    (b"ERR header\r\n", [ErrorReply("header", "ERR header")]),
    (b"OK\r\n", [Ok()]),
    (b"ERR timeout\n", [ErrorReply("timeout", "ERR timeout")]),  # bare LF
    (b"\x10\x13", [ModeReport(Mode.IDLE), ModeReport(Mode.RUN)]),
    (b"G08 MOV V10=#5\r\n", [EchoLine("G08 MOV V10=#5")]),
    (b"G00 J1=10 J2=0 J3=-90 J4=0 J5=-90 J6=0\r\n", [EchoLine("G00 J1=10 J2=0 J3=-90 J4=0 J5=-90 J6=0")]),
    (b"g06 t=500\r\n", [EchoLine("g06 t=500")]),
    (b"G08 PRINT V10\r\n", [EchoLine("G08 PRINT V10")]),
    (b"V10=5\r\n", [ValueReply("V10", "5", "V10=5")]),
    (b"G08 PRINTF V2\r", [EchoLine("G08 PRINTF V2")]),  # lone CR
    (b"V2=12.500\r\n", [ValueReply("V2", "12.500", "V2=12.500")]),
    (b"G06 T=500\t \r\n", [EchoLine("G06 T=500")]),
    (b"\x80\xffOK\r\n", [Unknown("\ufffd\ufffdOK", b"\x80\xffOK")]),  # not GBK
    (b"ALM X\r\n", [Alarm("X", "ALM X")]),
    (b"\x13", [ModeReport(Mode.RUN)]),
    (b"G20 X=368.000 Y=0.000 Z=438.500\r\n", [EchoLine("G20 X=368.000 Y=0.000 Z=438.500")]),
]
SESSION_BYTES = b"".join(piece for piece, _ in SESSION)
SESSION_MESSAGES = [m for _, messages in SESSION for m in messages]


def decode_in_pieces(pieces: list[bytes], **kwargs: object) -> list[Message]:
    decoder = Decoder(**kwargs)  # type: ignore[arg-type]
    out: list[Message] = []
    for piece in pieces:
        out += decoder.feed(piece)
    return out


def split_at(data: bytes, cuts: list[int]) -> list[bytes]:
    bounds = [0, *sorted(cuts), len(data)]
    return [data[a:b] for a, b in itertools.pairwise(bounds)]


# --- the recorded session under every chunking --------------------------------------------------


def test_session_decodes_whole() -> None:
    assert decode_in_pieces([SESSION_BYTES]) == SESSION_MESSAGES


def test_session_decodes_piece_by_piece() -> None:
    decoder = Decoder()
    for piece, messages in SESSION:
        assert decoder.feed(piece) == messages


def test_session_decodes_one_byte_at_a_time() -> None:
    one_by_one = [SESSION_BYTES[i : i + 1] for i in range(len(SESSION_BYTES))]
    assert decode_in_pieces(one_by_one) == SESSION_MESSAGES


def test_session_decodes_split_at_every_point() -> None:
    for cut in range(len(SESSION_BYTES) + 1):
        assert decode_in_pieces(split_at(SESSION_BYTES, [cut])) == SESSION_MESSAGES, cut


@settings(max_examples=150, deadline=None)
@given(st.lists(st.integers(0, len(SESSION_BYTES)), max_size=40))
def test_session_decodes_in_random_chunks(cuts: list[int]) -> None:
    assert decode_in_pieces(split_at(SESSION_BYTES, cuts)) == SESSION_MESSAGES


def test_session_decodes_as_utf8_when_chosen() -> None:
    decoder = Decoder(encoding="utf-8")
    assert decoder.feed("ERR 中文\r\n".encode()) == [ErrorReply("中文", "ERR 中文")]
    decoder.set_encoding("gbk")
    assert decoder.encoding == "gbk"
    assert decoder.feed(_ERR_CHINESE + b"\r\n") == [ErrorReply("G00 J1=abc //中文", "ERR G00 J1=abc //中文")]


def test_unknown_encoding_is_refused() -> None:
    with pytest.raises(ValueError, match="gbk, utf-8"):
        Decoder(encoding="latin-1")
    with pytest.raises(ValueError, match="gbk, utf-8"):
        Decoder().set_encoding("utf-16")


# --- line classification ------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("line", "message"),
    [
        (b"ERR", ErrorReply("", "ERR")),
        (b"ERRATUM", Unknown("ERRATUM", b"ERRATUM")),
        (b"OKAY", Unknown("OKAY", b"OKAY")),
        (b"ERR a\tb", ErrorReply("a\tb", "ERR a\tb")),
        (b"_h0=203.5", ValueReply("_h0", "203.5", "_h0=203.5")),
        (b"VE=fast", Unknown("VE=fast", b"VE=fast")),
        (
            b"G00 J1=0.00 J2=0.000 J3=0.000 J4=0.000 J5=0.000 J6=0.000",
            EchoLine("G00 J1=0.00 J2=0.000 J3=0.000 J4=0.000 J5=0.000 J6=0.000"),
        ),
        (
            b"G00 J1=0.000 J2=0.000 J3=0.000 J4=0.000 J5=0.000",
            EchoLine("G00 J1=0.000 J2=0.000 J3=0.000 J4=0.000 J5=0.000"),
        ),
        (b"ALM LIMIT J7+", Alarm("LIMIT J7+", "ALM LIMIT J7+")),
    ],
)
def test_line_classification(line: bytes, message: Message) -> None:
    assert Decoder().feed(line + b"\r\n") == [message]


def test_value_reply_number() -> None:
    (reply,) = Decoder().feed(b"H2=260.000\r\n")
    assert isinstance(reply, ValueReply) and reply.number == 260.0


# --- mode bytes, garbage, overlong lines ---------------------------------------------------------


def test_mode_byte_inside_a_line_is_reported_and_the_line_carries_on() -> None:
    assert decode_in_pieces([b"VE=10\x1400\r\n"]) == [
        ModeReport(Mode.DEBUG),
        ValueReply("VE", "1000", "VE=1000"),
    ]


def test_garbage_inside_a_line_then_valid_text_on_the_same_line() -> None:
    assert decode_in_pieces([b"VE=1\x00\x01OK\r\n"]) == [Unknown("VE=1\x00\x01", b"VE=1\x00\x01"), Ok()]


def test_garbage_at_the_end_of_a_line_makes_it_unknown() -> None:
    assert decode_in_pieces([b"OK\x07\r\nOK\r\n"]) == [Unknown("OK\x07", b"OK\x07"), Ok()]


def test_garbage_line_then_a_valid_line() -> None:
    assert decode_in_pieces([b"\x1b[2J\x00\r\n", b"P", b"=VE\r\nVE=5\r\n"]) == [
        Unknown("\x1b", b"\x1b"),
        Unknown("[2J\x00", b"[2J\x00"),
        Unknown("P=VE", b"P=VE"),
        ValueReply("VE", "5", "VE=5"),
    ]


def test_an_endless_line_is_bounded_and_the_decoder_recovers() -> None:
    decoder = Decoder(max_line=64)
    out: list[Message] = []
    for i in range(100):
        out += decoder.feed(b"A" * 99 + (b"\x12" if i == 50 else b"B"))
        assert decoder.buffered <= 64
    assert out == [Unknown("A" * 64, b"A" * 64), ModeReport(Mode.HOMING)]
    assert decoder.feed(b"tail\r\nOK\r\n") == [Ok()]
    assert decoder.buffered == 0


def test_a_line_of_exactly_max_line_bytes_decodes() -> None:
    line = b"V1=" + b"7" * 13
    assert decode_in_pieces([line + b"\r\n"], max_line=16) == [ValueReply("V1", "7" * 13, line.decode())]
    assert decode_in_pieces([line + b"8\r\n"], max_line=16) == [Unknown(line.decode(), line)]


def test_an_overlong_line_in_one_chunk_is_cut_like_in_many() -> None:
    data = b"ERR " + "中".encode("gbk") * 40 + b"\r\nOK\r\n"
    whole = decode_in_pieces([data], max_line=21)
    assert whole == decode_in_pieces([data[i : i + 1] for i in range(len(data))], max_line=21)
    cut = data[:21]
    assert whole == [Unknown(cut.decode("gbk", errors="replace"), cut), Ok()]


@settings(max_examples=200, deadline=None)
@given(st.binary(max_size=300), st.lists(st.integers(0, 300), max_size=20))
def test_random_bytes_never_raise_and_any_chunking_agrees(data: bytes, cuts: list[int]) -> None:
    decoder = Decoder(max_line=24)
    out: list[Message] = []
    for piece in split_at(data, [min(c, len(data)) for c in cuts]):
        out += decoder.feed(piece)
        assert decoder.buffered <= 24
    assert out == decode_in_pieces([data], max_line=24)
    assert all(not isinstance(m, RawData) for m in out)


@settings(max_examples=100, deadline=None)
@given(st.binary(max_size=200))
def test_random_bytes_then_a_valid_line_still_decodes(noise: bytes) -> None:
    out = decode_in_pieces([noise, b"\r\nVE=42\r\n"], max_line=64)
    assert out[-1] == ValueReply("VE", "42", "VE=42")


# --- raw read-back ------------------------------------------------------------------------------

_BODY = "G00 J1=0 //起点\r\nG08 MOV V10=#5\r\n".encode("gbk") + b"\x10\x14\x00 raw\r\n"


def test_raw_mode_delivers_exact_bytes_then_lines_resume() -> None:
    wire = _BODY + b"\x10OK\r\n"
    for cut in range(len(wire) + 1):
        decoder = Decoder()
        decoder.expect_raw(len(_BODY))
        out = decoder.feed(wire[:cut]) + decoder.feed(wire[cut:])
        raw = b"".join(m.data for m in out if isinstance(m, RawData))
        assert raw == _BODY
        assert [m for m in out if not isinstance(m, RawData)] == [ModeReport(Mode.IDLE), Ok()]
        assert decoder.raw_remaining == 0


@settings(max_examples=100, deadline=None)
@given(st.lists(st.integers(0, len(_BODY) + 6), max_size=12))
def test_raw_mode_in_random_chunks(cuts: list[int]) -> None:
    wire = _BODY + b"OK\r\n"
    decoder = Decoder()
    decoder.expect_raw(len(_BODY))
    out: list[Message] = []
    for piece in split_at(wire, [min(c, len(wire)) for c in cuts]):
        out += decoder.feed(piece)
        assert decoder.raw_remaining == max(
            0, len(_BODY) - sum(len(m.data) for m in out if isinstance(m, RawData))
        )
    assert b"".join(m.data for m in out if isinstance(m, RawData)) == _BODY
    assert out[-1] == Ok()


def test_end_raw_stops_a_short_read_back() -> None:
    decoder = Decoder()
    decoder.expect_raw(100)
    assert decoder.feed(b"abc\r\n") == [RawData(b"abc\r\n")]
    assert decoder.raw_remaining == 95
    assert decoder.end_raw() == 95
    assert decoder.raw_remaining == 0
    assert decoder.feed(b"OK\r\n") == [Ok()]


def test_lf_that_completes_a_line_before_raw_mode_is_not_body() -> None:
    decoder = Decoder()
    assert decoder.feed(b"OK\r") == [Ok()]
    decoder.expect_raw(4)
    assert decoder.feed(b"\nAB\r\n") == [RawData(b"AB\r\n")]


def test_a_line_begun_before_raw_mode_carries_on_after_it() -> None:
    decoder = Decoder()
    assert decoder.feed(b"V") == []
    decoder.expect_raw(2)
    assert decoder.feed(b"\r\nE=1\r\n") == [RawData(b"\r\n"), ValueReply("VE", "1", "VE=1")]


def test_reset_forgets_the_partial_line_and_raw_mode() -> None:
    decoder = Decoder()
    decoder.feed(b"garbage without end")
    decoder.expect_raw(10)
    decoder.reset()
    assert (decoder.buffered, decoder.raw_remaining) == (0, 0)
    assert decoder.feed(b"OK\r\n") == [Ok()]


@pytest.mark.parametrize("n", [-1, True, 1.5])
def test_expect_raw_refuses_a_bad_count(n: object) -> None:
    with pytest.raises(ValueError, match="byte count"):
        Decoder().expect_raw(n)  # type: ignore[arg-type]
