"""Which bytes the host writes count as motion (what starts position polling), in every spelling the
controller takes."""

from __future__ import annotations

import pytest

from app.device.motion_lines import moves_arm


@pytest.mark.parametrize(
    "line",
    [
        b"G00 J1=10",
        b"GG0 J1=10",
        b"gg1 J2=5",
        b"GG6 O=P1.1",
        b"G20 X=300 Y=0 Z=300 A=0 B=180 C=0",
        b"J1+",
        b"0",
    ],
)
def test_motion_lines_move_the_arm(line: bytes) -> None:
    assert moves_arm(line + b"\r\n")


@pytest.mark.parametrize(
    "line", [b"G07 VP=50", b"GG7 VP=50", b"G08 END", b"GG8 END", b"G09 COPYRIGHT", b"GG9 COPYRIGHT", b"P=J1"]
)
def test_settings_flow_and_queries_move_nothing(line: bytes) -> None:
    assert not moves_arm(line + b"\r\n")
