"""The simulated controller as a process: on TCP (`python -m app sim --tcp`) and on a pseudo-terminal."""

from __future__ import annotations

import json
import select
import signal
import socket
import subprocess
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import pytest
import serial

DEBUG, IDLE = 0x14, 0x10


@contextmanager
def simulator(*args: str) -> Iterator[tuple[subprocess.Popen[str], str]]:
    """`python -m app sim …`, its first line of output; terminated (SIGTERM) at the end."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "app", "sim", *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    try:
        assert proc.stdout is not None
        ready, _, _ = select.select([proc.stdout], [], [], 20.0)
        assert ready, "the simulator did not start"
        yield proc, proc.stdout.readline().strip()
    finally:
        if proc.poll() is None:
            proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(timeout=10.0)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        if proc.stdout is not None:
            proc.stdout.close()
        if proc.stderr is not None:
            proc.stderr.close()


def recv_until(sock: socket.socket, end: bytes, size: int = 0) -> bytes:
    data = b""
    while not (data.endswith(end) and len(data) >= size):
        chunk = sock.recv(4096)
        assert chunk, f"connection closed after {data!r}"
        data += chunk
    return data


def test_tcp_server_answers_a_plain_socket_client_and_keeps_state_between_clients(tmp_path: Path) -> None:
    state = tmp_path / "state"
    with simulator("--tcp", "127.0.0.1:0", "--state", str(state)) as (proc, banner):
        assert banner.startswith("listening on 127.0.0.1:")
        port = int(banner.rsplit(":", 1)[1])
        with socket.create_connection(("127.0.0.1", port), timeout=5.0) as client:
            client.sendall(b"\x05")
            assert client.recv(1) == bytes([IDLE])
            client.sendall(bytes([DEBUG]) + b"G00 J1=0.25\r\nG09 COPYRIGHT\r\n")  # G09 waits for the move
            assert recv_until(client, b"\r\n") == b"ROBOTANNO 180521\r\n"
            client.sendall(b"P=J1\r\n")
            assert recv_until(client, b"\r\n") == b"J1=222\r\n"
            with socket.create_connection(("127.0.0.1", port), timeout=5.0) as second:
                assert second.recv(10) == b""  # one client at a time: the second is closed at once
        with socket.create_connection(("127.0.0.1", port), timeout=5.0) as again:
            again.sendall(b"\x05")
            assert again.recv(1) == bytes([DEBUG])  # the controller is still in debug mode
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(timeout=10.0) == 0
    position = json.loads((state / "position.json").read_text())
    assert position["joints_deg"][0] == pytest.approx(0.25)


def test_tcp_address_must_be_host_and_port() -> None:
    done = subprocess.run(
        [sys.executable, "-m", "app", "sim", "--tcp", "nonsense"], capture_output=True, text=True, timeout=20
    )
    assert done.returncode == 2
    assert "HOST:PORT" in done.stderr


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="pseudo-terminals of Linux")
def test_pty_mode_is_opened_with_pyserial() -> None:
    with simulator("--pty") as (proc, banner):
        kind, path = banner.split(" ", 1)
        assert kind == "pty"
        with serial.Serial(path, 115200, timeout=5.0) as port:
            port.write(b"\x05")
            assert port.read(1) == bytes([IDLE])
            port.write(bytes([DEBUG]) + b"P=CYCP2\r\n")
            assert port.read_until(b"\r\n") == b"CYCP2=326400\r\n"
        proc.send_signal(signal.SIGINT)  # Ctrl-C ends it cleanly too
        assert proc.wait(timeout=10.0) == 0
