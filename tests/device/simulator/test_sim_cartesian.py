"""The Cartesian side: GCM=1 teach output, TX…TC jogs, G20/G21/G40/G41 moves (protocol.md sections 3, 8)."""

from __future__ import annotations

import numpy as np
import pytest
import serial
from sim_wire import debug, lines, teach, upload, vendor_body, vendor_value, with_values

from app.robot.kinematics import make_kinematics
from app.robot.params.document import ParamDocument

pytestmark = pytest.mark.kinematics  # on the backend in use: scripts/test.sh runs it on NumPy too


def cartesian_of(line: str) -> dict[str, float]:
    assert line.startswith("G20 "), line
    return {k: float(v) for k, v in (part.split("=") for part in line.split()[1:])}


def kinematics():  # type: ignore[no-untyped-def]
    return make_kinematics(ParamDocument.from_bytes(vendor_body()).parameters())


def test_teach_output_in_cartesian_form_with_gcm_1(sim: serial.SerialBase) -> None:
    debug(sim, "G07 GCM=1")
    assert teach(sim) == "G20 X=368.000 Y=0.000 Z=438.500 A=0.000 B=180.000 C=0.000 D=0.000"
    sim.write(b"G07 GCM=0\r\n")
    assert teach(sim).startswith("G00 J1=0.000")


def test_a_parameter_file_with_get_code_mode_1_gives_cartesian_teach_output(sim: serial.SerialBase) -> None:
    assert upload(sim, "INI", with_values(vendor_body(), _getCodeMode=1)) == ["OK"]
    debug(sim)
    assert teach(sim).startswith("G20 X=368.000")


def test_cartesian_teach_output_is_the_forward_kinematics_of_the_joints(sim: serial.SerialBase) -> None:
    debug(sim, "G00 J1=20 J2=-15 J3=-70 J4=10 J5=-60 J6=30")
    sim.controller.advance(10.0)
    pose = kinematics().fk([20, -15, -70, 10, -60, 30])
    sim.write(b"G07 GCM=1\r\n")
    got = cartesian_of(teach(sim))
    assert [got[k] for k in "XYZABC"] == pytest.approx(list(pose.as_tuple()), abs=0.0006)


@pytest.mark.parametrize(("jog", "axis", "sign"), [("TX+", "X", 1), ("TZ-", "Z", -1), ("TY+", "Y", 1)])
def test_a_linear_jog_moves_the_tcp_along_a_base_axis(
    sim: serial.SerialBase, jog: str, axis: str, sign: int
) -> None:
    debug(sim, "G07 GCM=1", jog)
    sim.controller.advance(1.0)
    after = cartesian_of(teach(sim))  # `0` stops it, with its ramp down
    vp = vendor_value("_vp")
    rate = 100.0 * vp / 100.0  # VP % of 100 mm/s
    ramp = (vendor_value("_vpp") * vp / 100.0) / vendor_value("_ac")  # the time VE takes with AC
    expected = {"X": 368.0, "Y": 0.0, "Z": 438.5, "A": 0.0, "B": 180.0, "C": 0.0, "D": 0.0}
    expected[axis] += sign * rate * (ramp / 2 + (1.0 - ramp) + ramp / 2)  # up, held, down after `0`
    assert after == pytest.approx(expected, abs=0.05)


def test_a_turn_jog_changes_one_angle(sim: serial.SerialBase) -> None:
    debug(sim, "G07 GCM=1", "TB-")
    sim.controller.advance(1.0)
    after = cartesian_of(teach(sim))
    assert after["B"] == pytest.approx(180.0 - 4.5, abs=0.05)  # VP 10 % of 45°/s for about 1 s
    assert [after[k] for k in "XYZ"] == pytest.approx([368.0, 0.0, 438.5], abs=0.01)


def test_a_cartesian_jog_stops_at_the_edge_of_the_reachable_space(sim: serial.SerialBase) -> None:
    debug(sim, "G07 VP=100", "G07 VPP=1000000", "TX+")
    sim.controller.advance(30.0)
    assert lines(sim) == ["ALM LIMIT TX+"]
    sim.write(b"G07 GCM=1\r\n")
    reach = cartesian_of(teach(sim))["X"]
    assert reach > 400.0


def test_g20_moves_point_to_point_to_a_cartesian_target(sim: serial.SerialBase) -> None:
    debug(sim, "G07 GCM=1", "G20 X=300 Y=100 Z=400 A=0 B=180 C=0 D=0")
    sim.controller.advance(20.0)
    got = cartesian_of(teach(sim))
    assert [got[k] for k in "XYZABC"] == pytest.approx([300, 100, 400, 0, 180, 0], abs=0.0006)


@pytest.mark.parametrize("code", ["G21", "G41"])
def test_a_cartesian_line_keeps_the_tcp_on_the_line(sim: serial.SerialBase, code: str) -> None:
    debug(sim, f"{code} X=368 Y=40 Z=400 A=0 B=180 C=0 D=0")
    kin = kinematics()
    start, end = np.array([368.0, 0.0, 438.5]), np.array([368.0, 40.0, 400.0])
    for _ in range(40):
        sim.controller.advance(0.25)
        pose = kin.fk(sim.controller.joints_deg)
        p = np.array([pose.x, pose.y, pose.z])
        f = float(np.dot(p - start, end - start) / np.dot(end - start, end - start))
        assert -1e-6 <= f <= 1 + 1e-6
        assert np.linalg.norm(start + f * (end - start) - p) < 0.05  # on the line, within the 1 mm chords
    sim.write(b"G07 GCM=1\r\n")
    got = cartesian_of(teach(sim))
    assert [got[k] for k in "XYZ"] == pytest.approx([368, 40, 400], abs=0.0006)


def test_g40_moves_without_acceleration(sim: serial.SerialBase) -> None:
    debug(sim, "G40 X=368 Y=0 Z=420 A=0 B=180 C=0 D=0")
    sim.controller.advance(0.002)
    moved = sim.controller.joints_deg
    sim.controller.advance(0.002)
    twice = sim.controller.joints_deg
    # at full speed from the first tick: equal travel in equal times
    assert abs(twice[1] - moved[1]) == pytest.approx(abs(moved[1]), rel=0.01)
    sim.controller.advance(10.0)
    sim.write(b"G07 GCM=1\r\n")
    assert cartesian_of(teach(sim))["Z"] == pytest.approx(420.0, abs=0.0006)


def test_an_unreachable_or_incomplete_target_is_refused(sim: serial.SerialBase) -> None:
    far, no_c = "G20 X=3000 Y=0 Z=400 A=0 B=180 C=0 D=0", "G21 X=300 Y=0 Z=400 A=0 B=180 D=0"
    debug(sim, far, no_c)
    assert lines(sim) == [f"ERR {far}", f"ERR {no_c}"]
    assert sim.controller.joints_deg == (0.0, 0.0, -90.0, 0.0, -90.0, 0.0)


def test_servo_off_refuses_cartesian_motion(sim: serial.SerialBase) -> None:
    debug(sim, "SVON=0", "TX+", "G20 X=300 Y=100 Z=400 A=0 B=180 C=0 D=0")
    assert lines(sim) == ["ERR SERVO OFF"] * 2
