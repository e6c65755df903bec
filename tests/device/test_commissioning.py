"""Commissioning a parameter file to the simulated controller through sim://: backup, diff, upload, verify,
what the controller holds after each kind of failure, and restoring the previous file."""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path

import pytest
from cable_faults import FlipFirst
from session_harness import SimSession, connected_session, wait_until
from sim_state import parameter_file, sim_state, sim_url

from app.device.backup import MANIFEST, load_backup
from app.device.commissioning import (
    CommissionFailed,
    CommissionRefused,
    ControllerFileState,
    Prepared,
    commission,
    parameter_backup_folder,
    prepare_commissioning,
    restore_previous,
)
from app.device.controller_parameters import read_parameters
from app.device.events import MessageReceived
from app.device.jobs import JobFailed
from app.device.messages import Alarm, Mode
from app.device.protocol import JogDirection, Slot
from app.robot.params.document import ParamDocument
from app.robot.params.risk import RiskKind

FIRMWARE = "ROBOTANNO 180521"
# Soft limits enforced, J2's positive limit narrowed (90 -> 45, safe), its negative one widened (risky).
NEW = {"_sIRQ": 0, "_sLp1": 45, "_sLn1": -120}


@pytest.fixture
def sim(tmp_path) -> Iterator[SimSession]:
    bench = connected_session(
        sim_url(sim_state(tmp_path / "sim", parameter_file({}).body_bytes()), "clock=manual")
    )
    yield bench
    bench.session.close()


def _ini(sim: SimSession) -> bytes:
    return sim.controller.slot(Slot.parameters()).body


def _prepare(sim: SimSession, tmp_path: Path, new: ParamDocument) -> Prepared:
    return prepare_commissioning(sim.session, new, parameter_backup_folder(tmp_path), FIRMWARE).result(10)


def test_prepare_backs_up_the_controller_s_file_and_lists_the_risky_change_first(sim, tmp_path) -> None:
    before = _ini(sim)
    prepared = _prepare(sim, tmp_path, parameter_file(NEW))
    folder = prepared.backup.folder
    assert folder.parent == tmp_path / "parameter-backups" and folder.name.startswith("backup-")
    assert (folder / "Parameter.ini").read_bytes() == before and len(before) > 1000
    manifest = json.loads((folder / MANIFEST).read_text(encoding="utf-8"))
    assert manifest["firmware"] == FIRMWARE
    assert [e["slot"] for e in manifest["entries"]] == ["INI"]
    assert load_backup(folder).bodies == {Slot.parameters(): before}
    assert prepared.current.body_bytes() == before
    rows = [(c.key, c.old, c.new, risk.kind if risk else None) for c, risk in prepared.changes]
    assert rows == [
        ("_sLn1", "-90", "-120", RiskKind.LIMIT_WIDENED),
        ("_sIRQ", "1", "0", None),  # a protection turned on is no risk
        ("_sLp1", "90", "45", None),
    ]
    assert wait_until(lambda: sim.session.mode is Mode.IDLE and sim.controller.mode is Mode.IDLE)


def test_commission_uploads_verifies_and_the_controller_enforces_the_new_limit(sim, tmp_path) -> None:
    session, controller = sim.session, sim.controller
    new = parameter_file(NEW)
    prepared = _prepare(sim, tmp_path, new)
    done = commission(session, new, prepared.backup.bodies[Slot.parameters()]).result(10)
    sent = sim.events.sent()
    header = b"WR=INI\r\nParameter.ini\r\n%d\r\n" % len(new.body_bytes())
    assert header + new.body_bytes() in sent  # the length computed, the name line the vendor's
    assert sent.count(b"WR=P,") == 2 + 1  # prepare's two reads, then the verifying read-back
    assert _ini(sim) == new.body_bytes() == done.document.body_bytes()
    assert done.parameters.limit(2).positive == 45 and done.parameters.soft_limits_enforced
    assert wait_until(lambda: session.mode is Mode.IDLE)
    # A jog past the new limit stops on it: the controller enforces the file just stored.
    session.set_mode(Mode.DEBUG).result(5)
    session.jog(2, JogDirection.PLUS)
    assert wait_until(lambda: b"J2+\r\n" in sim.events.sent())
    for _ in range(40):
        controller.advance(0.5)
    assert controller.joints_deg[1] == pytest.approx(45.0, abs=0.5) and controller.joints_deg[1] <= 45.0
    alarms = lambda: [e.message for e in sim.events.of(MessageReceived) if isinstance(e.message, Alarm)]  # noqa: E731
    assert wait_until(lambda: any(a.joint == 2 and a.side == 1 for a in alarms()))


