"""Debug mode (protocol.md section 3): jogs, moves, swings, settings, queries and their replies."""

from __future__ import annotations

import pytest
import serial
from sim_wire import IDLE, RESET, debug, joints_of, lines, mode_of, soft_limits_on, teach, vendor_value

POWER_ON = [0.0, 0.0, -90.0, 0.0, -90.0, 0.0]


def jog_pulses(ve: float, ac: float, de: float, t_on: float) -> float:
    """Travel of a jog held `t_on` s, then stopped: the integral of its trapezoid (or triangle)."""
    if t_on >= ve / ac:
        return ve * ve / (2 * ac) + ve * (t_on - ve / ac) + ve * ve / (2 * de)
    v = ac * t_on
    return ac * t_on * t_on / 2 + v * v / (2 * de)


def move_time(pulses: float, ve: float, ac: float, de: float) -> float:
    return pulses / ve + ve / (2 * ac) + ve / (2 * de)  # a trapezoid that reaches VE


def test_teach_output_of_the_power_on_pose(sim: serial.SerialBase) -> None:
    debug(sim)
    assert teach(sim) == "G00 J1=0.000 J2=0.000 J3=-90.000 J4=0.000 J5=-90.000 J6=0.000"


@pytest.mark.parametrize(
    ("ve", "ac", "de", "t_on"), [(20_000, 50_000, 80_000, 1.3), (30_000, 200_000, 40_000, 0.1)]
)
def test_a_jog_for_a_set_time_travels_the_integral_of_its_trapezoid(
    sim: serial.SerialBase, ve: float, ac: float, de: float, t_on: float
) -> None:
    debug(sim, f"P VE={ve}", f"P AC={ac}", f"P DE={de}", "J2+")
    sim.controller.advance(t_on)
    sim.write(b"J20\r\n")
    sim.controller.advance(1.0)
    expected = jog_pulses(ve, ac, de, t_on) * 360 / vendor_value("_j2pul")
    assert joints_of(teach(sim))[1] == pytest.approx(expected, abs=0.0006)


def test_a_negative_jog_and_stop_all(sim: serial.SerialBase) -> None:
    debug(sim, "J6-", "J4+")
    sim.controller.advance(2.0)
    ve, ac, de = 10_000.0, vendor_value("_ac"), vendor_value("_de")
    expected = jog_pulses(ve, ac, de, 2.0) * 360 / vendor_value("_j6pul")
    joints = joints_of(teach(sim))  # `0` stops every axis, then reports
    assert joints[5] == pytest.approx(-expected, abs=0.0006)
    assert joints[3] == pytest.approx(expected, abs=0.0006)


def test_joints_of_a_move_start_and_arrive_together(sim: serial.SerialBase) -> None:
    debug(sim, "G00 J1=40 J2=-10 J3=-80")
    ve, ac, de = 10_000.0, vendor_value("_ac"), vendor_value("_de")
    lead = 40 * vendor_value("_j1pul") / 360
    total = move_time(lead, ve, ac, de)
    for fraction in (0.1, 0.5, 0.9):
        sim.controller.advance(total * fraction - sim.controller.now)
        j = sim.controller.joints_deg
        done = j[0] / 40
        assert 0.0 < done < 1.0
        assert (j[1] - 0) / -10 == pytest.approx(done)
        assert (j[2] + 90) / 10 == pytest.approx(done)
    sim.controller.advance(total - sim.controller.now - 0.01)
    assert sim.controller.joints_deg[0] < 40
    sim.controller.advance(0.02)
    assert joints_of(teach(sim)) == [40.0, -10.0, -80.0, 0.0, -90.0, 0.0]


def test_relative_and_register_operands_and_the_gg_spelling(sim: serial.SerialBase) -> None:
    debug(sim, "GG0 J1'10 J3'-5", "G01 J1'5,J2=#2.5")
    sim.controller.advance(10.0)
    assert joints_of(teach(sim))[:3] == [15.0, 2.5, -95.0]


