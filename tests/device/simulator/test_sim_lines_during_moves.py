"""Lines taken while a move runs (protocol.md section 3): `P=` queries, jogs and `J#0` at once, motion lines
and settings after the move (manual clock)."""

from __future__ import annotations

import pytest
import serial
from sim_wire import RUN, debug, joints_of, lines, teach, upload, vendor_value


def pulses_to_deg(joint: int, pulses: float) -> float:
    return pulses * 360 / vendor_value(f"_j{joint}pul")


def replies_within(sim: serial.SerialBase, seconds: float) -> tuple[list[str], float]:
    """Let simulated time pass 1 ms at a time until a reply is waiting (at most `seconds`): the replies
    and the simulated time they took."""
    start = sim.controller.now
    while sim.in_waiting == 0 and sim.controller.now - start < seconds - 1e-9:
        sim.controller.advance(0.001)
    return lines(sim), sim.controller.now - start


def start_move_of_j1_by_90(sim: serial.SerialBase) -> None:
    debug(sim, "G00 J1=90")
    sim.controller.advance(2.0)  # of about 8 s at VE 10,000
    assert 0.0 < sim.controller.joints_deg[0] < 90.0 and not sim.controller.at_rest


def test_p_j1_during_a_90_degree_move_is_answered_at_once_with_an_angle_on_the_way(
    sim: serial.SerialBase,
) -> None:
    start_move_of_j1_by_90(sim)
    sim.write(b"P=J1\r\n")
    replies, took = replies_within(sim, 0.05)
    assert took <= 0.05
    (reply,) = replies
    name, value = reply.split("=")
    assert name == "J1"
    angle = pulses_to_deg(1, int(value))
    assert 0.0 < angle < 90.0
    assert angle == pytest.approx(sim.controller.joints_deg[0], abs=0.01)
    sim.controller.advance(10.0)
    assert sim.controller.joints_deg[0] == pytest.approx(90.0)  # the query did not disturb the move


def test_settings_wait_for_the_move_while_queries_do_not(sim: serial.SerialBase) -> None:
    start_move_of_j1_by_90(sim)
    ve = int(vendor_value("_vpp") * vendor_value("_vp") / 100)
    sim.write(b"P VE=20000\r\nP=VE\r\n")
    assert replies_within(sim, 0.05)[0] == [f"VE={ve}"]  # the new value waits behind the move
    sim.controller.advance(10.0)
    sim.write(b"P=VE\r\n")
    assert lines(sim) == ["VE=20000"]


def test_lines_sent_together_at_rest_keep_their_order(sim: serial.SerialBase) -> None:
    debug(sim, "P VE=20000", "P=VE", "P J2=1000", "P=J2")
    assert lines(sim) == ["VE=20000", "J2=1000"]


def test_a_move_sent_after_another_still_waits_and_its_query_does_not(sim: serial.SerialBase) -> None:
    start_move_of_j1_by_90(sim)
    sim.write(b"G00 J1=0\r\nP=J1\r\n")
    (reply,) = lines(sim)
    assert 0.0 < pulses_to_deg(1, int(reply.split("=")[1])) < 90.0
    seen = []
    for _ in range(200):
        sim.controller.advance(0.1)
        seen.append(sim.controller.joints_deg[0])
    assert max(seen) == pytest.approx(90.0)  # the first move ran to its end before the second began
    assert seen[-1] == pytest.approx(0.0)


def test_j_0_during_a_move_stops_the_move(sim: serial.SerialBase) -> None:
    start_move_of_j1_by_90(sim)
    sim.write(b"J10\r\n")
    sim.controller.advance(1.0)  # decelerates with DE: 10,000 pulses/s stop in 0.1 s
    stopped = sim.controller.joints_deg[0]
    assert 0.0 < stopped < 90.0 and sim.controller.at_rest
    assert joints_of(teach(sim))[0] == pytest.approx(stopped, abs=0.001)


def test_a_jog_during_a_move_stops_the_move_then_jogs(sim: serial.SerialBase) -> None:
    start_move_of_j1_by_90(sim)
    sim.write(b"J2+\r\n")
    sim.controller.advance(1.0)
    j1, j2 = sim.controller.joints_deg[:2]
    assert 0.0 < j1 < 90.0
    assert j2 > 0.0 and not sim.controller.at_rest  # J2 jogs once the move has come to rest
    sim.controller.advance(1.0)
    assert sim.controller.joints_deg[0] == j1 and sim.controller.joints_deg[1] > j2
    sim.write(b"J20\r\n")
    sim.controller.advance(1.0)
    assert sim.controller.at_rest


def test_p_j1_is_answered_while_the_run_file_moves(sim: serial.SerialBase) -> None:
    assert upload(sim, "T_0", b"G07 RCM=0\r\nG00 J1=90\r\nG00 J1=0\r\n") == ["OK"]
    sim.write(bytes([RUN]))
    sim.controller.advance(2.0)
    assert lines(sim) == ["G07 RCM=0"]
    sim.write(b"P=J1\r\n")
    replies, took = replies_within(sim, 0.05)
    assert took <= 0.05
    (reply,) = replies
    assert 0.0 < pulses_to_deg(1, int(reply.split("=")[1])) < 90.0
    assert not sim.controller.paused  # a query is no program line: nothing paused, nothing refused
