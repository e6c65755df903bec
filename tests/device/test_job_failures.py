"""Every job's failure paths against sim://: mode changes, uploads in each phase, queries, teach, connect.

The controller is made to misbehave through its public seams only: what reaches it (`receive`), where its
answers go (`attach`), its clock; never by stubbing the session."""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterator

import pytest
from round_trip import flushed, round_trip
from session_harness import SimSession, connected_session, wait_until

from app.device import mode_change, protocol
from app.device.controller_parameters import read_firmware
from app.device.events import JobFinished, JobKind, SessionState, StateChanged
from app.device.file_transfer import read_back, upload
from app.device.jobs import JobCancelled, JobFailed
from app.device.messages import Mode
from app.device.protocol import Slot
from app.device.session import Session

SLOT = Slot.run(4)
OLD = "G06 T=1\n"


@pytest.fixture
def sim(tmp_path) -> Iterator[SimSession]:
    bench = connected_session(f"sim://?state={tmp_path}&clock=manual")
    yield bench
    bench.session.close()


def _line_changes(
    monkeypatch: pytest.MonkeyPatch, bench: SimSession, change: Callable[[bytes], bytes]
) -> None:
    """From now on the controller takes in `change(data)` for what the host wrote: a line that loses or
    alters bytes."""
    controller = bench.controller
    receive = controller.receive
    monkeypatch.setattr(controller, "receive", lambda data: receive(change(data)))


def _sent_since(bench: SimSession, mark: int) -> bytes:
    return bench.events.sent()[mark:]


def _polls_resume(bench: SimSession) -> bool:
    polls = bench.events.sent().count(b"\x05")
    return wait_until(lambda: bench.events.sent().count(b"\x05") >= polls + 3)


def _upload_old(bench: SimSession) -> bytes:
    assert upload(bench.session, SLOT, "old", OLD).result(10).verified
    assert wait_until(lambda: bench.session.mode is Mode.IDLE)
    return protocol.upload_body(OLD, "gbk")


# --- mode changes -----------------------------------------------------------------------------------


def test_a_mode_already_reached_sends_no_mode_byte(sim) -> None:
    mark = len(sim.events.sent())
    assert sim.session.set_mode(Mode.IDLE).result(5) is Mode.IDLE
    round_trip(sim.session)
    assert _sent_since(sim, mark).replace(b"\x05", b"") == b""


def test_a_controller_that_does_not_answer_0x05_is_not_sent_a_mode_byte(sim) -> None:
    sim.controller.attach(None)  # it hears, but its answers go nowhere
    mark = len(sim.events.sent())
    with pytest.raises(JobFailed, match="does not answer 0x05: check the cable"):
        sim.session.set_mode(Mode.DEBUG).result(5)
    flushed(sim.session)
    assert _sent_since(sim, mark).replace(b"\x05", b"") == b""
    assert sim.controller.mode is Mode.IDLE


def test_a_controller_that_ignores_0x11_fails_the_file_mode_and_polling_resumes(sim, monkeypatch) -> None:
    _line_changes(monkeypatch, sim, lambda data: data.replace(b"\x11", b""))
    with pytest.raises(JobFailed, match="did not enter file mode"):
        sim.session.set_mode(Mode.FILE).result(5)
    assert sim.controller.mode is Mode.IDLE
    assert sim.session.mode is Mode.IDLE
    assert _polls_resume(sim)  # the job's suspension of the poller ended with it


def test_a_mode_never_confirmed_fails_after_asking_again(sim, monkeypatch) -> None:
    _line_changes(monkeypatch, sim, lambda data: data.replace(b"\x14", b""))
    mark = len(sim.events.sent())
    with pytest.raises(JobFailed, match="did not confirm debug mode") as failed:
        sim.session.set_mode(Mode.DEBUG).result(10)
    assert failed.value.text.zh == "控制器没有确认进入 DEBUG 模式"
    assert _sent_since(sim, mark).count(b"\x05") >= 3  # asked again and again within the time allowed
    assert sim.controller.mode is Mode.IDLE


def test_a_mode_that_is_not_left_fails_the_change(sim, monkeypatch) -> None:
    assert sim.session.set_mode(Mode.DEBUG).result(5) is Mode.DEBUG
    _line_changes(monkeypatch, sim, lambda data: data.replace(b"\x10", b""))
    with pytest.raises(JobFailed, match="did not leave debug mode"):
        sim.session.set_mode(Mode.RUN).result(10)
    round_trip(sim.session)
    assert sim.controller.mode is Mode.DEBUG
    assert b"\x13" not in sim.events.sent()  # never asked for run mode from anywhere but idle


def _running_a_long_move(bench: SimSession) -> None:
    assert upload(bench.session, Slot.run(0), "long", "G00 J1=90\n").result(10).verified
    assert bench.session.set_mode(Mode.RUN).result(5) is Mode.RUN
    assert bench.controller.wait_received(len(bench.events.sent()), 5)
    bench.controller.advance(1.0)
    assert not bench.controller.at_rest