def test_moves_wait_for_each_other_in_order(sim: serial.SerialBase) -> None:
    debug(sim, "G00 J1=10", "G06 T=500", "G00 J1=0 J2=10")
    sim.controller.advance(1.2)
    assert sim.controller.joints_deg[0] == pytest.approx(10.0)
    assert sim.controller.joints_deg[1] == 0.0
    sim.controller.advance(3.0)
    assert sim.controller.joints_deg[:2] == pytest.approx((0.0, 10.0))


@pytest.mark.parametrize(("command", "end"), [("J2>", 90.0), ("J2<", -90.0)])
def test_swings_between_zero_and_ninety_degrees_until_stopped(
    sim: serial.SerialBase, command: str, end: float
) -> None:
    debug(sim, "P VE=50000", command)
    seen = []
    for _ in range(400):
        sim.controller.advance(0.05)
        seen.append(sim.controller.joints_deg[1])
    low, high = min(0.0, end), max(0.0, end)
    assert low - 1e-9 <= min(seen) <= low + 0.2  # sampled every 50 ms: near the turning points
    assert high - 0.2 <= max(seen) <= high + 1e-9
    turns = sum(1 for a, b, c in zip(seen, seen[1:], seen[2:], strict=False) if (b - a) * (c - b) < 0)
    assert turns >= 2  # back and forth, more than once
    sim.write(b"J20\r\n")
    sim.controller.advance(0.5)
    stopped = sim.controller.joints_deg[1]
    sim.controller.advance(5.0)
    assert sim.controller.joints_deg[1] == stopped


def test_soft_limit_stops_a_jog_at_the_limit_with_an_alarm(sim: serial.SerialBase) -> None:
    soft_limits_on(sim)
    debug(sim, "P VE=100000", "J2+")
    sim.controller.advance(3.0)
    assert lines(sim) == ["ALM LIMIT J2+"]
    limit = vendor_value("_sLp1")
    position = joints_of(teach(sim))[1]
    assert limit - 0.5 <= position <= limit
    sim.write(b"J2+\r\n")  # at the limit: refused at once
    assert lines(sim) == ["ALM LIMIT J2+"]
    sim.write(b"J2-\r\n")  # away from it: fine
    sim.controller.advance(0.5)
    assert lines(sim) == []
    assert sim.controller.joints_deg[1] < position


def test_a_move_beyond_a_soft_limit_is_not_started(sim: serial.SerialBase) -> None:
    soft_limits_on(sim)
    debug(sim, "G00 J1=10 J3=40")  # J3's positive limit is 30
    sim.controller.advance(5.0)
    assert lines(sim) == ["ALM LIMIT J3+"]
    assert sim.controller.joints_deg == pytest.approx(POWER_ON)
    sim.write(b"G00 J5=-121\r\nJ2<\r\n")
    sim.controller.advance(0.1)
    assert lines(sim) == ["ALM LIMIT J5-"]
    assert sim.controller.joints_deg[1] < 0  # J2< (0 … −90) lies within ±90


def test_without_soft_limits_a_jog_passes_the_limit(sim: serial.SerialBase) -> None:
    debug(sim, "P VE=100000", "J2+")
    sim.controller.advance(3.0)
    assert lines(sim) == []
    assert sim.controller.joints_deg[1] > vendor_value("_sLp1")


def test_servo_off_refuses_motion_until_servo_on(sim: serial.SerialBase) -> None:
    debug(sim, "J1+")
    sim.controller.advance(0.5)
    sim.write(b"SVON=0\r\n")
    stopped = sim.controller.joints_deg[0]
    sim.controller.advance(0.5)
    assert sim.controller.joints_deg[0] == stopped  # motion stops
    sim.write(b"J1+\r\nJ2<\r\nG00 J1=5\r\nP=VE\r\n")
    assert lines(sim) == ["ERR SERVO OFF"] * 3 + ["VE=10000"]
    sim.write(bytes([IDLE, RESET]))
    assert lines(sim) == ["ERR SERVO OFF"]
    assert mode_of(sim) == IDLE
    debug(sim, "SVON=1", "J1+")
    sim.controller.advance(0.5)
    assert lines(sim) == []
    assert sim.controller.joints_deg[0] > stopped


