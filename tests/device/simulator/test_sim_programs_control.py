"""`python -m app sim --tcp … --control …`: a program waiting on an input, released from the control port."""

from __future__ import annotations

import select
import signal
import socket
import subprocess
import sys

IDLE, FILE, RUN = 0x10, 0x11, 0x13
PROGRAM = b"G07 RCM=0\r\nG06 I=P7.0\r\nG06 SCAN=I\r\nG08 PRINT V151\r\nG08 EXIT\r\n"


def recv_until(sock: socket.socket, end: bytes) -> bytes:
    data = b""
    while not data.endswith(end):
        chunk = sock.recv(4096)
        assert chunk, f"connection closed after {data!r}"
        data += chunk
    return data


def test_the_control_port_sets_an_input_that_a_running_program_waits_for() -> None:
    proc = subprocess.Popen(
        [sys.executable, "-m", "app", "sim", "--tcp", "127.0.0.1:0", "--control", "127.0.0.1:0"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    try:
        assert proc.stdout is not None
        assert select.select([proc.stdout], [], [], 20.0)[0], "the simulator did not start"
        serial_port = int(proc.stdout.readline().strip().rsplit(":", 1)[1])
        control_line = proc.stdout.readline().strip()
        assert control_line.startswith("control on 127.0.0.1:")
        control_port = int(control_line.rsplit(":", 1)[1])
        with socket.create_connection(("127.0.0.1", serial_port), timeout=5.0) as link, \
                socket.create_connection(("127.0.0.1", control_port), timeout=5.0) as control:  # fmt: skip
            link.sendall(
                bytes([FILE]) + b"WR=T_0\r\nwait\r\n" + str(len(PROGRAM)).encode() + b"\r\n" + PROGRAM
            )
            assert recv_until(link, b"\r\n") == b"OK\r\n"
            link.sendall(bytes([IDLE, RUN]))
            assert recv_until(link, b"\r\n") == b"G07 RCM=0\r\n"
            link.settimeout(0.5)
            try:
                early = link.recv(100)
            except TimeoutError:
                early = b""
            assert early == b""  # waiting for i07 low
            link.settimeout(5.0)
            control.sendall(b"input 7 0\n")
            assert recv_until(control, b"\r\n") == b"OK\r\n"
            assert recv_until(link, b"\r\n") == b"V151=0\r\n"
            control.sendall(b"input 99 1\nhelp\n")
            assert recv_until(control, b"\r\n") == b"ERR input 99 1\r\n"
            assert b"home J DEG|none" in recv_until(control, b"\r\n\r\n")
            link.sendall(b"\x05")
            assert link.recv(1) == bytes([IDLE])  # EXIT went idle
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(timeout=10.0) == 0
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        for stream in (proc.stdout, proc.stderr):
            if stream is not None:
                stream.close()
