"""Backups of the simulated controller and restoring from them, through sim:// as the application does."""

from __future__ import annotations

import json
import shutil
from dataclasses import dataclass
from pathlib import Path

import pytest
from cable_faults import FlipFirst
from session_harness import connected_session, wait_until

from app.device import conventions, protocol
from app.device.backup import (
    MANIFEST,
    Backup,
    BackupError,
    RestoreFailed,
    backup,
    load_backup,
    restore,
    restore_plan,
)
from app.device.events import JobKind, JobProgress
from app.device.file_transfer import read_slots, upload
from app.device.messages import Mode
from app.device.protocol import Slot
from app.device.slot_records import SlotRecords, content_hash

PROGRAMS = {
    Slot.run(1): ("first", "G06 T=1\nG00 J1=10\n"),
    Slot.run(5): ("fifth", "G06 T=5 // zzz\nG00 J2=-5\n"),
    Slot.homing(): ("home", "G06 T=2\n"),
}


@dataclass
class Made:
    state: Path  # the simulator's state folder at the time of the backup
    backup: Backup
    records: SlotRecords
    progress: list[JobProgress]
    ini: bytes  # the controller's parameter file as it stores it


@pytest.fixture(scope="module")
def made(tmp_path_factory) -> Made:
    """One backup at the line rate: INI, oq and 121 run slots, 119 of them empty, each found so quickly."""
    root = tmp_path_factory.mktemp("backup")
    state = root / "sim"
    records = SlotRecords(root / "slots.json")
    bench = connected_session(f"sim://?state={state}&clock=manual&line_rate=1")
    session = bench.session
    try:
        for slot, (name, text) in PROGRAMS.items():
            upload(session, slot, name, text).result(10)
            records.note_written(slot, name, protocol.upload_body(text))
        session.set_mode(Mode.DEBUG).result(5)
        job = backup(session, root / "backups", "ROBOTANNO 180521", records)
        made = job.result(120)
        assert wait_until(lambda: session.mode is Mode.DEBUG)  # the mode it found
        progress = [e for e in bench.events.of(JobProgress) if e.job_id == job.id]
        ini = bench.controller.slot(Slot.parameters()).body
    finally:
        session.close()
    return Made(state, made, records, progress, ini)


def _copy_state(made: Made, tmp_path: Path) -> Path:
    state = tmp_path / "sim"
    shutil.copytree(made.state, state)
    return state


def test_a_backup_holds_every_non_empty_slot_with_its_manifest(made) -> None:
    done = made.backup
    assert done.folder.name.startswith("backup-") and len(done.folder.name) == len("backup-YYYYmmdd-HHMMSS")
    assert {e.slot for e in done.stored} == {Slot.parameters(), *PROGRAMS}
    assert len(done.entries) == 123 and sum(e.empty for e in done.entries) == 119  # empty ones noted
    for slot, (name, text) in PROGRAMS.items():
        entry = done.entry(slot)
        body = protocol.upload_body(text)
        assert entry is not None and entry.name == name and entry.length == len(body)
        assert entry.sha256 == content_hash(body) and (done.folder / entry.file).read_bytes() == body
    manifest = json.loads((done.folder / MANIFEST).read_text(encoding="utf-8"))
    assert manifest["firmware"] == "ROBOTANNO 180521" and manifest["app_version"]
    assert manifest["created"][:4].isdigit() and manifest["encoding"] == "gbk"
    assert {"slot": "T_7", "name": None, "length": 0, "file": None, "empty": True}.items() <= next(
        e for e in manifest["entries"] if e["slot"] == "T_7"
    ).items()
    # Read back just as the parameter reader does (twice, compared): the controller's own file.
    assert (done.folder / "Parameter.ini").read_bytes() == made.ini and len(made.ini) > 1000


def test_backup_progress_counts_slots_and_names_each(made) -> None:
    assert made.progress and all(e.kind is JobKind.BACKUP and e.total == 123 for e in made.progress)
    named = [e.detail for e in made.progress if e.detail]
    assert named[:3] == ["INI", "oq", "T_0"] and named[-1] == "T_120"
    assert made.progress[-1].done == 123


def test_a_backup_of_mostly_empty_slots_takes_seconds_not_minutes(made) -> None:
    # 119 empty slots at READ_EMPTY_QUIET_S each, plus the bodies at the line rate; without the short quiet
    # time each empty slot would wait FILE_TIMEOUT_S (2 s): four minutes.
    seconds = made.backup.seconds
    assert seconds is not None
    print(f"backup of 123 slots (119 empty) at the line rate: {seconds:.1f} s")
    assert seconds < 121 * conventions.READ_EMPTY_QUIET_S + 15