def test_queries(sim: serial.SerialBase) -> None:
    debug(sim, *(f"P={n}" for n in ("VE", "AC", "DE", "CYCP1", "CYCP3", "J3", "H0", "D1", "H2", "D3", "H4",
                                    "H5", "D6")))  # fmt: skip
    j3 = round(-90 * vendor_value("_j3pul") / 360)
    assert lines(sim) == [
        f"VE={vendor_value('_vpp') * vendor_value('_vp') / 100:.0f}",
        f"AC={vendor_value('_ac'):.0f}",
        f"DE={vendor_value('_de'):.0f}",
        f"CYCP1={vendor_value('_j1pul'):.0f}",
        f"CYCP3={vendor_value('_j3pul'):.0f}",
        f"J3={j3}",
        *(f"{k.upper()[1:]}={vendor_value(k):.3f}" for k in ("_h0", "_d1", "_h2", "_d3", "_h4", "_h5")),
        f"D6={vendor_value('_d6'):.3f}",
    ]


def test_counters_and_pulses_per_revolution(sim: serial.SerialBase) -> None:
    debug(sim, "P J1=24000", "P=J1")
    assert lines(sim) == ["J1=24000"]
    assert joints_of(teach(sim))[0] == pytest.approx(24000 * 360 / vendor_value("_j1pul"))
    sim.write(b"P CYCP1=800000\r\nP=CYCP1\r\nP=J1\r\n")
    assert lines(sim) == ["CYCP1=800000", "J1=24000"]  # the counter stays, its angle changes
    assert joints_of(teach(sim))[0] == pytest.approx(24000 * 360 / 800000)
    sim.write(b"CLR=ST_PUL\r\n")
    assert joints_of(teach(sim)) == [0.0] * 6


def test_g07_settings(sim: serial.SerialBase) -> None:
    debug(sim, "G07 VPP=250000", "P=VE", "G07 VP=20", "P=VE", "G07 VE=1234", "P=VE", "G07 AC=5000", "P=AC")
    assert lines(sim) == ["VE=25000", "VE=50000", "VE=1234", "AC=5000"]
    sim.write(b"G07 _h0=250\r\nP=H0\r\ng07 vp=V10\r\nG07 VP=0\r\nG07 XYZ=1\r\nG07 RCM=1\r\nG07 UNIT=0.5\r\n")
    assert lines(sim) == ["H0=250.000", "ERR g07 vp=V10", "ERR G07 VP=0", "ERR G07 XYZ=1"]  # V10 is 0


def test_unparseable_lines_are_echoed_in_an_error(sim: serial.SerialBase) -> None:
    debug(sim, "J7+", "SVON=2", "P VE=abc", "P=XYZ", "hello 你好", "G00 J1=abc", "G00 J1=1 J1=2")
    assert lines(sim) == [
        "ERR J7+", "ERR SVON=2", "ERR P VE=abc", "ERR P=XYZ", "ERR hello 你好", "ERR G00 J1=abc",
        "ERR G00 J1=1 J1=2",
    ]  # fmt: skip


def test_copyright(sim: serial.SerialBase) -> None:
    debug(sim, "G09 COPYRIGHT")
    assert lines(sim) == ["ROBOTANNO 180521"]


def test_brake_and_alarm_commands_are_taken_without_reply(sim: serial.SerialBase) -> None:
    debug(sim, "SVBM=0", "SVBM=1", "CLR=SV_ALM")
    sim.controller.advance(0.1)
    assert lines(sim) == []
