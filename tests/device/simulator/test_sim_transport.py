"""The sim:// port behaves like a pyserial port on a real UART: timeouts, buffers, line rate, faults.

And its cable can be pulled and put back."""

from __future__ import annotations

import threading
import time

import pytest
import serial
from sim_wire import DEBUG, FILE, IDLE, mode_of, open_sim, received, upload

from app.device.simulator.urlhandler import protocol_sim

BYTE_TIME = 1 / 11_520


def test_the_handler_module_imports_on_its_own() -> None:
    # pyserial swallows import errors of handlers as "protocol not known"
    assert issubclass(protocol_sim.Serial, serial.SerialBase)


def test_registering_twice_is_harmless() -> None:
    from app.device.simulator import URL_HANDLER_PACKAGE, register_url_scheme

    register_url_scheme()
    register_url_scheme()
    assert serial.protocol_handler_packages.count(URL_HANDLER_PACKAGE) == 1


def test_unknown_options_are_refused() -> None:
    with pytest.raises(serial.SerialException, match="colour"):
        open_sim(colour="red")
    with pytest.raises(serial.SerialException, match="drop"):
        open_sim(drop=2)


def test_read_returns_what_is_there_within_the_timeout(sim: serial.SerialBase) -> None:
    sim.write(b"\x05\x05\x05")
    assert sim.in_waiting == 3
    assert sim.read(2) == bytes([IDLE, IDLE])
    sim.timeout = 0.05
    t0 = time.monotonic()
    assert sim.read(5) == bytes([IDLE])  # the rest did not come: partial after the timeout
    assert time.monotonic() - t0 >= 0.045
    sim.reset_input_buffer()
    assert sim.in_waiting == 0


def test_a_blocking_read_ends_with_cancel_read(sim: serial.SerialBase) -> None:
    sim.timeout = None
    got: list[bytes] = []
    reader = threading.Thread(target=lambda: got.append(sim.read(10)))
    reader.start()
    sim.write(b"\x05")
    deadline = time.monotonic() + 2.0
    while reader.is_alive() and time.monotonic() < deadline:  # the reader may not be blocked yet: again
        sim.cancel_read()
        reader.join(timeout=0.01)
    assert not reader.is_alive()
    assert got == [bytes([IDLE])]


def test_a_blocking_read_is_woken_by_data_from_another_thread(sim: serial.SerialBase) -> None:
    sim.timeout = 2.0
    got: list[bytes] = []
    reader = threading.Thread(target=lambda: got.append(sim.read(3)))
    reader.start()
    sim.write(bytes([DEBUG]) + b"P=J1\r\n")
    reader.join(timeout=3.0)
    assert got == [b"J1="]


def test_line_rate_runs_in_real_time_also_behind_a_manual_clock() -> None:
    ser = open_sim(line_rate=1)
    ser.timeout = 5.0
    try:
        body = b"x" * 1150 + b"\r\n"
        t0 = time.monotonic()
        ser.write(bytes([FILE]) + b"WR=T_1\r\nn\r\n" + str(len(body)).encode() + b"\r\n" + body)
        assert ser.read(4) == b"OK\r\n"
        sent = 1 + 8 + 3 + 6 + len(body)
        assert time.monotonic() - t0 >= (sent + 4) * BYTE_TIME * 0.95
        t1 = time.monotonic()
        ser.write(b"WR=H_1,2000\r\n")
        assert ser.read(len(body)) == body  # the read-back, at the same rate
        assert time.monotonic() - t1 >= (14 + len(body)) * BYTE_TIME * 0.95
    finally:
        ser.close()


def test_line_rate_makes_write_block_like_a_uart() -> None:
    ser = open_sim(clock="wall", line_rate=1)
    try:
        t0 = time.monotonic()
        ser.write(bytes([FILE]) + b"x" * 1200)
        elapsed = time.monotonic() - t0
        assert elapsed >= (1200 - 64) * BYTE_TIME * 0.95  # all but the transmit buffer is on the line
        ser.flush()
        assert time.monotonic() - t0 >= 1200 * BYTE_TIME * 0.95
        assert ser.out_waiting == 0
    finally:
        ser.close()


def test_a_write_timeout_ends_a_blocked_write() -> None:
    ser = open_sim(line_rate=1)
    ser.write_timeout = 0.02
    try:
        with pytest.raises(serial.SerialTimeoutException):
            ser.write(bytes([FILE]) + b"x" * 2000)
    finally:
        ser.close()


