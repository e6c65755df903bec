"""Reading many slots of a controller that answers late: each slot keeps its own bytes."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from session_harness import SimSession, connected_session

from app.device import conventions, protocol
from app.device.file_transfer import read_slots, upload
from app.device.protocol import Slot

# Each byte 0.12 s late either way: a WR= request is answered 0.24 s after it has left the port, later than
# the fixed READ_EMPTY_QUIET_S (0.2 s) after which a slot that has sent nothing is taken as empty.
LATENCY_S = 0.12


@pytest.fixture
def slow(tmp_path) -> Iterator[SimSession]:
    assert 2 * LATENCY_S > conventions.READ_EMPTY_QUIET_S
    bench = connected_session(f"sim://?state={tmp_path}&clock=manual&latency={LATENCY_S}")
    yield bench
    bench.session.close()


def test_a_late_answer_is_not_taken_for_the_next_slot(slow) -> None:
    session = slow.session
    upload(session, Slot.run(1), "one", "G06 T=1\n").result(20)
    upload(session, Slot.run(3), "three", "G06 T=3\n").result(20)
    slots = [Slot.run(1), Slot.run(2), Slot.run(3), Slot.run(4)]
    got = read_slots(session, slots, 1000).result(60)
    # Before: T_1 read as empty and its program given to T_2 (and T_3's to T_4), which a backup would then
    # have written into T_2 on a restore.
    assert got == {
        Slot.run(1): protocol.upload_body("G06 T=1\n"),
        Slot.run(2): b"",
        Slot.run(3): protocol.upload_body("G06 T=3\n"),
        Slot.run(4): b"",
    }
