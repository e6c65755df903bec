"""The modes and their rules (protocol.md section 2), as the wire shows them."""

from __future__ import annotations

import pytest
import serial
from sim_wire import (
    DEBUG,
    FILE,
    HOMING,
    IDLE,
    RESET,
    RUN,
    SOFT_RESET,
    debug,
    lines,
    mode_of,
    received,
    upload,
    vendor_body,
    vendor_value,
    with_values,
)


def test_starts_idle_and_answers_the_query_with_one_raw_byte(sim: serial.SerialBase) -> None:
    sim.write(b"\x05")
    assert received(sim) == bytes([IDLE])  # one byte, no CR LF


@pytest.mark.parametrize("mode", [HOMING, RUN, DEBUG])
def test_each_mode_is_entered_from_idle_and_left_for_idle(sim: serial.SerialBase, mode: int) -> None:
    sim.write(bytes([mode]))
    assert mode_of(sim) == mode
    if mode in (HOMING, RUN):
        sim.write(b"0")  # 0x30 pause first
    sim.write(bytes([IDLE]))
    assert mode_of(sim) == IDLE


@pytest.mark.parametrize("first", [HOMING, RUN, DEBUG])
@pytest.mark.parametrize("second", [FILE, HOMING, RUN, DEBUG, RESET])
def test_a_mode_byte_is_taken_only_in_idle(sim: serial.SerialBase, first: int, second: int) -> None:
    sim.write(bytes([first, second]))
    assert mode_of(sim) == first


def test_run_mode_is_left_only_after_a_pause(sim: serial.SerialBase) -> None:
    sim.write(bytes([RUN, IDLE]))
    assert mode_of(sim) == RUN
    sim.write(b"0" + bytes([IDLE]))
    assert mode_of(sim) == IDLE


def test_leaving_run_mode_waits_until_the_arm_has_decelerated(sim: serial.SerialBase) -> None:
    sim.write(bytes([RUN]) + b"G00 J1=60\r\n")
    sim.controller.advance(1.0)
    sim.write(b"0" + bytes([IDLE]))
    assert mode_of(sim) == RUN  # still braking: the 0x10 was ignored
    sim.controller.advance(0.2)
    sim.write(bytes([IDLE]))
    assert mode_of(sim) == IDLE


def test_homing_without_a_program_stays_until_paused_and_left(sim: serial.SerialBase) -> None:
    sim.write(bytes([HOMING]))
    sim.controller.advance(5.0)
    assert mode_of(sim) == HOMING
    sim.write(bytes([IDLE]))
    assert mode_of(sim) == HOMING
    sim.write(b"0" + bytes([IDLE]))
    assert mode_of(sim) == IDLE


def test_run_mode_runs_motion_lines_and_pause_repeats_the_move_on_continue(sim: serial.SerialBase) -> None:
    sim.write(bytes([RUN]) + b"G00 J1=30\r\n")
    sim.controller.advance(1.0)
    sim.write(b"0")
    sim.controller.advance(0.5)
    stopped = sim.controller.joints_deg[0]
    assert 5.0 < stopped < 30.0
    sim.controller.advance(1.0)
    assert sim.controller.joints_deg[0] == stopped  # paused
    sim.write(bytes([RUN]))  # continue: the interrupted G00 runs again
    sim.controller.advance(5.0)
    assert sim.controller.joints_deg[0] == pytest.approx(30.0)


def test_a_dot_pause_goes_on_with_the_next_line(sim: serial.SerialBase) -> None:
    sim.write(bytes([RUN]) + b"G00 J1=30\r\nG00 J2=10\r\n")
    sim.controller.advance(1.0)
    sim.write(b".")
    sim.controller.advance(0.5)
    stopped = sim.controller.joints_deg[0]
    sim.write(bytes([RUN]))
    sim.controller.advance(5.0)
    assert sim.controller.joints_deg[0] == pytest.approx(stopped)
    assert sim.controller.joints_deg[1] == pytest.approx(10.0)


