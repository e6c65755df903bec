"""Programs end to end through the link: a real Session over sim://?clock=manual uploads, switches modes,
sends lines while the program runs, and reads what the controller echoes and prints."""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
from round_trip import round_trip
from session_harness import SimSession, connected_session, wait_until

from app.device.events import MessageReceived
from app.device.file_transfer import upload
from app.device.messages import ControlByte, EchoLine, Mode, ValueReply
from app.device.protocol import Slot
from app.robot.kinematics import make_kinematics

DATA = Path(__file__).resolve().parents[1] / "program" / "data"


@pytest.fixture
def sim(tmp_path: Path) -> Iterator[SimSession]:
    bench = connected_session(f"sim://?state={tmp_path}&clock=manual")
    yield bench
    bench.session.close()


def shown(bench: SimSession) -> list[str]:
    """Echoed lines and printed values, in the order they arrived."""
    received = (e.message for e in bench.events.of(MessageReceived))
    return [m.text for m in received if isinstance(m, EchoLine | ValueReply)]


def advance_until(bench: SimSession, done: Callable[[], bool], seconds: float, step: float = 0.05) -> bool:
    """Advance the simulated clock in steps until `done()`, giving the link a moment after each step."""
    for _ in range(round(seconds / step)):
        bench.controller.advance(step)
        if wait_until(done, timeout=0.01, step=0.002):
            return True
    return wait_until(done, timeout=2.0)


def settled(bench: SimSession) -> list[str]:
    """What has been shown once everything the controller sent so far has arrived (a 0x05 asked now is
    answered after it)."""
    round_trip(bench.session)
    return shown(bench)


RUN_FILE = Slot.run(0)


def run(bench: SimSession, body: str, slot: Slot = RUN_FILE, mode: Mode = Mode.RUN) -> None:
    assert upload(bench.session, slot, "test", body).result(10).verified
    assert bench.session.set_mode(mode).result(5) is mode


def test_the_vendors_vision_example_waits_until_the_host_sets_v20(sim: SimSession) -> None:
    vision = (DATA / "vendor_vision.txt").read_text(encoding="utf-8").splitlines()
    subroutine, host_line = vision[:6], vision[6]
    run(sim, "\n".join(["G08 ACALL CCD2", "G08 PRINT V20", "G08 EXIT", *subroutine]) + "\n")
    # the host watches for the echo of `G06 T=401` (RCM=1 in the vendor's parameter file)
    assert wait_until(lambda: "G06 T=401" in shown(sim))
    assert advance_until(sim, lambda: shown(sim).count("G06 T=401") >= 3, 2.0)
    assert "V20=1" not in shown(sim)
    sim.session.send_line(host_line)
    assert advance_until(sim, lambda: "V20=1" in shown(sim), 60.0, step=0.5)
    assert wait_until(lambda: sim.session.mode is Mode.IDLE)
    after = shown(sim)[shown(sim).index("G08 IF V20==#0 AJMP CCD2A", -6) :]
    assert after[-3:] == ["G08 PRINT V20", "V20=1", "G08 EXIT"]
    pose = make_kinematics(sim.controller.parameters).fk(sim.controller.joints_deg)
    assert (pose.x, pose.y, pose.z, pose.b) == pytest.approx((300, 200, 270, 150), abs=1e-3)


def test_the_vendors_input_capture_example_calls_its_part_when_the_input_is_held(sim: SimSession) -> None:
    run(sim, (DATA / "vendor_input_signal.txt").read_text(encoding="utf-8"))
    controller = sim.controller
    assert advance_until(sim, lambda: shown(sim).count("G08 AJMP INSCAN") >= 3, 5.0)
    assert "G06 O=P14.1" not in shown(sim)  # not held: never called
    assert controller.machine.registers[189] == 0 and controller.machine.registers[263] == 1
    levels = []
    controller.set_input(7, False)  # held (low, lamp lit) for 1.2 s: more than one 500 ms window
    for step in range(80):
        if step == 24:
            controller.set_input(7, True)
        controller.advance(0.05)
        levels.append(controller.machine.pins.outputs[14])
    changes = [b for a, b in itertools.pairwise(levels) if a != b]
    assert changes[:4] == [True, False, True, False]
    # The echoes reach the session's log a moment after the simulated lines ran: wait for all of them.
    part = ["G06 O=P14.1", "G06 T=400", "G06 O=P14.0"]
    assert wait_until(lambda: "G08 ZHOUO14:" in shown(sim) and _after(shown(sim), "G08 ZHOUO14:", 3) == part)
    shows = shown(sim)
    call = shows.index("G08 ZHOUO14:")
    assert shows[call - 1] == "G08 IF V295>#400 ACALL ZHOUO14"


def _after(lines: list[str], line: str, count: int) -> list[str]:
    start = lines.index(line) + 1
    return lines[start : start + count]


def test_run_mode_end_to_end_with_pause_continue_and_idle(sim: SimSession) -> None:
    session, controller = sim.session, sim.controller
    run(sim, "G08 ADD V1=V1+#1 // count\nG08 PRINT V1\nG06 T=300\n")
    assert advance_until(sim, lambda: "V1=3" in shown(sim), 1.0, step=0.01)
    expected = []
    for n in (1, 2, 3):
        expected += ["G08 ADD V1=V1+#1", "G08 PRINT V1", f"V1={n}", "G06 T=300"]
    assert settled(sim)[:12] == expected  # the echo of `G06 T=300` may arrive just after `V1=3`
    session.send_control(ControlByte.STOP)
    assert wait_until(lambda: controller.paused)
    before = settled(sim)
    controller.advance(2.0)
    assert settled(sim) == before  # paused: nothing runs
    printed = [t for t in before if t.startswith("V1=")]
    session.send_control(ControlByte.RUN)  # continue: the interrupted wait runs again, echoed again
    assert wait_until(lambda: not controller.paused)
    following = f"V1={len(printed) + 1}"
    assert advance_until(sim, lambda: following in shown(sim), 1.0, step=0.01)
    assert shown(sim)[len(before) :][:4] == ["G06 T=300", "G08 ADD V1=V1+#1", "G08 PRINT V1", following]
    assert session.set_mode(Mode.IDLE).result(10) is Mode.IDLE
    assert controller.mode is Mode.IDLE


def test_homing_mode_runs_the_homing_file_and_ends_in_idle(sim: SimSession) -> None:
    run(sim, "G00 J2=3\nG08 PRINT V1\n", slot=Slot.homing(), mode=Mode.HOMING)
    assert advance_until(sim, lambda: sim.session.mode is Mode.IDLE, 5.0, step=0.25)
    assert shown(sim) == ["G00 J2=3", "G08 PRINT V1", "V1=0"]
    assert sim.controller.joints_deg[1] == pytest.approx(3.0)
