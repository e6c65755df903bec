"""Programs in the simulated controller, as the wire shows them: run and homing mode, echo and prints,
pauses, errors, inputs, HOME seeks, serial lines in between (manual clock)."""

from __future__ import annotations

import pytest
import serial
from sim_wire import DEBUG, HOMING, IDLE, RUN, debug, lines, mode_of, upload

from app.robot.kinematics import make_kinematics

QUIET = "G07 RCM=0\r\n"  # the vendor's parameter file echoes (RCM=1); most tests read only the prints


def run_program(sim: serial.SerialBase, body: str, slot: str = "T_0", mode: int = RUN) -> None:
    assert upload(sim, slot, body.replace("\n", "\r\n").encode("gbk")) == ["OK"]
    sim.write(bytes([mode]))


def test_run_mode_echoes_each_line_before_it_runs_and_starts_again_at_the_end(sim: serial.SerialBase) -> None:
    run_program(sim, "G08 ADD V1=V1+#1\n  G08 PRINT V1   // 显示\n\nG06 T=100\n")
    assert lines(sim) == ["G08 ADD V1=V1+#1", "G08 PRINT V1", "V1=1", "G06 T=100"]
    sim.controller.advance(0.099)
    assert lines(sim) == []
    sim.controller.advance(0.002)
    assert lines(sim) == ["G08 ADD V1=V1+#1", "G08 PRINT V1", "V1=2", "G06 T=100"]
    assert mode_of(sim) == RUN


def test_printf_and_rcm_off(sim: serial.SerialBase) -> None:
    run_program(sim, QUIET + "G08 MOVF V10=#12.5\nG08 PRINTF V10\nG08 PRINT V10\nG08 EXIT\n")
    sim.controller.advance(0.01)
    assert lines(sim) == ["G07 RCM=0", "V10=12.500", "V10=12"]
    assert mode_of(sim) == IDLE


@pytest.mark.parametrize(("stop", "again"), [(b"0", True), (b".", False)])
def test_a_pause_in_a_wait_repeats_it_with_0_and_skips_it_with_dot(
    sim: serial.SerialBase, stop: bytes, again: bool
) -> None:
    run_program(sim, QUIET + "G06 T=1000\nG08 PRINT V1\nG08 EXIT\n")
    sim.controller.advance(0.5)
    sim.write(stop)
    sim.controller.advance(2.0)
    assert lines(sim) == ["G07 RCM=0"]  # paused
    sim.write(bytes([RUN]))
    sim.controller.advance(0.9)
    assert lines(sim) == ([] if again else ["V1=0"])
    sim.controller.advance(0.2)
    assert lines(sim) == (["V1=0"] if again else [])
    assert mode_of(sim) == IDLE


def test_sto_pauses_the_program_and_idle_is_then_taken(sim: serial.SerialBase) -> None:
    run_program(sim, QUIET + "G08 MOV V1=#5\nG08 STO\nG08 PRINT V1\n")
    sim.controller.advance(0.5)
    assert lines(sim) == ["G07 RCM=0"]
    sim.write(bytes([RUN]))
    sim.controller.advance(0.001)
    assert lines(sim)[0] == "V1=5"
    sim.controller.advance(0.5)  # it started again and paused at STO again
    sim.write(bytes([IDLE]))
    assert mode_of(sim) == IDLE


def test_a_line_that_cannot_run_is_answered_and_pauses_the_program(sim: serial.SerialBase) -> None:
    run_program(
        sim, QUIET + "G08 MOV V1=#0\nG08 DIV V2=#1/V1 // zero\nG08 IF V0>50 AJMP X\nG08 PRINT V2\nG08 EXIT\n"
    )
    sim.controller.advance(0.1)
    assert lines(sim) == ["G07 RCM=0", "ERR G08 DIV V2=#1/V1"]
    sim.write(bytes([RUN]))
    sim.controller.advance(0.1)
    assert lines(sim) == ["ERR G08 IF V0>50 AJMP X"]
    sim.write(bytes([RUN]))
    sim.controller.advance(0.1)
    assert lines(sim) == ["V2=0"]
    assert mode_of(sim) == IDLE


def test_calls_too_deep_and_fltab_to_an_empty_slot_are_alarms(sim: serial.SerialBase) -> None:
    run_program(sim, QUIET + "G08 R:\nG08 ACALL R\n")
    sim.controller.advance(0.1)
    assert lines(sim) == ["G07 RCM=0", "ALM CALL STACK"]
    sim.write(b"0" + bytes([IDLE]))
    assert mode_of(sim) == IDLE
    assert upload(sim, "T_3", b"G08 PRINT V7\r\nG08 FLTAB=9\r\n") == ["OK"]
    run_program(sim, QUIET + "G08 MOV V7=#3\nG08 FLTAB=V7\nG08 PRINT V1\n")
    sim.controller.advance(0.1)
    assert lines(sim) == ["V7=3", "ALM FLTAB T_9"]  # RCM stays 0 from the first run


def test_homing_mode_runs_oq_then_goes_idle(sim: serial.SerialBase) -> None:
    run_program(sim, "G00 J2=5\nG08 PRINT V1\n", slot="oq", mode=HOMING)
    assert lines(sim) == ["G00 J2=5"]
    sim.controller.advance(3.0)
    assert lines(sim) == ["G08 PRINT V1", "V1=0"]
    assert mode_of(sim) == IDLE
    assert sim.controller.joints_deg[1] == pytest.approx(5.0)