def test_debug_to_idle_at_once_while_the_motion_decelerates(sim: serial.SerialBase) -> None:
    debug(sim, "J1+")
    sim.controller.advance(1.0)
    sim.write(bytes([IDLE]))
    assert mode_of(sim) == IDLE
    before = sim.controller.joints_deg[0]
    sim.controller.advance(0.05)
    assert sim.controller.joints_deg[0] > before  # still braking
    sim.controller.advance(1.0)
    ve, ac, de = 10_000.0, vendor_value("_ac"), vendor_value("_de")
    pulses = ve * ve / (2 * ac) + ve * (1.0 - ve / ac) + ve * ve / (2 * de)
    assert sim.controller.joints_deg[0] == pytest.approx(pulses * 360 / vendor_value("_j1pul"))


def test_file_mode_does_not_answer_the_query(sim: serial.SerialBase) -> None:
    sim.write(bytes([FILE, 0x05]))
    sim.controller.advance(0.1)
    assert sim.in_waiting == 0
    sim.write(bytes([IDLE]))
    assert mode_of(sim) == IDLE


def test_reset_drives_every_joint_to_zero_then_goes_idle(sim: serial.SerialBase) -> None:
    debug(sim, "G00 J1=20 J2=10 J3=-45 J6=90")
    sim.controller.advance(10.0)
    sim.write(bytes([IDLE, RESET]))
    assert mode_of(sim) == RESET
    sim.write(bytes([IDLE]))  # reset cannot be left
    sim.controller.advance(0.5)
    assert mode_of(sim) == RESET
    assert sim.controller.joints_deg[5] != pytest.approx(0.0)
    sim.controller.advance(20.0)
    assert mode_of(sim) == IDLE
    assert sim.controller.joints_deg == pytest.approx((0.0,) * 6)


def test_lines_in_idle_mode_are_ignored(sim: serial.SerialBase) -> None:
    sim.write(b"P=VE\r\nJ1+\r\nG00 J1=10\r\nnonsense\r\n")
    sim.controller.advance(2.0)
    assert sim.in_waiting == 0
    assert sim.controller.joints_deg[0] == 0.0


def test_soft_reset_stops_at_once_and_restarts_idle_at_the_power_on_angles(sim: serial.SerialBase) -> None:
    debug(sim, "J1+", "J2-")
    sim.controller.advance(1.0)
    sim.write(bytes([SOFT_RESET]))
    assert mode_of(sim) == IDLE
    power_on = [vendor_value(f"_rePosJ{j}") for j in range(1, 7)]
    assert list(sim.controller.joints_deg) == pytest.approx(power_on)
    sim.controller.advance(1.0)
    assert list(sim.controller.joints_deg) == pytest.approx(power_on)


def test_soft_reset_acts_in_the_middle_of_a_file_body_and_keeps_the_slot(sim: serial.SerialBase) -> None:
    assert upload(sim, "T_1", b"G00 J1=1\r\n") == ["OK"]
    sim.write(bytes([FILE]) + b"WR=T_1\r\nnew\r\n100\r\nG00 J1=2" + bytes([SOFT_RESET]))
    assert mode_of(sim) == IDLE
    sim.write(bytes([FILE]) + b"WR=H_1,100\r\n")
    assert received(sim) == b"G00 J1=1\r\n"


def test_soft_reset_is_ignored_where_the_parameter_file_disables_it(sim: serial.SerialBase) -> None:
    assert upload(sim, "INI", with_values(vendor_body(), _flagSoftRst=0)) == ["OK"]
    debug(sim, "J1+")
    sim.controller.advance(0.5)
    sim.write(bytes([SOFT_RESET]))
    assert mode_of(sim) == DEBUG
    assert sim.controller.joints_deg[0] > 0.0


def test_zero_and_dot_stop_only_as_the_first_byte_of_a_line(sim: serial.SerialBase) -> None:
    debug(sim, "P J1=0")  # a line that holds a 0 is a line
    assert lines(sim) == []
    sim.write(b"0\r\n")  # the stop, then an empty line (ignored)
    (taught,) = lines(sim)
    assert taught.startswith("G00 J1=0.000")
    sim.write(b".\r\n")  # a stop without teach output
    sim.controller.advance(0.1)
    assert lines(sim) == []