def test_without_the_new_file_the_same_jog_passes_45_degrees(sim) -> None:
    # The other side of the test above: the vendor's file does not enforce soft limits (_sIRQ=1).
    session, controller = sim.session, sim.controller
    session.set_mode(Mode.DEBUG).result(5)
    session.jog(2, JogDirection.PLUS)
    assert wait_until(lambda: b"J2+\r\n" in sim.events.sent())
    for _ in range(40):
        controller.advance(0.5)
    assert controller.joints_deg[1] > 60


def test_commission_returns_to_debug_mode_where_it_found_it(sim) -> None:
    session = sim.session
    session.set_mode(Mode.DEBUG).result(5)
    commission(session, parameter_file({"_vp": 20})).result(10)
    assert wait_until(lambda: session.mode is Mode.DEBUG and sim.controller.mode is Mode.DEBUG)
    assert sim.controller.parameters.vp == 20


def test_a_byte_changed_on_read_back_fails_and_says_the_controller_holds_the_new_file(sim, tmp_path) -> None:
    new = parameter_file(NEW)
    prepared = _prepare(sim, tmp_path, new)
    flip = FlipFirst(ord("_"))  # the first `_` the controller sends: in the read-back of the body
    sim.session.link.port.cable._dice_in = flip
    with pytest.raises(CommissionFailed) as failure:
        commission(sim.session, new, prepared.backup.bodies[Slot.parameters()]).result(10)
    error = failure.value
    assert flip.done and error.state is ControllerFileState.NEW
    n = len(new.body_bytes())
    assert f"verification failed: INI holds {n} bytes that differ from the {n} sent" in str(error)
    assert "holds the new parameter file all the same" in str(error)
    assert error.held == new.body_bytes() == _ini(sim)
    assert "仍然保存了新的参数文件" in error.text.zh
    assert wait_until(lambda: sim.session.mode is Mode.IDLE and sim.controller.mode is Mode.IDLE)


def test_a_byte_changed_on_the_way_there_fails_and_says_the_controller_holds_another_file(
    sim, tmp_path
) -> None:
    new = parameter_file(NEW)
    previous = _prepare(sim, tmp_path, new).backup.bodies[Slot.parameters()]
    sim.session.link.port.cable._dice_out = FlipFirst(ord("_"))  # only the body holds a `_`
    with pytest.raises(CommissionFailed) as failure:
        commission(sim.session, new, previous).result(10)
    error = failure.value
    stored = _ini(sim)
    assert stored not in (new.body_bytes(), previous) and stored.startswith(b"////DH")
    assert error.state is ControllerFileState.OTHER and error.held == stored
    assert "neither its previous one nor the new one" in str(error)


def test_a_pulled_cable_in_mid_upload_leaves_the_previous_file_and_says_it_is_not_known(tmp_path) -> None:
    state = sim_state(tmp_path / "sim", parameter_file({}).body_bytes())
    previous = parameter_file({}).body_bytes()
    # 700 bytes both ways (polls included): the header and part of the 1,546-byte body reach the controller.
    bench = connected_session(sim_url(state, "clock=manual", "disconnect_after=700"))
    try:
        with pytest.raises(CommissionFailed) as failure:
            commission(bench.session, parameter_file(NEW), previous).result(10)
        error = failure.value
        assert error.state is ControllerFileState.UNKNOWN and error.held is None
        assert "the connection was lost during the upload to INI" in str(error)
        assert "check the controller's parameter file once the connection is back" in str(error)
        assert 100 < bench.controller.bytes_received < 700
        assert _ini(bench) == previous
    finally:
        bench.session.close()
    again = connected_session(sim_url(state, "clock=manual"))
    try:  # the controller's flash, read by a new connection: still the previous file
        assert read_parameters(again.session).result(10).document.body_bytes() == previous
    finally:
        again.session.close()