def test_backup_then_restore_round_trip_writes_only_the_ticked(made, tmp_path) -> None:
    state = _copy_state(made, tmp_path)
    bench = connected_session(f"sim://?state={state}&clock=manual")
    session, controller = bench.session, bench.controller
    records = SlotRecords(tmp_path / "slots.json")
    try:
        upload(session, Slot.run(1), "changed", "G06 T=100\n").result(10)
        upload(session, Slot.run(5), "changed", "G06 T=500\n").result(10)
        loaded = load_backup(made.backup.folder)
        wanted = [e.slot for e in loaded.stored]
        current = read_slots(session, wanted, conventions.SLOT_READ_MAX_BYTES).result(60)
        plan = {item.slot: item for item in restore_plan(loaded, current, session.encoding)}
        assert {s for s, item in plan.items() if item.changed} == {Slot.run(1), Slot.run(5)}
        assert "-G06 T=100" in plan[Slot.run(1)].diff and "+G06 T=1" in plan[Slot.run(1)].diff
        assert plan[Slot.homing()].diff == "" and not plan[Slot.homing()].changed
        result = restore(session, loaded, [Slot.run(1)], records).result(30)
        assert result.written == (Slot.run(1),)
        assert controller.slot(Slot.run(1)).body == protocol.upload_body(PROGRAMS[Slot.run(1)][1])
        assert controller.slot(Slot.run(1)).name == b"first"  # the name this PC knew
        assert controller.slot(Slot.run(5)).body == protocol.upload_body("G06 T=500\n")  # not ticked
        assert not records.drift(Slot.run(1), controller.slot(Slot.run(1)).body)
        assert wait_until(lambda: session.mode is Mode.IDLE and controller.mode is Mode.IDLE)
    finally:
        session.close()


def test_a_byte_changed_on_read_back_stops_the_restore_naming_the_slot(made, tmp_path) -> None:
    state = _copy_state(made, tmp_path)
    bench = connected_session(f"sim://?state={state}&clock=manual")
    session, controller = bench.session, bench.controller
    try:
        upload(session, Slot.run(1), "changed", "G06 T=100\n").result(10)
        upload(session, Slot.run(5), "changed", "G06 T=500\n").result(10)
        # The controller-to-PC direction only (FaultPlan's corrupt= strikes both ways, and an upload changed
        # on its way would be a different test): one `z`, which only T_5's backup body holds, arrives changed.
        session.link.port.cable._dice_in = FlipFirst(ord("z"))
        loaded = load_backup(made.backup.folder)
        job = restore(session, loaded, [Slot.run(1), Slot.run(5), Slot.homing()])
        with pytest.raises(RestoreFailed) as failure:
            job.result(30)
        error = failure.value
        assert error.slot == Slot.run(5) and error.written == (Slot.run(1),)
        assert error.not_written == (Slot.homing(),)
        assert "restore stopped at T_5: verification failed" in str(error)
        assert "Written and verified: T_1; not written: oq" in str(error)
        assert controller.slot(Slot.run(1)).body == protocol.upload_body(PROGRAMS[Slot.run(1)][1])
    finally:
        session.close()


def test_a_changed_or_missing_file_is_named(made, tmp_path) -> None:
    folder = tmp_path / "copy"
    shutil.copytree(made.backup.folder, folder)
    assert load_backup(folder).bodies == made.backup.bodies
    target = folder / "T_5.txt"
    target.write_bytes(target.read_bytes().replace(b"T=5", b"T=6"))
    with pytest.raises(BackupError, match=r"T_5\.txt \(T_5\) was changed since the backup"):
        load_backup(folder)
    target.unlink()
    with pytest.raises(BackupError, match=r"T_5\.txt \(T_5\) is missing from the backup"):
        load_backup(folder)
    (folder / MANIFEST).write_text("{", encoding="utf-8")
    with pytest.raises(BackupError, match=r"manifest\.json cannot be read"):
        load_backup(folder)
    (folder / MANIFEST).unlink()
    with pytest.raises(BackupError, match="is not a backup folder"):
        load_backup(folder)


def test_a_manifest_that_points_outside_its_folder_is_refused(made, tmp_path) -> None:
    folder = tmp_path / "copy"
    shutil.copytree(made.backup.folder, folder)
    data = json.loads((folder / MANIFEST).read_text(encoding="utf-8"))
    next(e for e in data["entries"] if e["slot"] == "T_5")["file"] = "../T_5.txt"
    (folder / MANIFEST).write_text(json.dumps(data), encoding="utf-8")
    with pytest.raises(BackupError, match="not a valid backup manifest: bad file name"):
        load_backup(folder)


def test_restore_refuses_a_slot_the_backup_does_not_hold(made, tmp_path) -> None:
    bench = connected_session(f"sim://?state={tmp_path}&clock=manual")
    try:
        with pytest.raises(ValueError, match="holds nothing for T_7"):
            restore(bench.session, made.backup, [Slot.run(7)])
    finally:
        bench.session.close()
