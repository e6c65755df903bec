"""The controller's own parameter file read back on connect, and its firmware line, against sim://."""

from __future__ import annotations

import pytest
from session_harness import connected_session, wait_until
from sim_state import parameter_file, sim_state, sim_url

from app.device.controller_parameters import read_firmware, read_parameters
from app.device.jobs import JobFailed
from app.device.messages import Mode
from app.device.protocol import Slot


def test_reads_the_controllers_own_file_and_leaves_it_idle(tmp_path) -> None:
    doc = parameter_file({"_j2pul": 288000, "_sLp0": 45, "_sLn0": -45})
    sim = connected_session(sim_url(sim_state(tmp_path, doc.body_bytes())))
    try:
        result = read_parameters(sim.session).result(10)
        assert result.document.body_bytes() == doc.body_bytes()
        assert result.parameters.pulses_per_rev[1] == 288000
        limit = result.parameters.limit(1)
        assert (limit.negative, limit.positive) == (-45, 45)
        # idle again after the read (the 0x10 is queued by the job, then written)
        assert wait_until(lambda: b"\x10" in sim.events.sent().partition(b"WR=P,")[2])
        assert sim.events.sent().index(b"\x11") < sim.events.sent().index(b"WR=P,")
        assert wait_until(lambda: sim.session.mode is Mode.IDLE)
        assert sim.controller.mode is Mode.IDLE
    finally:
        sim.session.close()


def test_refuses_to_read_while_a_program_runs(tmp_path) -> None:
    sim = connected_session(sim_url(sim_state(tmp_path, parameter_file({}).body_bytes())))
    try:
        sim.session.set_mode(Mode.RUN).result(5)
        sent_before = len(sim.events.sent())
        with pytest.raises(JobFailed, match="run mode"):
            read_parameters(sim.session).result(10)
        assert b"WR=P" not in sim.events.sent()[sent_before:]
        assert sim.controller.mode is Mode.RUN  # the program was not stopped for it
    finally:
        sim.session.close()


def test_a_file_with_an_error_is_refused_with_its_line(tmp_path) -> None:
    body = parameter_file({"_sLp1": -200}).body_bytes()  # positive limit below the negative one
    sim = connected_session(sim_url(sim_state(tmp_path, body)))
    try:
        with pytest.raises(JobFailed, match=r"error\(s\): line \d+: R0"):
            read_parameters(sim.session).result(10)
        assert wait_until(lambda: sim.session.mode is Mode.IDLE)
    finally:
        sim.session.close()


def test_an_empty_answer_is_refused(tmp_path) -> None:
    folder = sim_state(tmp_path, b"")
    sim = connected_session(sim_url(folder))
    try:
        assert sim.controller.slot(Slot.parameters().wire_name).body == b""
        with pytest.raises(JobFailed, match="no parameter file"):
            read_parameters(sim.session).result(10)
    finally:
        sim.session.close()


def test_a_controller_that_stops_answering_gives_a_clear_failure(tmp_path) -> None:
    # The cable breaks right after the mode query is answered: no read-back arrives.
    sim = connected_session(sim_url(sim_state(tmp_path, parameter_file({}).body_bytes()), "clock=manual"))
    try:
        sim.controller.attach(None)  # the controller goes silent
        with pytest.raises(JobFailed, match="0x05"):
            read_parameters(sim.session).result(10)
    finally:
        sim.session.close()


def test_firmware_line_is_asked_in_debug_mode(tmp_path) -> None:
    sim = connected_session(sim_url(sim_state(tmp_path, parameter_file({}).body_bytes())))
    try:
        assert read_firmware(sim.session).result(10) is None  # idle ignores lines: not even sent
        assert b"COPYRIGHT" not in sim.events.sent()
        sim.session.set_mode(Mode.DEBUG).result(5)
        assert read_firmware(sim.session).result(10) == "ROBOTANNO 180521"
        assert b"G09 COPYRIGHT\r\n" in sim.events.sent()
        assert sim.controller.mode is Mode.DEBUG
    finally:
        sim.session.close()


def test_firmware_is_not_asked_while_a_program_runs(tmp_path) -> None:
    sim = connected_session(sim_url(sim_state(tmp_path, parameter_file({}).body_bytes())))
    try:
        sim.session.set_mode(Mode.RUN).result(5)
        assert read_firmware(sim.session).result(10) is None
        assert b"COPYRIGHT" not in sim.events.sent()
        assert sim.controller.mode is Mode.RUN
    finally:
        sim.session.close()


def test_two_reads_that_differ_are_refused(tmp_path, monkeypatch) -> None:
    # A line that loses a byte of the second read (as noise would): the file is not taken.
    doc = parameter_file({})
    sim = connected_session(sim_url(sim_state(tmp_path, doc.body_bytes())))
    try:
        flash = sim.controller._files._flash
        reads = []

        def read_body(slot):
            body = doc.body_bytes()
            reads.append(slot)
            return body if len(reads) == 1 else body.replace(b"320000", b"32000", 1)

        monkeypatch.setattr(flash, "read_body", read_body)
        with pytest.raises(JobFailed, match="two reads of INI differ"):
            read_parameters(sim.session).result(10)
        assert len(reads) == 2
        assert wait_until(lambda: sim.controller.mode is Mode.IDLE)  # file mode left all the same
    finally:
        sim.session.close()


def test_a_connection_lost_during_the_read_is_named_not_taken_for_a_cancel(tmp_path) -> None:
    # 900 bytes both ways: the polls, the request and part of the first read of the 1,546-byte file.
    url = sim_url(
        sim_state(tmp_path, parameter_file({}).body_bytes()), "clock=manual", "disconnect_after=900"
    )
    sim = connected_session(url)
    try:
        with pytest.raises(JobFailed, match="connection was lost while reading") as failure:
            read_parameters(sim.session).result(10)
        assert "read it again once the connection is back" in str(failure.value)
        assert "连接中断" in failure.value.text.zh and "取消" not in failure.value.text.zh
    finally:
        sim.session.close()
