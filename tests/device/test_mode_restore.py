"""Transfers enter file mode for the technician and return to the mode they found, never in run or homing."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from session_harness import SimSession, connected_session, wait_until

from app.device import protocol
from app.device.file_transfer import read_back, read_slots, upload
from app.device.jobs import JobFailed
from app.device.messages import Mode
from app.device.protocol import Slot

PROGRAM = "G06 T=10\nG00 J1=5\n"


@pytest.fixture
def sim(tmp_path) -> Iterator[SimSession]:
    bench = connected_session(f"sim://?state={tmp_path}&clock=manual")
    yield bench
    bench.session.close()


def _settled(sim: SimSession, mode: Mode) -> bool:
    return wait_until(lambda: sim.session.mode is mode and sim.controller.mode is mode)


def test_upload_from_debug_mode_returns_to_debug_mode(sim) -> None:
    session = sim.session
    assert session.set_mode(Mode.DEBUG).result(5) is Mode.DEBUG
    assert upload(session, Slot.run(4), "p", PROGRAM).result(10).verified
    assert _settled(sim, Mode.DEBUG)
    # Through file mode and out of it: 0x11 … 0x10 then 0x14.
    sent = sim.events.sent().replace(b"\x05", b"")
    assert sent.endswith(b"\x10\x14")
    assert sim.controller.slot(Slot.run(4)).body == protocol.upload_body(PROGRAM)


def test_read_back_from_idle_returns_to_idle(sim) -> None:
    session = sim.session
    upload(session, Slot.run(4), "p", PROGRAM).result(10)
    assert _settled(sim, Mode.IDLE)
    assert read_back(session, Slot.run(4), 1000).result(10) == protocol.upload_body(PROGRAM)
    assert _settled(sim, Mode.IDLE)
    assert not sim.events.sent().replace(b"\x05", b"").endswith(b"\x14")


def test_read_back_from_debug_mode_returns_to_debug_mode(sim) -> None:
    session = sim.session
    upload(session, Slot.run(6), "p", PROGRAM).result(10)
    session.set_mode(Mode.DEBUG).result(5)
    assert read_back(session, Slot.run(6), 1000).result(10) == protocol.upload_body(PROGRAM)
    assert _settled(sim, Mode.DEBUG)


def test_restore_mode_off_leaves_debug_mode_for_idle(sim) -> None:
    session = sim.session
    session.set_mode(Mode.DEBUG).result(5)
    upload(session, Slot.run(4), "p", PROGRAM, restore_mode=False).result(10)
    assert _settled(sim, Mode.IDLE)


def test_a_failed_verify_still_restores_the_mode(tmp_path) -> None:
    # A verify that fails (bytes changed on the line) is no cancel: the mode found is restored all the same.
    bench = connected_session(f"sim://?state={tmp_path}&clock=manual")
    session = bench.session
    try:
        session.set_mode(Mode.DEBUG).result(5)
        big = "G06 T=1 // " + "q" * 3000 + "\n"
        cable = session.link.port.cable
        cable._dice_in = _FlipOne(ord("q"), 100)  # controller -> PC: one byte of the read-back changed
        with pytest.raises(JobFailed, match="verification failed"):
            upload(session, Slot.run(8), "big", big).result(15)
        assert _settled(bench, Mode.DEBUG)
    finally:
        session.close()


class _FlipOne:
    """Stands in for the cable's controller-to-PC faults (FaultPlan's corrupt= strikes both directions):
    changes the n-th `byte` from the controller, once. Only the read-back carries the body's bytes."""

    def __init__(self, byte: int, nth: int) -> None:
        self._byte = byte
        self._left = nth

    def apply(self, byte: int) -> int:
        if byte == self._byte:
            self._left -= 1
            if self._left == 0:
                return byte ^ 0x01
        return byte


@pytest.mark.parametrize("mode", [Mode.RUN, Mode.HOMING])
def test_transfers_are_refused_at_once_while_a_program_runs_or_homes(sim, mode) -> None:
    session, events = sim.session, sim.events
    upload(session, Slot.run(2), "old", PROGRAM).result(10)
    assert session.set_mode(mode).result(5) is mode
    before = len(events.sent())
    what = "running a program" if mode is Mode.RUN else "homing"
    with pytest.raises(JobFailed, match=f"the controller is {what}.*entering it would stop the program"):
        upload(session, Slot.run(2), "new", "G06 T=2\n").result(5)
    with pytest.raises(JobFailed, match=what):
        read_back(session, Slot.run(2), 100).result(5)
    with pytest.raises(JobFailed, match=what):
        read_slots(session, [Slot.run(2)], 100).result(5)
    # Nothing but mode queries went out: no stop, no 0x10, no 0x11.
    assert set(events.sent()[before:]) <= {0x05}
    assert sim.controller.mode is mode
    assert sim.controller.slot(Slot.run(2)).body == protocol.upload_body(PROGRAM)


def test_read_slots_reads_many_in_one_visit_and_empty_ones_fast(sim) -> None:
    import time

    session = sim.session
    upload(session, Slot.run(1), "a", "G06 T=1\n").result(10)
    upload(session, Slot.homing(), "oq", "G06 T=3\n").result(10)
    session.set_mode(Mode.DEBUG).result(5)
    before = sim.events.sent().count(b"\x11")
    slots = [Slot.run(1), Slot.run(2), Slot.run(3), Slot.homing()]
    start = time.monotonic()
    got = read_slots(session, slots, 1000).result(20)
    elapsed = time.monotonic() - start
    assert got == {
        Slot.run(1): protocol.upload_body("G06 T=1\n"),
        Slot.run(2): b"",
        Slot.run(3): b"",
        Slot.homing(): protocol.upload_body("G06 T=3\n"),
    }
    assert sim.events.sent().count(b"\x11") == before + 1
    # Two empty slots at READ_EMPTY_QUIET_S and two ends at READ_END_QUIET_S, not the 2 s of one read.
    assert elapsed < 4 * 0.25 + 1.5
    assert _settled(sim, Mode.DEBUG)
