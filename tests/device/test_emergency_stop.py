"""The emergency stop against the simulated controller, with `_flagSoftRst=0` and `=1`: a hold jog, a program
in run mode and a homing run are each stopped; the bytes on the wire, in order; "not homed" after a 0x18."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
from session_harness import Recorded, SimSession, wait_until

from app.device.emergency_stop import EStopPart, emergency_stop_parts
from app.device.events import PositionTrustChanged
from app.device.file_transfer import upload
from app.device.link import Origin
from app.device.messages import ControlByte, Mode
from app.device.position_trust import PositionTrust
from app.device.protocol import JogDirection, Slot
from app.device.session import Session, SessionOptions
from app.robot.params.document import vendor_document
from app.robot.params.model import RobotParameters

STOP_LINE, STOP, IDLE, SOFT_RESET = b"0\r\n", b"0", b"\x10", b"\x18"
# Long moves, so that the arm is still on its way when the emergency stop comes.
LONG_PROGRAM = "G00 J1=150 J2=0 J3=-90 J4=0 J5=-90 J6=0\nG00 J1=-150\n"
HOMING_FILE = "G00 J1=30\nG00 J1=0\n"  # about 6 s at the vendor's speed


def controller_with(folder: Path, flag_soft_rst: int) -> RobotParameters:
    """A state folder whose parameter file (slot INI) is the vendor's with `_flagSoftRst` set; returns the
    parameters, which the host shares (as the application does once it has read the controller's file)."""
    doc = vendor_document()
    doc.set("_flagSoftRst", flag_soft_rst)
    (folder / "slots").mkdir(parents=True, exist_ok=True)
    (folder / "slots" / "INI.slot").write_bytes(b"Parameter.ini\n" + doc.body_bytes())
    return doc.parameters()


def open_bench(folder: Path, flag_soft_rst: int) -> SimSession:
    params = controller_with(folder, flag_soft_rst)
    events = Recorded()
    session = Session(events, SessionOptions(poll_hz=20.0), parameters=params)
    session.connect(f"sim://?state={folder}&clock=manual").result(5)
    assert session.link is not None
    controller = session.link.port.controller
    assert controller.parameters.soft_reset_enabled is bool(flag_soft_rst)
    assert wait_until(lambda: session.mode is Mode.IDLE), "no answer to 0x05"
    return SimSession(session, events, controller)


@pytest.fixture(params=[0, 1], ids=["flagSoftRst=0", "flagSoftRst=1"])
def bench(request, tmp_path) -> Iterator[SimSession]:
    opened = open_bench(tmp_path, request.param)
    yield opened
    opened.session.close()


def advance(bench: SimSession, seconds: float) -> None:
    """Simulated time passes once every byte the host has written has arrived."""
    assert bench.controller.wait_received(len(bench.events.sent()), 5.0)
    bench.controller.advance(seconds)


def emergency_stop(bench: SimSession) -> bytes:
    """Presses the stop; returns the first messages written since, one per part, polls left out, once they
    have arrived. (Without 0x18, a mode change to idle follows the stop in run and homing mode.)"""
    before = len(bench.events.traffic_out())

    def written() -> list[bytes]:
        return [t.data for t in bench.events.traffic_out()[before:] if t.origin is not Origin.POLL]

    parts = bench.session.emergency_stop()
    assert wait_until(lambda: len(written()) >= len(parts))
    assert bench.controller.wait_received(len(bench.events.sent()), 5.0)
    return b"".join(written()[: len(parts)])


def joints_come_to_rest(bench: SimSession) -> tuple[float, ...]:
    advance(bench, 3.0)  # the longest deceleration from VE
    stopped = bench.controller.joints_deg
    advance(bench, 2.0)
    assert bench.controller.joints_deg == stopped, "the arm goes on after the emergency stop"
    return stopped


def soft_reset_enabled(bench: SimSession) -> bool:
    return bench.controller.parameters.soft_reset_enabled


def check_reset_or_not(bench: SimSession, moved_j1: float) -> None:
    controller, session = bench.controller, bench.session
    if soft_reset_enabled(bench):
        assert controller.soft_resets == 1
        assert controller.mode is Mode.IDLE
        # The counters restart at the power-on angles wherever the arm stood: no longer to be trusted.
        assert controller.joints_deg == pytest.approx(controller.parameters.power_on_angles)
        assert wait_until(lambda: session.position_trust is PositionTrust.NOT_HOMED)
        assert bench.events.of(PositionTrustChanged)[-1].trust is PositionTrust.NOT_HOMED
    else:
        assert controller.soft_resets == 0  # 0x18 was not sent, and would have been ignored
        assert controller.joints_deg[0] > moved_j1  # stopped where it braked, counters intact
        assert session.position_trust is PositionTrust.TRUSTED
        assert not bench.events.of(PositionTrustChanged)


# --- what goes on the wire in each mode --------------------------------------------------------------------
@pytest.mark.parametrize(
    ("mode", "expected"),
    [
        (Mode.DEBUG, STOP_LINE + IDLE),
        (Mode.RUN, STOP + IDLE),
        (Mode.HOMING, STOP + IDLE),
        (None, STOP + STOP_LINE + IDLE),
        (Mode.IDLE, STOP + STOP_LINE + IDLE),
        (Mode.RESET, STOP + STOP_LINE + IDLE),
        (Mode.FILE, IDLE),
    ],
)
def test_each_mode_has_its_stop_then_idle_and_0x18_only_where_enabled(mode, expected) -> None:
    assert b"".join(p.wire for p in emergency_stop_parts(mode, soft_reset_enabled=False)) == expected
    with_reset = b"".join(p.wire for p in emergency_stop_parts(mode, soft_reset_enabled=True))
    if mode is Mode.FILE:
        assert with_reset == SOFT_RESET + IDLE  # only 0x18 may cut into a body being written
    else:
        assert with_reset == expected + SOFT_RESET
    assert EStopPart.SOFT_RESET not in emergency_stop_parts(mode, soft_reset_enabled=False)


# --- the three motions, each stopped -----------------------------------------------------------------------
def test_a_hold_jog_is_stopped(bench: SimSession) -> None:
    session, controller = bench.session, bench.controller
    assert session.set_mode(Mode.DEBUG).result(5) is Mode.DEBUG
    session.request_positions()
    assert wait_until(lambda: session.positions.complete)
    start = controller.joints_deg
    session.jog(1, JogDirection.PLUS)
    assert wait_until(lambda: b"J1+\r\n" in bench.events.sent())
    advance(bench, 0.5)
    moved = controller.joints_deg
    assert moved[0] > start[0] + 1.0
    wire = emergency_stop(bench)
    assert wire == STOP_LINE + IDLE + (SOFT_RESET if soft_reset_enabled(bench) else b"")
    joints_come_to_rest(bench)
    assert controller.mode is Mode.IDLE  # 0x10 leaves debug mode at once
    check_reset_or_not(bench, moved[0])
    # What was read before a reset no longer holds; in idle no `P=J#` polls read it again.
    assert session.positions.complete is not soft_reset_enabled(bench)


def test_a_program_in_run_mode_is_stopped(bench: SimSession) -> None:
    session, controller = bench.session, bench.controller
    assert upload(session, Slot.run(0), "long", LONG_PROGRAM).result(10).verified
    assert session.set_mode(Mode.RUN).result(5) is Mode.RUN
    advance(bench, 0.5)
    moved = controller.joints_deg
    assert moved[0] > 1.0
    wire = emergency_stop(bench)
    assert wire == STOP + IDLE + (SOFT_RESET if soft_reset_enabled(bench) else b"")
    joints_come_to_rest(bench)
    if not soft_reset_enabled(bench):
        # 0x10 right after the pause is ignored while the arm decelerates; the mode change that follows
        # the stop repeats it until idle (test_emergency_stop_modes.py).
        assert wait_until(lambda: controller.mode is Mode.IDLE)
    check_reset_or_not(bench, moved[0])


def test_a_homing_run_is_stopped(bench: SimSession) -> None:
    session, controller = bench.session, bench.controller
    assert upload(session, Slot.homing(), "homing", HOMING_FILE).result(10).verified
    assert session.set_mode(Mode.HOMING).result(5) is Mode.HOMING
    advance(bench, 0.5)
    moved = controller.joints_deg
    assert moved[0] > 1.0
    wire = emergency_stop(bench)
    assert wire == STOP + IDLE + (SOFT_RESET if soft_reset_enabled(bench) else b"")
    joints_come_to_rest(bench)
    check_reset_or_not(bench, moved[0])
    if soft_reset_enabled(bench):
        # Homing went to idle by the reset, not by its end: still not homed.
        assert wait_until(lambda: session.mode is Mode.IDLE)
        assert session.position_trust is PositionTrust.NOT_HOMED


def test_with_soft_reset_off_0x18_alone_moves_nothing_and_the_emergency_stop_still_stops(tmp_path) -> None:
    bench = open_bench(tmp_path, 0)
    session, controller = bench.session, bench.controller
    try:
        assert session.set_mode(Mode.DEBUG).result(5) is Mode.DEBUG
        session.jog(1, JogDirection.PLUS)
        session.send_control(ControlByte.SOFT_RESET)  # what the old emergency stop sent, and nothing else
        assert wait_until(lambda: SOFT_RESET in bench.events.sent())
        advance(bench, 0.5)
        first = controller.joints_deg[0]
        advance(bench, 0.5)
        assert controller.joints_deg[0] > first > 1.0  # ignored: the arm goes on
        assert controller.soft_resets == 0
        assert session.position_trust is PositionTrust.TRUSTED  # nothing reset the counters
        assert emergency_stop(bench) == STOP_LINE + IDLE
        stopped = joints_come_to_rest(bench)
        assert stopped[0] > first
    finally:
        session.close()


@pytest.mark.parametrize("actual", [Mode.DEBUG, Mode.RUN])
def test_where_the_mode_is_unknown_both_stops_go_out_and_either_mode_stops(tmp_path, actual) -> None:
    bench = open_bench(tmp_path, 0)
    session, controller = bench.session, bench.controller
    try:
        if actual is Mode.RUN:
            assert upload(session, Slot.run(0), "long", LONG_PROGRAM).result(10).verified
        assert session.set_mode(actual).result(5) is actual
        if actual is Mode.DEBUG:
            session.jog(1, JogDirection.PLUS)
            assert wait_until(lambda: b"J1+\r\n" in bench.events.sent())
        advance(bench, 0.5)
        moved = controller.joints_deg
        assert moved[0] > 1.0
        with controller.lock:  # no poll answer may make the mode known again before the stop goes out
            session.note_mode(None)
            wire = session.emergency_stop()
        assert wire == (EStopPart.STOP_BYTE, EStopPart.STOP_LINE, EStopPart.IDLE)
        assert wait_until(lambda: b"00\r\n\x10" in bench.events.sent())
        joints_come_to_rest(bench)
        assert controller.joints_deg[0] > moved[0]
    finally:
        session.close()


# --- not homed, and homed again ----------------------------------------------------------------------------
def test_after_a_soft_reset_a_complete_homing_run_makes_positions_trusted_again(tmp_path) -> None:
    bench = open_bench(tmp_path, 1)
    session, controller = bench.session, bench.controller
    try:
        assert upload(session, Slot.homing(), "homing", HOMING_FILE).result(10).verified
        emergency_stop(bench)
        assert wait_until(lambda: session.position_trust is PositionTrust.NOT_HOMED)
        assert session.set_mode(Mode.HOMING).result(5) is Mode.HOMING
        for _ in range(200):
            if controller.mode is Mode.IDLE:
                break
            advance(bench, 0.1)
        assert controller.mode is Mode.IDLE  # the homing file ran to its end and went idle by itself
        assert wait_until(lambda: session.position_trust is PositionTrust.TRUSTED)
        assert [e.trust for e in bench.events.of(PositionTrustChanged)] == [
            PositionTrust.NOT_HOMED,
            PositionTrust.TRUSTED,
        ]
    finally:
        session.close()


def test_a_homing_run_left_early_does_not_make_positions_trusted(tmp_path) -> None:
    bench = open_bench(tmp_path, 1)
    session = bench.session
    try:
        assert upload(session, Slot.homing(), "homing", HOMING_FILE).result(10).verified
        emergency_stop(bench)
        assert wait_until(lambda: session.position_trust is PositionTrust.NOT_HOMED)
        assert session.set_mode(Mode.HOMING).result(5) is Mode.HOMING
        advance(bench, 0.3)
        before = len(bench.events.sent())
        job = session.set_mode(Mode.IDLE)  # 0x30, then 0x10 until idle
        assert wait_until(lambda: STOP in bench.events.sent()[before:])  # left before its end
        for _ in range(100):
            if job.future.done():
                break
            advance(bench, 0.1)
        assert job.result(5) is Mode.IDLE
        assert session.position_trust is PositionTrust.NOT_HOMED
    finally:
        session.close()


def test_confirming_the_power_on_pose_sets_the_counters_and_trusts_them(tmp_path) -> None:
    bench = open_bench(tmp_path, 1)
    session, controller = bench.session, bench.controller
    try:
        emergency_stop(bench)
        assert wait_until(lambda: session.position_trust is PositionTrust.NOT_HOMED)
        assert not session.confirm_power_on_pose()  # idle: `P J#=` would be ignored
        assert session.position_trust is PositionTrust.NOT_HOMED
        assert session.set_mode(Mode.DEBUG).result(5) is Mode.DEBUG
        session.move_joints({1: 5.0}, relative=True)  # a joint jog after the reset moves the counters
        assert wait_until(lambda: b"G00 J1" in bench.events.sent())
        advance(bench, 2.0)
        assert controller.joints_deg[0] == pytest.approx(5.0)
        before = len(bench.events.sent())
        assert session.confirm_power_on_pose()
        assert session.position_trust is PositionTrust.TRUSTED
        params = controller.parameters
        angles = enumerate(params.power_on_angles, start=1)
        expected = b"".join(f"P J{j}={params.degrees_to_pulses(j, a)}\r\n".encode() for j, a in angles)
        assert wait_until(lambda: expected in bench.events.sent()[before:].replace(b"\x05", b""))  # in order
        advance(bench, 0.1)
        assert controller.joints_deg == pytest.approx(params.power_on_angles)
        assert wait_until(lambda: session.positions.complete)
    finally:
        session.close()


def test_connecting_afresh_keeps_not_homed(tmp_path) -> None:
    bench = open_bench(tmp_path, 1)
    session = bench.session
    try:
        emergency_stop(bench)
        assert wait_until(lambda: session.position_trust is PositionTrust.NOT_HOMED)
        session.connect(f"sim://?state={tmp_path}&clock=manual").result(5)
        # The counters restarted wherever the arm stood; a new connection does not home it.
        assert session.position_trust is PositionTrust.NOT_HOMED
        assert [e.trust for e in bench.events.of(PositionTrustChanged)] == [PositionTrust.NOT_HOMED]
    finally:
        session.close()
