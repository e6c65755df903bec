"""The session against the simulated controller through sim://: modes, health, jog, teach, transfers."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator

import pytest
from round_trip import PollWitness
from session_harness import SimSession, connected_session, wait_until

from app.device import protocol
from app.device.emergency_stop import EStopPart
from app.device.events import HealthChanged, JobKind, JobProgress, MessageReceived, SessionState, StateChanged
from app.device.file_transfer import read_back, upload
from app.device.jobs import JobCancelled, JobFailed
from app.device.messages import ErrorReply, Mode, TeachForm
from app.device.protocol import JogDirection, Slot

PROGRAM = "G00 J1=10 J2=0 J3=-90 J4=0 J5=-90 J6=0 // 第一点\nG06 T=500\nG00 J1=0\n"


@pytest.fixture
def sim(tmp_path) -> Iterator[SimSession]:
    bench = connected_session(f"sim://?state={tmp_path}&clock=manual")
    yield bench
    bench.session.close()


def test_connect_polls_the_mode(sim) -> None:
    session = sim.session
    assert session.state is SessionState.ONLINE
    assert session.mode is Mode.IDLE
    assert wait_until(lambda: session.health[0] >= 3)
    assert session.health[1] == 0


def test_mode_changes_go_through_idle_and_are_confirmed(sim) -> None:
    session, events, controller = sim.session, sim.events, sim.controller
    assert session.set_mode(Mode.DEBUG).result(5) is Mode.DEBUG
    assert controller.mode is Mode.DEBUG
    assert session.set_mode(Mode.RUN).result(5) is Mode.RUN
    sent = events.sent().replace(b"\x05", b"")
    assert sent.endswith(b"\x14\x10\x13")  # debug, idle, run
    assert controller.mode is Mode.RUN


def test_leaving_run_mode_sends_stop_first(sim) -> None:
    session, events, controller = sim.session, sim.events, sim.controller
    session.set_mode(Mode.RUN).result(5)
    before = len(events.sent())
    assert session.set_mode(Mode.IDLE).result(10) is Mode.IDLE
    after = events.sent()[before:].replace(b"\x05", b"")
    assert after.startswith(b"0") and b"\x10" in after
    assert controller.mode is Mode.IDLE


def test_file_mode_is_polled_without_a_fault(sim) -> None:
    session, events, controller = sim.session, sim.events, sim.controller
    session.set_mode(Mode.FILE).result(5)
    assert controller.mode is Mode.FILE
    count = events.sent().count(b"\x05")
    witness = PollWitness(poll_hz=20.0)  # as the session's
    try:
        witness.wait_polls(4)  # three poll periods and more: past UNANSWERED_POLLS_LIMIT
    finally:
        witness.close()
    # Polled outside a transfer (an answer would show that the controller left file mode: test_emergency_
    # stop_modes.py, also for "none during a transfer"), but 0x05 goes unanswered there: no poll missed.
    assert events.sent().count(b"\x05") > count
    assert session.mode is Mode.FILE and session.health[1] == 0
    assert session.state is SessionState.ONLINE
    session.set_mode(Mode.IDLE).result(5)
    assert wait_until(lambda: events.sent().count(b"\x05") > count + 2)


def test_a_silent_controller_is_reported_not_responding(tmp_path) -> None:
    bench = connected_session(f"sim://?state={tmp_path}&clock=manual")
    session, events = bench.session, bench.events
    try:
        session.set_mode(Mode.FILE).result(5)
        session.note_mode(Mode.IDLE)  # pretend we lost track: polls now go unanswered
        assert wait_until(lambda: session.state is SessionState.NOT_RESPONDING, timeout=3)
        assert any(e.missed >= 3 for e in events.of(HealthChanged))
        reasons = [e.reason for e in events.of(StateChanged) if e.state is SessionState.NOT_RESPONDING]
        assert "unanswered" in reasons[0]
    finally:
        session.close()


def test_jog_then_stop_then_teach(sim) -> None:
    session, events, controller = sim.session, sim.events, sim.controller
    session.set_mode(Mode.DEBUG).result(5)
    session.jog(2, JogDirection.MINUS)
    assert wait_until(lambda: b"J2-\r\n" in events.sent())
    assert controller.wait_received(len(events.sent()), 5)  # recorded bytes have reached it
    controller.advance(1.0)
    session.jog_stop(2)
    assert wait_until(lambda: b"J20\r\n" in events.sent())
    assert controller.wait_received(len(events.sent()), 5)
    controller.advance(1.0)
    taught = session.teach().result(5)
    assert taught.form is TeachForm.JOINT
    assert taught.values[1] < -1.0  # J2 moved in the minus direction
    assert taught.values[0] == 0.0 and taught.values[2] == -90.0
    assert abs(taught.values[1] - controller.joints_deg[1]) < 1e-3


def test_query_returns_the_value(sim) -> None:
    session = sim.session
    session.set_mode(Mode.DEBUG).result(5)
    session.set_value("VE", 20000)
    reply = session.query("VE").result(5)
    assert reply.number == 20000


def test_upload_is_verified_by_read_back(sim) -> None:
    session, controller = sim.session, sim.controller
    result = upload(session, Slot.run(5), "pick", PROGRAM).result(10)
    assert result.verified
    body = protocol.upload_body(PROGRAM, "gbk")
    assert controller.slot(Slot.run(5)).body == body
    assert read_back(session, Slot.run(5), 10_000).result(10) == body
    assert wait_until(lambda: session.mode is Mode.IDLE)


def test_upload_to_ini_applies_the_parameters(sim) -> None:
    from app.robot.params.document import vendor_document

    session, controller = sim.session, sim.controller
    doc = vendor_document()
    doc.set("_sLp1", "45")
    upload(session, Slot.parameters(), "Parameter.ini", doc.body_bytes()).result(10)
    assert controller.parameters.limit(2).positive == 45


def test_cancelled_upload_leaves_the_slot_as_it_was(tmp_path) -> None:
    # On the wall clock: the controller drops the body 2 s after its last byte, while the job waits for it.
    bench = connected_session(f"sim://?state={tmp_path}&clock=wall&line_rate=1")
    session, events, controller = bench.session, bench.events, bench.controller
    try:
        upload(session, Slot.run(7), "old", "G06 T=1\n").result(10)
        old = controller.slot(Slot.run(7)).body
        body = "G06 T=2 // " + "x" * 20_000 + "\n"  # about 1.7 s at the line rate
        message = protocol.upload(Slot.run(7), "new", body)
        before = controller.bytes_received
        job = upload(session, Slot.run(7), "new", body)
        # Cancelled once a measured part of the body has reached the controller: in the middle of it.
        assert controller.wait_received(before + 3000, 10)
        assert not job.future.done()
        job.cancel()
        with pytest.raises(JobCancelled, match="upload cancelled: the slot keeps what it held before"):
            job.result(10)  # the words of file_transfer._follow: it stopped the message it was sending
        sent_x = events.sent().count(b"x")  # only the new body holds an `x`
        assert 2000 < sent_x < 20_000
        progress = [e for e in events.of(JobProgress) if e.job_id == job.id]
        assert progress and all(e.total == len(message) and e.done < e.total for e in progress)
        # The controller dropped the incomplete body (2 s after its last byte), and only then was file mode
        # left: a 0x10 sooner would have been taken as a body byte.
        dropped = [e for e in events.of(MessageReceived) if e.message == ErrorReply("timeout", "ERR timeout")]
        assert dropped
        assert controller.slot(Slot.run(7)).body == old
        assert wait_until(lambda: session.mode is Mode.IDLE and controller.mode is Mode.IDLE)
    finally:
        session.close()


def test_unplugged_mid_upload_is_lost_and_the_slot_is_intact(tmp_path) -> None:
    bench = connected_session(f"sim://?state={tmp_path}&clock=manual")
    session = bench.session
    try:
        upload(session, Slot.run(3), "old", "G06 T=1\n").result(10)
        session.close()
        bench = connected_session(f"sim://?state={tmp_path}&clock=manual&disconnect_after=400")
        session, controller = bench.session, bench.controller
        body = "G06 T=2 // " + "y" * 2000 + "\n"
        job = upload(session, Slot.run(3), "new", body)
        with pytest.raises(JobFailed, match="the connection was lost during the upload to T_3"):
            job.result(10)
        assert wait_until(lambda: session.state is SessionState.LOST)
        # The cable was pulled with a measured part of the body at the controller: its header and some of
        # the `y`s, far from all of them (400 bytes both ways, polls included).
        header = len(protocol.upload(Slot.run(3), "new", body)) - len(protocol.upload_body(body))
        arrived = controller.bytes_received
        assert header + 100 < arrived < 400
        session.close()
        bench = connected_session(f"sim://?state={tmp_path}&clock=manual")
        session, controller = bench.session, bench.controller
        assert controller.slot(Slot.run(3)).body == protocol.upload_body("G06 T=1\n", "gbk")
    finally:
        session.close()


def test_emergency_stop_goes_ahead_of_a_queued_upload(tmp_path) -> None:
    bench = connected_session(f"sim://?state={tmp_path}&clock=manual&line_rate=1")
    session, events = bench.session, bench.events
    try:
        session.set_mode(Mode.DEBUG).result(5)
        session.jog(1, JogDirection.PLUS)
        upload(session, Slot.run(9), "big", "G06 T=1 // " + "z" * 30_000 + "\n")
        assert wait_until(lambda: b"WR=T_9" in events.sent())
        # In file mode nothing moves and a `0` would be read as body text: 0x18 (it alone cuts into the
        # body being written; the vendor's file has `_flagSoftRst=1`), then 0x10.
        assert session.emergency_stop() == (EStopPart.SOFT_RESET, EStopPart.IDLE)
        assert wait_until(lambda: b"\x18" in events.sent())
        sent = events.sent()
        assert sent.index(b"\x18") < sent.index(b"WR=T_9") + 30_000  # long before the body's end
        assert wait_until(lambda: b"\x10" in events.sent()[sent.index(b"\x18") :], timeout=10)
    finally:
        session.close()


def test_a_pulled_cable_is_lost_and_the_same_adapter_reconnects(sim) -> None:
    session = sim.session
    port = session.link.port
    port.cable.unplug()
    assert wait_until(lambda: session.state is SessionState.LOST)
    assert session.mode is None
    session.jog(1, JogDirection.PLUS)  # no exception: sends are dropped while lost
    with pytest.raises(JobFailed, match="not back"):
        session.reconnect().result(5)
    assert session.state is SessionState.LOST
    port.cable.replug()
    session.reconnect().result(5)
    assert wait_until(lambda: session.mode is Mode.IDLE)
    assert session.state is SessionState.ONLINE


def test_a_controller_left_in_file_mode_by_a_lost_connection_is_brought_to_idle_on_reconnecting(sim) -> None:
    session, events, controller = sim.session, sim.events, sim.controller
    port = session.link.port
    session.send(b"\x11")  # a transfer begins (file mode) ...
    assert wait_until(lambda: controller.mode is Mode.FILE)
    port.cable.unplug()  # ... and the cable is pulled before it ends: nothing takes the controller out
    assert wait_until(lambda: session.state is SessionState.LOST)
    port.cable.replug()
    start = len(events.sent())
    session.reconnect().result(5)
    # 0x05 goes unanswered in file mode: after two unanswered polls 0x10 goes out, once, and the mode is known
    assert wait_until(lambda: session.mode is Mode.IDLE)
    sent = events.sent()[start:]
    assert sent.count(b"\x10") == 1 and sent.index(b"\x10") > sent.index(b"\x05")
    assert controller.mode is Mode.IDLE and session.state is SessionState.ONLINE


def test_a_link_cut_in_mid_upload_waits_for_the_controller_to_drop_the_body_before_reconnecting(
    tmp_path,
) -> None:
    # The controller's own clock runs (no manual clock): it drops the cut body FILE_TIMEOUT_S after its
    # last byte. A poll sent sooner on the new link would be a body byte, keeping the transfer alive and
    # in the end storing 0x05 bytes (and the stale-mode 0x10) in the slot.
    bench = connected_session(f"sim://?state={tmp_path}&disconnect_after=700")
    session, controller = bench.session, bench.controller
    port = session.link.port
    try:
        with pytest.raises(JobFailed, match="connection was lost during the upload"):
            upload(session, Slot.run(1), "long", "G00 J1=0\n" * 300).result(10)  # 3,000 bytes
        assert 100 < controller.bytes_received < 700
        assert wait_until(lambda: not port.is_open)  # the lost link's reader closes it
        port.cable.replug()
        session.reconnect().result(10)
        assert wait_until(lambda: session.mode is Mode.IDLE, timeout=10)
        assert controller.mode is Mode.IDLE and controller.slot(Slot.run(1)) is None
        assert session.state is SessionState.ONLINE
    finally:
        session.close()


def test_a_job_asking_the_mode_after_the_poller_sent_the_0x10_asks_again(tmp_path) -> None:
    from app.device.jobs import Job

    bench = connected_session(f"sim://?state={tmp_path}&clock=manual&latency=0.01")
    session, controller = bench.session, bench.controller
    try:
        port = session.link.port
        session.send(b"\x11")
        assert wait_until(lambda: controller.mode is Mode.FILE)
        port.cable.unplug()
        assert wait_until(lambda: session.state is SessionState.LOST)
        port.cable.replug()

        def reconnected() -> bool:  # the lost link may still be closing its port
            with contextlib.suppress(JobFailed):
                session.reconnect().result(10)
            return session.state is SessionState.ONLINE

        assert wait_until(reconnected, timeout=15)
        port.cable.set_latency(0.4)  # late answers: the poller's 0x10 goes out before the job's wait ends
        asked: list[Mode | None] = []

        def ask(job: Job) -> None:
            asked.append(session.ask_mode(job))

        session.submit(JobKind.QUERY, ask).result(10)
        assert asked == [Mode.IDLE]
        assert b"\x10" in bench.events.sent()
    finally:
        session.close()


def test_a_controller_that_answers_sends_no_0x10_on_connecting(sim) -> None:
    assert sim.session.mode is Mode.IDLE
    assert b"\x10" not in sim.events.sent()


def test_positions_are_polled_while_jogging(sim) -> None:
    from app.device.events import PositionChanged

    session, events, controller = sim.session, sim.events, sim.controller
    session.set_mode(Mode.DEBUG).result(5)
    session.request_positions()
    assert wait_until(lambda: session.positions.complete)
    start = session.positions.pulses[0]
    session.jog(1, JogDirection.PLUS)
    assert wait_until(lambda: b"J1+\r\n" in events.sent())
    controller.advance(0.5)
    assert wait_until(lambda: (session.positions.pulses[0] or 0) > start)
    assert session.positions.pulses[0] == round(controller.joints_pulses[0])
    assert events.of(PositionChanged)
    # The jog itself keeps positions polled until they have stood still for a second (the clock stands).
    assert wait_until(lambda: not session.polling_positions, timeout=4)
    count = events.sent().count(b"P=J1")
    polls = events.sent().count(b"\x05")
    # The same poller thread asks 0x05 at 20 Hz: six more of them span two position periods (10 Hz).
    assert wait_until(lambda: events.sent().count(b"\x05") >= polls + 6)
    assert events.sent().count(b"P=J1") <= count + 1  # at most one queued as polling ended


def test_connecting_again_while_connected_replaces_the_link(sim, tmp_path) -> None:
    session = sim.session
    first = session.link
    session.connect(f"sim://?state={tmp_path}/other&clock=manual").result(5)
    assert session.link is not first and session.state is SessionState.ONLINE
    assert wait_until(lambda: session.mode is Mode.IDLE)


def test_disconnect_then_the_port_closes(sim) -> None:
    session = sim.session
    port = session.link.port
    session.disconnect()  # closes on a closer thread: the GUI thread never waits on the port
    assert session.state is SessionState.DISCONNECTED and session.link is None
    assert wait_until(lambda: not port.is_open)