def test_wall_clock_runs_motion_by_itself() -> None:
    ser = open_sim(clock="wall")
    ser.timeout = 2.0
    try:
        ser.write(bytes([DEBUG]) + b"G00 J1=0.5\r\nG09 COPYRIGHT\r\n")  # G09 waits for the move
        assert ser.read_until(b"\r\n") == b"ROBOTANNO 180521\r\n"
        ser.write(b"P=J1\r\n")
        assert ser.read_until(b"\r\n") == b"J1=444\r\n"
        assert ser.controller.joints_deg[0] == 0.5
    finally:
        ser.close()


def test_added_latency_delays_both_ways() -> None:
    ser = open_sim(latency=0.1)
    ser.timeout = 5.0
    try:
        t0 = time.monotonic()
        ser.write(b"\x05")
        assert ser.read(1) == bytes([IDLE])
        assert time.monotonic() - t0 >= 0.2 * 0.95  # there and back
    finally:
        ser.close()


def test_dropped_bytes_are_lost() -> None:
    ser = open_sim(drop=1, seed=1)
    ser.write(b"\x05" * 20)
    ser.controller.advance(0.1)
    assert ser.in_waiting == 0
    ser.close()


def _corrupted_run(seed: int) -> bytes:
    ser = open_sim(corrupt=0.2, seed=seed)
    ser.write(bytes([DEBUG]) + b"P=VE\r\n" * 20)
    data = received(ser)
    ser.close()
    return data


def test_corruption_is_repeatable_with_a_seed() -> None:
    clean = b"VE=10000\r\n" * 20
    first, again, other = _corrupted_run(7), _corrupted_run(7), _corrupted_run(8)
    assert first == again
    assert first != clean
    assert first != other


def test_disconnect_after_n_bytes_raises_on_the_host_side() -> None:
    ser = open_sim(disconnect_after=5)
    ser.write(b"\x05\x05")  # two out, two back
    assert ser.read(2) == bytes([IDLE, IDLE])
    with pytest.raises(serial.SerialException):
        ser.write(b"\x05\x05")
    with pytest.raises(serial.SerialException):
        ser.read(1)
    with pytest.raises(serial.SerialException):
        _ = ser.in_waiting
    ser.close()


def test_unplug_and_replug_keep_the_controller(sim: serial.SerialBase) -> None:
    sim.write(bytes([DEBUG]))
    sim.cable.unplug()
    with pytest.raises(serial.SerialException):
        sim.write(b"\x05")
    sim.close()
    with pytest.raises(serial.SerialException):
        sim.open()  # the port is gone while the cable is out
    sim.cable.replug()
    sim.open()
    assert mode_of(sim) == DEBUG


def test_a_transfer_cut_by_a_pulled_cable_times_out_in_the_controller(sim: serial.SerialBase) -> None:
    assert upload(sim, "T_2", b"old\r\n") == ["OK"]
    sim.write(bytes([FILE]) + b"WR=T_2\r\nnew\r\n50\r\nG0")
    sim.cable.unplug()
    sim.controller.advance(2.5)
    sim.cable.replug()
    sim.close()
    sim.open()
    sim.write(b"WR=H_2,100\r\n")  # still file mode: the controller never saw a 0x10
    assert received(sim) == b"old\r\n"


def test_the_port_exposes_the_controller_state(sim: serial.SerialBase) -> None:
    from app.device.messages import Mode

    sim.write(bytes([DEBUG]))
    assert sim.controller.mode is Mode.DEBUG
    assert sim.controller.joints_deg == (0.0, 0.0, -90.0, 0.0, -90.0, 0.0)


def test_the_controller_counts_what_arrived_and_waits_for_a_write_held_off_by_its_lock(
    sim: serial.SerialBase,
) -> None:
    controller = sim.controller
    sim.write(b"\x05\x05")
    assert controller.bytes_received == 2
    with controller.lock:  # as a running `advance` holds it: the write below cannot arrive meanwhile
        writer = threading.Thread(target=lambda: sim.write(b"J1+\r\n"))
        writer.start()
        assert controller.bytes_received == 2
        assert controller.wait_received(7, timeout=5.0)  # waiting lets the write in
        assert not controller.wait_received(8, timeout=0.01)
    writer.join(timeout=2.0)
    assert controller.bytes_received == 7
