"""SlotRecords: what this PC last wrote or read in each slot, in a JSON file; drift against the controller."""

from __future__ import annotations

import json

from session_harness import connected_session

from app.device import protocol
from app.device.file_transfer import read_back, upload
from app.device.protocol import Slot
from app.device.slot_records import SlotAction, SlotRecords, content_hash, short_hash

BODY = b"G06 T=10\r\nG00 J1=5\r\n"


def test_a_written_slot_is_remembered_across_instances(tmp_path) -> None:
    source = tmp_path / "pick.txt"
    source.write_bytes(b"WR=T_5\r\npick\r\n20\r\n" + BODY)
    records = SlotRecords(tmp_path / "slots.json")
    assert records.all() == {} and records.problem is None
    record = records.note_written(Slot.run(5), "pick", BODY, source)
    assert record.size == len(BODY) and record.sha256 == content_hash(BODY)
    assert record.action is SlotAction.WRITTEN
    assert record.source_path == str(source) and record.source_sha256 == content_hash(source.read_bytes())
    assert "T" in record.when and record.when[:4].isdigit()  # ISO 8601
    again = SlotRecords(tmp_path / "slots.json")
    assert again.get(Slot.run(5)) == record
    assert list(again.all()) == [Slot.run(5)]
    stored = json.loads((tmp_path / "slots.json").read_text(encoding="utf-8"))
    assert stored["slots"][0]["slot"] == "T_5" and stored["slots"][0]["action"] == "written"


def test_a_read_keeps_the_name_only_where_the_content_is_the_same(tmp_path) -> None:
    records = SlotRecords(tmp_path / "slots.json")
    records.note_written(Slot.homing(), "home", BODY)
    same = records.note_read(Slot.homing(), BODY)
    assert same.action is SlotAction.READ and same.name == "home"
    other = records.note_read(Slot.homing(), b"G06 T=1\r\n")
    assert other.name is None and other.sha256 == content_hash(b"G06 T=1\r\n")


def test_drift_is_a_difference_from_what_this_pc_last_wrote_or_read(tmp_path) -> None:
    records = SlotRecords(tmp_path / "slots.json")
    assert not records.drift(Slot.run(1), BODY)  # nothing known: no drift
    records.note_written(Slot.run(1), "a", BODY)
    assert not records.drift(Slot.run(1), BODY)
    assert records.drift(Slot.run(1), BODY + b"G06 T=1\r\n")
    assert records.drift(Slot.run(1), b"")  # emptied behind our back


def test_a_corrupt_file_is_set_aside_and_reported(tmp_path) -> None:
    path = tmp_path / "slots.json"
    path.write_text('{"format": 1, "slots": [{"slot": "T_99x"', encoding="utf-8")
    records = SlotRecords(path)
    assert records.problem is not None and "set aside" in records.problem.en
    assert records.all() == {}
    aside = [p for p in tmp_path.iterdir() if p.name.startswith("slots.json.corrupt-")]
    assert len(aside) == 1 and aside[0].read_text(encoding="utf-8").startswith('{"format": 1')
    records.note_read(Slot.run(2), BODY)  # goes on with new records
    assert SlotRecords(path).get(Slot.run(2)) is not None and SlotRecords(path).problem is None


def test_a_record_of_wrong_shape_is_corrupt_too(tmp_path) -> None:
    path = tmp_path / "slots.json"
    path.write_text(json.dumps({"format": 1, "slots": [{"slot": "T_1", "size": -1}]}), encoding="utf-8")
    assert SlotRecords(path).problem is not None


def test_short_hash_is_the_hash_s_head() -> None:
    full = content_hash(b"x")
    assert len(full) == 64 and short_hash(full) == full[:12]


def test_a_slot_changed_behind_our_back_is_reported_drifted(tmp_path) -> None:
    records = SlotRecords(tmp_path / "slots.json")
    url = f"sim://?state={tmp_path / 'sim'}&clock=manual"
    ours = connected_session(url)
    try:
        upload(ours.session, Slot.run(9), "ours", BODY).result(10)
        records.note_written(Slot.run(9), "ours", BODY)
        assert not records.drift(Slot.run(9), read_back(ours.session, Slot.run(9), 4096).result(10))
    finally:
        ours.session.close()
    # Another PC (a second session on the same controller) uploads something else there.
    theirs = connected_session(url)
    try:
        upload(theirs.session, Slot.run(9), "theirs", "G06 T=99\n").result(10)
    finally:
        theirs.session.close()
    again = connected_session(url)
    try:
        now = read_back(again.session, Slot.run(9), 4096).result(10)
    finally:
        again.session.close()
    assert now == protocol.upload_body("G06 T=99\n")
    assert records.drift(Slot.run(9), now)
