"""Talking to the simulated controller through pyserial's sim:// URL, on a manual clock."""

from __future__ import annotations

import re
from pathlib import Path

import serial

from app.device.simulator import register_url_scheme
from app.resources import vendor_parameter_ini

QUERY = 0x05
IDLE, FILE, HOMING, RUN, DEBUG, RESET = 0x10, 0x11, 0x12, 0x13, 0x14, 0x15
SOFT_RESET = 0x18


def open_sim(state: Path | None = None, **options: object) -> serial.SerialBase:
    register_url_scheme()
    query = {"clock": "manual", **options}
    if state is not None:
        query["state"] = str(state)
    url = "sim://?" + "&".join(f"{k}={v}" for k, v in query.items())
    return serial.serial_for_url(url, timeout=0)


def received(ser: serial.SerialBase) -> bytes:
    return ser.read(ser.in_waiting)


def lines(ser: serial.SerialBase) -> list[str]:
    """The complete CR LF lines waiting (GBK)."""
    data = received(ser)
    assert data == b"" or data.endswith(b"\r\n"), data
    return [x.decode("gbk") for x in data.split(b"\r\n")[:-1]]


def mode_of(ser: serial.SerialBase) -> int:
    assert ser.in_waiting == 0
    ser.write(bytes([QUERY]))
    answer = ser.read(1)
    assert len(answer) == 1, "0x05 was not answered"
    return answer[0]


def vendor_body() -> bytes:
    """The vendor's Parameter.ini without its three header lines (what slot INI holds)."""
    return vendor_parameter_ini().split(b"\r\n", 3)[3]


def vendor_value(key: str) -> float:
    m = re.search(rb"^" + re.escape(key.encode()) + rb"=([-0-9.]+)", vendor_body(), re.M)
    assert m is not None, key
    return float(m.group(1))


def with_values(body: bytes, **changes: object) -> bytes:
    """`body` with `key=value` lines changed (comments and the rest untouched)."""
    for key, value in changes.items():
        body, n = re.subn(rb"^(" + re.escape(key.encode()) + rb"=)[-0-9.]+", rb"\g<1>" + str(value).encode(),
                          body, flags=re.M)  # fmt: skip
        assert n == 1, key
    return body


def upload(ser: serial.SerialBase, target: str, body: bytes, name: bytes = b"test") -> list[str]:
    """0x11, the three-line header with the real length, the body; the replies; back to idle."""
    ser.write(bytes([FILE]) + f"WR={target}\r\n".encode() + name + b"\r\n" + f"{len(body)}\r\n".encode())
    ser.write(body)
    replies = lines(ser)
    ser.write(bytes([IDLE]))
    return replies


def read_back(ser: serial.SerialBase, request: str) -> bytes:
    ser.write(bytes([FILE]) + f"WR={request}\r\n".encode())
    data = received(ser)
    ser.write(bytes([IDLE]))
    return data


def debug(ser: serial.SerialBase, *commands: str) -> None:
    """Into debug mode (from idle) and send the lines."""
    ser.write(bytes([DEBUG]) + b"".join(c.encode("gbk") + b"\r\n" for c in commands))


def teach(ser: serial.SerialBase) -> str:
    """`0`: the teach output, once every axis has stopped (advance until it comes)."""
    ser.write(b"0")
    for _ in range(200):
        if ser.in_waiting:
            break
        ser.controller.advance(0.05)
    (line,) = lines(ser)
    return line


def joints_of(teach_line: str) -> list[float]:
    assert teach_line.startswith("G00 "), teach_line
    return [float(part.split("=")[1]) for part in teach_line.split()[1:]]


def soft_limits_on(ser: serial.SerialBase, **changes: object) -> None:
    """Upload the vendor's parameter file with soft limits enforced (`_sIRQ=0`) and any other changes."""
    assert upload(ser, "INI", with_values(vendor_body(), _sIRQ=0, **changes)) == ["OK"]
