"""A `socket://` port whose peer is gone is closed all the same: no socket handle is left behind."""

from __future__ import annotations

import socket
import struct
import time

import serial

from app.device.link import close_port


def test_a_socket_whose_peer_reset_it_is_closed() -> None:
    listener = socket.create_server(("127.0.0.1", 0))
    host, port_number = listener.getsockname()[:2]
    port = serial.serial_for_url(f"socket://{host}:{port_number}", timeout=0.05)
    peer, _ = listener.accept()
    # The controller goes away with a reset: our side's shutdown then fails (ENOTCONN).
    peer.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, struct.pack("ii", 1, 0))
    peer.close()
    listener.close()
    deadline = time.monotonic() + 5.0
    while time.monotonic() < deadline:  # until the reset has arrived and a read says so
        try:
            port.read(1)
        except serial.SerialException:
            break
    sock = port._socket
    try:
        sock.shutdown(socket.SHUT_RDWR)
        shutdown_fails = False
    except OSError:
        shutdown_fails = True
    assert shutdown_fails, "the situation pyserial's close mishandles"
    close_port(port)
    assert sock.fileno() == -1  # closed: pyserial alone would have left it open
    assert not port.is_open