def test_a_wait_for_an_input_ends_when_the_input_is_set(sim: serial.SerialBase) -> None:
    run_program(sim, QUIET + "G06 I=P7.0\nG06 SCAN=I\nG08 PRINT V151\nG08 PRINT V150\nG08 EXIT\n")
    sim.controller.advance(1.0)
    assert lines(sim) == ["G07 RCM=0"]
    sim.controller.set_input(7, False)  # held: low, lamp lit
    assert lines(sim) == ["V151=0", "V150=1"]
    assert mode_of(sim) == IDLE


def test_a_serial_line_runs_at_the_next_instruction_boundary(sim: serial.SerialBase) -> None:
    run_program(sim, QUIET + "G08 L:\nG06 T=200\nG08 IF V20==#0 AJMP L\nG08 PRINT V20\nG08 EXIT\n")
    sim.controller.advance(0.5)
    sim.write(b"G08 MOV V20=#3\r\n")
    assert lines(sim) == ["G07 RCM=0"]  # the wait under way is not cut short
    sim.controller.advance(0.1)
    assert lines(sim) == ["V20=3"]


def test_a_seek_stops_on_the_home_sensor_and_without_one_it_alarms(sim: serial.SerialBase) -> None:
    c = sim.controller
    c.set_home_position(2, 5.0)
    run_program(sim, QUIET + "G06 REPOS=J2\nG08 PRINT V1\nG06 REPOS=JH2\nG08 EXIT\n")
    c.advance(2.0)
    assert lines(sim) == ["G07 RCM=0", "V1=0"]
    assert 5.5 < c.joints_deg[1] < 5.6  # stepped off the sensor's far edge
    assert mode_of(sim) == IDLE
    c.set_home_position(1, None)
    run_program(sim, QUIET + "G06 REPOS=-J1\nG08 PRINT V1\n")
    c.advance(40.0)  # 360° at VE 10000 pulses/s
    assert lines(sim) == ["ALM HOME J1"]
    assert c.joints_deg[0] == pytest.approx(-360.0, abs=0.05)
    assert c.paused


def test_seek_first_edge_is_within_half_a_degree(sim: serial.SerialBase) -> None:
    sim.controller.set_home_position(3, -80.0)
    run_program(sim, QUIET + "G06 REPOS=J3\nG08 EXIT\n")
    sim.controller.advance(3.0)
    assert sim.controller.joints_deg[2] == pytest.approx(-80.5, abs=0.02)


def test_servo_off_refuses_a_program_move_and_pauses(sim: serial.SerialBase) -> None:
    debug(sim, "SVON=0")
    sim.write(bytes([IDLE]))
    run_program(sim, QUIET + "G00 J1=10\nG08 PRINT V1\n")
    sim.controller.advance(0.5)
    assert lines(sim) == ["G07 RCM=0", "ERR SERVO OFF"]
    assert sim.controller.paused


def test_g09_and_g30_answers_and_com2_is_logged(sim: serial.SerialBase) -> None:
    run_program(sim, QUIET + "G09 COPYRIGHT\nG30 EQ02 U30500=10\nG30 EQ03 ASK=U30500\nG09 COM2=G00 J1=10\n"
                "G09 COM2 13H\nG08 EXIT\n")  # fmt: skip
    sim.controller.advance(0.1)
    assert lines(sim) == ["G07 RCM=0", "ROBOTANNO 180521", "U30500=10"]
    assert sim.controller.com2_sent == [b"G00 J1=10\r\n", b"\x13"]


def test_scan_rtc_reads_the_controllers_time(sim: serial.SerialBase) -> None:
    run_program(
        sim, QUIET + "G06 T=61250\nG06 SCAN=RTC\nG08 PRINT V177\nG08 PRINT V178\nG08 PRINT V179\nG08 EXIT\n"
    )
    start = sim.controller.now
    sim.controller.advance(61.3)
    minutes, seconds, ms = (int(x.split("=")[1]) for x in lines(sim)[1:])
    assert minutes * 60_000 + seconds * 1000 + ms == pytest.approx((start + 61.25) * 1000, abs=2)


def test_the_vendors_arc_ends_at_the_third_point(sim: serial.SerialBase) -> None:
    run_program(sim, QUIET + "G07 VP=100\nG21 X=200 Y=0 Z=200 A=-180 B=150 C=0 D=0\n"
                "G22 X=300 Y=100 Z=200 A=-180 B=150 C=90 D=0\nG23 X=400 Y=0 Z=200 A=-180 B=150 C=300 D=0\n"
                "G06 DEGREE=ARC\nG08 EXIT\n")  # fmt: skip
    sim.controller.advance(20.0)
    assert lines(sim) == ["G07 RCM=0"]
    assert mode_of(sim) == IDLE
    pose = make_kinematics(sim.controller.parameters).fk(sim.controller.joints_deg)
    assert (pose.x, pose.y, pose.z, pose.b) == pytest.approx((400, 0, 200, 150), abs=1e-3)


def test_any_program_line_runs_in_debug_mode(sim: serial.SerialBase) -> None:
    debug(sim, "G08 MOV V3=#4", "G08 MUL V3=V3*#5", "G08 PRINT V3", "G06 O=P2.1", "G08 AJMP NOWHERE")
    assert lines(sim) == ["V3=20", "ERR G08 AJMP NOWHERE"]
    assert sim.controller.mode == DEBUG and sim.controller.machine.pins.outputs[2] is True