def test_a_run_that_does_not_come_to_rest_is_reported_still_running(sim, monkeypatch) -> None:
    _running_a_long_move(sim)
    monkeypatch.setattr(mode_change, "_LEAVE_TIMEOUT_S", 1.0)
    # On the manual clock the arm never finishes braking after the 0x30: every 0x10 is ignored.
    with pytest.raises(JobFailed, match="stayed in run mode after stop and 0x10"):
        sim.session.set_mode(Mode.IDLE).result(10)
    sent = sim.events.sent()
    assert sent.count(b"\x10", sent.rindex(b"0")) >= 3
    assert sim.controller.mode is Mode.RUN and sim.controller.paused
    sim.controller.advance(5.0)  # it comes to rest: now it can be left
    assert sim.session.set_mode(Mode.IDLE).result(10) is Mode.IDLE


def test_leaving_a_run_can_be_cancelled_while_it_waits_for_the_arm(sim) -> None:
    _running_a_long_move(sim)
    mark = len(sim.events.sent())
    job = sim.session.set_mode(Mode.IDLE)
    assert wait_until(lambda: _sent_since(sim, mark).count(b"\x10") >= 2)  # repeating 0x10, in vain
    job.cancel()
    with pytest.raises(JobCancelled):
        job.result(5)
    assert wait_until(lambda: any(e.job_id == job.id for e in sim.events.of(JobFinished)))
    finished = [e for e in sim.events.of(JobFinished) if e.job_id == job.id]
    assert len(finished) == 1 and not finished[0].ok
    assert sim.controller.mode is Mode.RUN


def _reset_then_debug(bench: SimSession, advance: bool) -> Mode:
    """Reset (it drives J3 and J5 by 90°: seconds of simulated time), then ask for debug mode, letting the
    clock run meanwhile or not."""
    session, controller = bench.session, bench.controller
    assert session.set_mode(Mode.RESET).result(5) is Mode.RESET
    job = session.set_mode(Mode.DEBUG)
    if advance:
        assert controller.wait_received(len(bench.events.sent()), 5)
        while not job.future.done():
            controller.advance(0.2)
            wait_until(job.future.done, timeout=0.02)
    return job.result(10)


def test_leaving_reset_waits_for_its_end(sim) -> None:
    assert _reset_then_debug(sim, advance=True) is Mode.DEBUG
    assert sim.controller.joints_deg == pytest.approx((0.0,) * 6, abs=1e-6)


def test_a_reset_that_does_not_end_fails_the_change(sim, monkeypatch) -> None:
    monkeypatch.setattr(mode_change, "_RESET_TIMEOUT_S", 1.0)
    with pytest.raises(JobFailed, match="reset did not end in idle"):
        _reset_then_debug(sim, advance=False)
    round_trip(sim.session)
    assert sim.controller.mode is Mode.RESET
    assert b"\x14" not in sim.events.sent()


# --- uploads, phase by phase ------------------------------------------------------------------------


def test_an_upload_whose_file_mode_fails_sends_nothing_of_the_file(sim, monkeypatch) -> None:
    old = _upload_old(sim)
    _line_changes(monkeypatch, sim, lambda data: data.replace(b"\x11", b""))
    mark = len(sim.events.sent())
    with pytest.raises(JobFailed, match="did not enter file mode"):
        upload(sim.session, SLOT, "new", "G06 T=2\n").result(10)
    round_trip(sim.session)
    assert b"WR=" not in _sent_since(sim, mark)
    assert sim.controller.slot(SLOT).body == old


def test_an_upload_whose_cable_is_pulled_while_sending_is_lost(tmp_path) -> None:
    bench = connected_session(f"sim://?state={tmp_path}&clock=manual&disconnect_after=600")
    try:
        old = _upload_old(bench)
        job = upload(bench.session, SLOT, "new", "G06 T=2 // " + "y" * 2000 + "\n")
        with pytest.raises(JobFailed, match="connection was lost during the upload to T_4: upload again"):
            job.result(10)
        assert bench.session.state is SessionState.LOST
        assert len(bench.events.sent().partition(b"WR=T_4\r\nnew")[2]) < 2000
        bench.controller.advance(3.0)
        assert bench.controller.slot(SLOT).body == old
    finally:
        bench.session.close()


def test_an_upload_the_controller_never_confirms_fails_saying_so(sim, monkeypatch) -> None:
    # A controller that stores the file but whose answer never arrives (real hardware may stay silent).
    controller = sim.controller
    receive = controller.receive

    def mute_once_the_header_arrives(data: bytes) -> None:
        if b"WR=T_4" in data:
            controller.attach(None)
        receive(data)

    monkeypatch.setattr(controller, "receive", mute_once_the_header_arrives)
    with pytest.raises(
        JobFailed, match="no answer after uploading T_4: the controller did not say OK"
    ) as failed:
        upload(sim.session, SLOT, "new", "G06 T=2\n").result(10)
    assert failed.value.text.zh == "上传 T_4 后没有应答：控制器没有回复 OK"
    flushed(sim.session)
    assert b"WR=H_4" not in sim.events.sent()  # nothing confirmed: no read-back either


