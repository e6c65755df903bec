"""Benchmark of the streaming decoder: MB/s of realistic controller traffic fed in 4 KiB chunks."""

from __future__ import annotations

from harness import benchmark, median_seconds

from app.device.decoder import Decoder
from app.device.messages import Unknown

# One cycle of a run with RCM=1 and PRINT output, debug replies and teach output, mode answers.
_CYCLE = b"".join(
    [
        b"\x13",
        b"G00 J1=10 J2=0 J3=-90 J4=0 J5=-90 J6=0\r\n",
        b"G08 MOV V10=#5\r\n",
        b"G08 PRINT V10\r\n",
        b"V10=5\r\n",
        b"G08 PRINTF V2\r\n",
        b"V2=12.500\r\n",
        b"G20 X=300 Y=200 Z=270 A=0 B=150 C=0 D=0 MOV V20=#1\r\n",
        b"G06 T=500\r\n",
        b"\x14",
        b"G00 J1=0.000 J2=12.500 J3=-90.000 J4=0.000 J5=-90.000 J6=0.000\r\n",
        b"G20 X=368.000 Y=0.000 Z=438.500 A=0.000 B=180.000 C=0.000 D=0.000\r\n",
        b"VE=100000\r\n",
        b"H2=260.000\r\n",
        b"ALM LIMIT J2+\r\n",
        "ERR G00 J1=abc //起点\r\n".encode("gbk"),
        b"OK\r\n",
        b"ROBOTANNO 180521\r\n",
    ]
)
_TRAFFIC = _CYCLE * (4_000_000 // len(_CYCLE))
_CHUNK = 4096


def _decode_all() -> int:
    decoder = Decoder()
    count = 0
    for i in range(0, len(_TRAFFIC), _CHUNK):
        count += len(decoder.feed(_TRAFFIC[i : i + _CHUNK]))
    return count


@benchmark("decoder_mb_per_s", "MB/s", ">= 5")
def decoder_mb_per_s() -> float:
    """Realistic traffic (~4 MB, mode bytes, teach output, replies, echoes, GBK) in 4 KiB chunks."""
    messages = Decoder().feed(_CYCLE)
    assert not any(isinstance(m, Unknown) and m.text != "ROBOTANNO 180521" for m in messages)
    seconds = median_seconds(_decode_all, repeat=3, warmup=1)
    return len(_TRAFFIC) / 1e6 / seconds
