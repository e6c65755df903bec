"""A cancelled transfer restores the mode it found; an emergency stop is not undone by it (idle stays)."""

from __future__ import annotations

import pytest
from session_harness import connected_session, wait_until

from app.device.file_transfer import upload
from app.device.jobs import JobCancelled, JobFailed
from app.device.messages import Mode
from app.device.protocol import Slot

BODY = "G06 T=2 // " + "x" * 20_000 + "\n"  # about 1.7 s at the line rate


def _mid_upload(tmp_path):
    # On the wall clock: the controller drops the incomplete body 2 s after its last byte.
    bench = connected_session(f"sim://?state={tmp_path}&clock=wall&line_rate=1")
    session = bench.session
    assert session.set_mode(Mode.DEBUG).result(5) is Mode.DEBUG
    before = bench.controller.bytes_received
    job = upload(session, Slot.run(7), "new", BODY)
    assert bench.controller.wait_received(before + 3000, 10)
    assert not job.future.done()
    return bench, job


def test_a_cancelled_upload_returns_to_debug_mode(tmp_path) -> None:
    bench, job = _mid_upload(tmp_path)
    session = bench.session
    try:
        job.cancel()
        with pytest.raises(JobCancelled):
            job.result(10)
        # Before: left in idle, as after an emergency stop; the technician's jog keys then did nothing.
        assert wait_until(lambda: session.mode is Mode.DEBUG and bench.controller.mode is Mode.DEBUG)
    finally:
        session.close()


def test_an_emergency_stop_mid_upload_is_not_undone_by_the_mode_restore(tmp_path) -> None:
    bench, job = _mid_upload(tmp_path)
    session = bench.session
    try:
        mark = len(bench.events.sent())
        session.emergency_stop()
        with pytest.raises((JobCancelled, JobFailed)):
            job.result(10)
        assert wait_until(lambda: bench.controller.mode is Mode.IDLE and session.mode is Mode.IDLE)
        assert b"\x14" not in bench.events.sent()[mark:]
    finally:
        session.close()
