"""Saving: atomic, the previous file kept as NAME.bak, the header length fixed, never a half-written file."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from app.robot.params import ParamDocument, validate


def test_save_writes_the_change_and_keeps_the_previous_file_as_bak(tmp_path: Path, vendor_bytes: bytes):
    path = tmp_path / "Parameter.ini"
    path.write_bytes(vendor_bytes)
    doc = ParamDocument.load(path)
    doc.set("_vp", 20)
    doc.save(path)
    assert (tmp_path / "Parameter.ini.bak").read_bytes() == vendor_bytes
    assert path.read_bytes() == vendor_bytes.replace(b"_vp=10;", b"_vp=20;")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["Parameter.ini", "Parameter.ini.bak"]
    assert ParamDocument.load(path).get("_vp") == "20"
    assert not doc.is_modified and doc.original_bytes == path.read_bytes()


def test_save_to_a_new_file_makes_no_bak(tmp_path: Path, vendor_bytes: bytes) -> None:
    ParamDocument.from_bytes(vendor_bytes).save(tmp_path / "copy.ini")
    assert (tmp_path / "copy.ini").read_bytes() == vendor_bytes
    assert [p.name for p in tmp_path.iterdir()] == ["copy.ini"]


def test_stale_length_on_disk_is_reported_then_fixed_by_saving(tmp_path: Path, vendor_bytes: bytes) -> None:
    path = tmp_path / "Parameter.ini"
    path.write_bytes(vendor_bytes.replace(b"\r\n1546 //", b"\r\n510 //", 1))
    doc = ParamDocument.load(path)
    assert [f.code for f in validate(doc)] == ["R013"]
    doc.save(path)
    assert path.read_bytes() == vendor_bytes
    assert doc.header is not None and doc.header.stated_length == 1546
    assert validate(doc) == [] and validate(ParamDocument.load(path)) == []


def test_a_failed_replace_leaves_the_file_untouched_and_no_temporary(
    tmp_path: Path, vendor_bytes: bytes, monkeypatch: pytest.MonkeyPatch
) -> None:
    path = tmp_path / "Parameter.ini"
    path.write_bytes(vendor_bytes)
    doc = ParamDocument.load(path)
    doc.set("_vp", 20)
    real_replace = os.replace

    def failing_replace(src: str, dst: str | os.PathLike[str]) -> None:
        if Path(dst) == path:
            raise PermissionError(13, "Access is denied")  # as Windows says while another program holds it
        real_replace(src, dst)

    monkeypatch.setattr(os, "replace", failing_replace)
    with pytest.raises(PermissionError):
        doc.save(path)
    assert path.read_bytes() == vendor_bytes
    assert sorted(p.name for p in tmp_path.iterdir()) == ["Parameter.ini", "Parameter.ini.bak"]
    assert doc.is_modified  # still holds the unsaved change


@pytest.mark.skipif(os.name != "posix", reason="file modes are POSIX")
def test_save_keeps_the_file_permissions(tmp_path: Path, vendor_bytes: bytes) -> None:
    path = tmp_path / "Parameter.ini"
    path.write_bytes(vendor_bytes)
    path.chmod(0o640)
    ParamDocument.load(path).save(path)
    assert path.stat().st_mode & 0o777 == 0o640


def test_load_of_a_missing_file_raises_os_error(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError):
        ParamDocument.load(tmp_path / "none.ini")