def test_an_upload_the_controller_refuses_fails_with_its_err(sim, monkeypatch) -> None:
    old = _upload_old(sim)
    controller = sim.controller
    receive = controller.receive
    cut = threading.Event()

    def lose_the_rest(data: bytes) -> None:
        head, marker, _ = data.partition(b"~")
        receive(head)
        if marker:
            cut.set()

    # The end of the body is lost on the line: the controller waits for it, then drops it after 2 s.
    monkeypatch.setattr(controller, "receive", lose_the_rest)
    job = upload(sim.session, SLOT, "new", "G06 T=2 // ~ the rest is lost\n")
    assert cut.wait(5)
    assert not job.future.done()  # waiting for the controller's answer
    controller.advance(2.5)
    with pytest.raises(JobFailed, match="refused the upload to T_4: ERR timeout") as failed:
        job.result(10)
    assert failed.value.text.zh == "控制器拒绝了上传到 T_4：ERR timeout"
    assert sim.controller.slot(SLOT).body == old
    assert wait_until(lambda: sim.session.mode is Mode.IDLE)  # file mode left after the failure


def test_an_upload_that_reads_back_other_bytes_fails_verification(sim, monkeypatch) -> None:
    _line_changes(monkeypatch, sim, lambda data: data.replace(b"~", b"#"))  # one byte altered on the line
    with pytest.raises(
        JobFailed, match="verification failed: T_4 holds 22 bytes that differ from the 22 sent"
    ) as failed:
        upload(sim.session, SLOT, "new", "G06 T=2 // ~ altered\n").result(10)
    assert failed.value.text.zh == "校验失败：T_4 中的 22 字节与发送的 22 字节不一致"
    assert sim.controller.slot(SLOT).body == b"G06 T=2 // # altered\r\n"
    assert wait_until(lambda: sim.session.mode is Mode.IDLE)


def test_a_read_back_whose_file_mode_fails_reads_nothing(sim, monkeypatch) -> None:
    _line_changes(monkeypatch, sim, lambda data: data.replace(b"\x11", b""))
    with pytest.raises(JobFailed, match="did not enter file mode"):
        read_back(sim.session, SLOT, 100).result(10)
    round_trip(sim.session)
    assert b"WR=H_4" not in sim.events.sent()


# --- queries, teach, firmware, connect --------------------------------------------------------------


def test_a_query_unanswered_in_idle_mode_times_out_naming_it(sim) -> None:
    # idle mode ignores lines: P=VE goes unanswered
    with pytest.raises(JobFailed, match=r"no reply to P=VE within 0\.3 s") as failed:
        sim.session.query("VE", timeout=0.3).result(5)
    assert failed.value.text.zh == "0.3 秒内没有收到 P=VE 的应答"


def test_teaching_outside_debug_mode_times_out_asking_for_it(sim) -> None:
    with pytest.raises(JobFailed, match=r"no teach position within 0\.3 s: is the controller in debug mode"):
        sim.session.teach(timeout=0.3).result(5)


def test_a_firmware_line_that_never_comes_is_not_known(sim) -> None:
    assert sim.session.set_mode(Mode.DEBUG).result(5) is Mode.DEBUG
    sim.controller.attach(None)  # the controller hears `G09 COPYRIGHT` but its answer is lost
    assert read_firmware(sim.session).result(5) is None
    assert b"G09 COPYRIGHT\r\n" in sim.events.sent()


def test_connecting_to_a_port_that_cannot_open_says_why() -> None:
    events: list[StateChanged] = []
    session = Session(lambda e: events.append(e) if isinstance(e, StateChanged) else None)
    try:
        with pytest.raises(JobFailed, match="colour"):
            session.connect("sim://?colour=red").result(5)
        assert session.state is SessionState.DISCONNECTED
        assert events[-1].state is SessionState.DISCONNECTED and "colour" in events[-1].reason
    finally:
        session.close()


def test_a_job_runs_after_the_one_that_failed_before_it(sim) -> None:
    failing = sim.session.query("VE", timeout=0.2)
    after = sim.session.submit(JobKind.QUERY, lambda job: "ran")
    with pytest.raises(JobFailed):
        failing.result(5)
    assert after.result(5) == "ran"


def test_a_job_failure_is_reported_once_as_an_event(sim) -> None:
    job = sim.session.query("VE", timeout=0.2)
    with pytest.raises(JobFailed):
        job.result(5)
    assert wait_until(lambda: any(e.job_id == job.id for e in sim.events.of(JobFinished)))
    (finished,) = [e for e in sim.events.of(JobFinished) if e.job_id == job.id]
    assert not finished.ok and finished.kind is JobKind.QUERY
    assert finished.error.en == "no reply to P=VE within 0.2 s"