def test_restore_previous_puts_the_backed_up_bytes_back(sim, tmp_path) -> None:
    new = parameter_file(NEW)
    prepared = _prepare(sim, tmp_path, new)
    before = prepared.backup.bodies[Slot.parameters()]
    commission(sim.session, new, before).result(10)
    assert _ini(sim) == new.body_bytes()
    loaded = load_backup(prepared.backup.folder)  # as the window would, from the folder
    done = restore_previous(sim.session, loaded, new.body_bytes()).result(10)
    assert _ini(sim) == before == done.document.body_bytes()
    assert done.parameters.limit(2).positive == 90 and sim.controller.parameters.limit(2).positive == 90
    assert sim.events.sent().count(b"WR=INI\r\n") == 2


def test_a_file_with_an_r_error_is_refused_before_anything_is_sent(sim, tmp_path) -> None:
    bad = parameter_file({"_sLp1": -200})  # positive limit below the negative one
    mark = len(sim.events.sent())
    with pytest.raises(CommissionRefused) as refused:
        prepare_commissioning(sim.session, bad, parameter_backup_folder(tmp_path), FIRMWARE)
    assert refused.value.findings and all(f.is_error for f in refused.value.findings)
    assert "error(s)" in str(refused.value) and "not sent" in str(refused.value)
    assert "未发送" in refused.value.text.zh
    with pytest.raises(CommissionRefused):
        commission(sim.session, bad)
    # A job run afterwards has its bytes on the wire: none of the refused ones came before it.
    read_parameters(sim.session).result(10)
    after = sim.events.sent()[mark:]
    assert set(after[: after.index(b"\x11")]) <= {0x05}  # polls only
    assert b"WR=INI" not in sim.events.sent() and not parameter_backup_folder(tmp_path).exists()


def test_commission_in_run_mode_is_refused_and_the_file_untouched(sim) -> None:
    previous = _ini(sim)
    sim.session.set_mode(Mode.RUN).result(5)
    with pytest.raises(JobFailed, match="run mode"):
        prepare_commissioning(sim.session, parameter_file(NEW), Path("unused"), None).result(10)
    with pytest.raises(CommissionFailed) as failure:
        commission(sim.session, parameter_file(NEW), previous).result(10)
    assert failure.value.state is ControllerFileState.PREVIOUS
    assert "still holds its previous parameter file (nothing was sent)" in str(failure.value)
    assert b"WR=" not in sim.events.sent() and sim.controller.mode is Mode.RUN


def test_prepare_in_debug_mode_reads_the_file_and_returns_to_debug(sim, tmp_path) -> None:
    # The jog pad leaves the controller in debug mode; the upload goes from there too.
    session = sim.session
    session.set_mode(Mode.DEBUG).result(5)
    prepared = _prepare(sim, tmp_path, parameter_file(NEW))
    assert prepared.backup.bodies[Slot.parameters()] == _ini(sim) and prepared.changes
    assert wait_until(lambda: session.mode is Mode.DEBUG and sim.controller.mode is Mode.DEBUG)


def test_an_ok_for_a_file_not_stored_is_found_where_the_old_file_begins_with_the_new(
    tmp_path, monkeypatch
) -> None:
    # The new file is the old one without its last line (a comment or an unknown key dropped): a read-back
    # of only the new file's length would find the old file's first bytes, the same.
    new = parameter_file(NEW)
    previous = new.body_bytes() + b"_spare=1; //not listed\r\n"
    bench = connected_session(sim_url(sim_state(tmp_path / "sim", previous), "clock=manual"))
    try:
        flash = bench.controller._files._flash
        monkeypatch.setattr(flash, "write_file", lambda slot, name, body: None)  # OK, but flash kept
        with pytest.raises(CommissionFailed) as failure:
            commission(bench.session, new, previous).result(10)
        error = failure.value
        assert "verification failed: INI holds more than the" in str(error)
        assert error.state is ControllerFileState.PREVIOUS
        assert error.held == previous == _ini(bench)
    finally:
        bench.session.close()
