"""Saving: atomic, the previous file kept as NAME.bak, the header length fixed, never a half-written file."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest

from app.robot.params import ParamDocument, validate
from app.robot.params import cli as params_cli
from app.robot.params.atomic_file import ReadOnlyFile, write_atomic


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


def _read_only(path: Path) -> None:
    # What Windows's read-only attribute reads as through os.stat: no write bit for anyone.
    path.chmod(stat.S_IMODE(path.stat().st_mode) & ~0o222)


def test_saving_over_a_read_only_file_is_refused_before_anything_is_written(
    tmp_path: Path, vendor_bytes: bytes
) -> None:
    path = tmp_path / "Parameter.ini"
    path.write_bytes(vendor_bytes)
    _read_only(path)
    doc = ParamDocument.load(path)
    doc.set("_vp", 20)
    with pytest.raises(ReadOnlyFile) as raised:
        doc.save(path)
    assert isinstance(raised.value, PermissionError) and raised.value.filename == str(path)
    assert path.read_bytes() == vendor_bytes
    assert [p.name for p in tmp_path.iterdir()] == ["Parameter.ini"]  # no .bak, no temporary
    assert doc.is_modified


def test_a_read_only_backup_is_refused_before_the_file_is_touched(
    tmp_path: Path, vendor_bytes: bytes
) -> None:
    path = tmp_path / "Parameter.ini"
    path.write_bytes(vendor_bytes)
    backup = tmp_path / "Parameter.ini.bak"
    backup.write_bytes(b"older")
    _read_only(backup)
    with pytest.raises(ReadOnlyFile):
        write_atomic(path, b"new")
    assert path.read_bytes() == vendor_bytes and backup.read_bytes() == b"older"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["Parameter.ini", "Parameter.ini.bak"]


def test_params_set_on_a_read_only_file_says_so_and_exits_2(
    tmp_path: Path, vendor_bytes: bytes, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "Parameter.ini"
    path.write_bytes(vendor_bytes)
    _read_only(path)
    assert params_cli.main(["set", str(path), "_vp=20", "--lang", "en"]) == 2
    assert (
        capsys.readouterr().err
        == f"{path}: the file is read-only; nothing was written (save with -o to another file)\n"
    )
    assert path.read_bytes() == vendor_bytes
    assert params_cli.main(["set", str(path), "_vp=20", "--lang", "zh"]) == 2
    assert "文件为只读" in capsys.readouterr().err


@pytest.mark.skipif(not Path("/proc/self/fd").is_dir(), reason="counts descriptors in /proc")
def test_a_chmod_that_raises_leaks_no_descriptor_and_leaves_no_temporary(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    path = tmp_path / "state.json"
    path.write_bytes(b"old")
    calls: list[str] = []

    def failing_chmod(name: str | os.PathLike[str], mode: int, **kwargs: object) -> None:
        calls.append(str(name))
        raise PermissionError(1, "Operation not permitted")

    monkeypatch.setattr(os, "chmod", failing_chmod)
    before = len(os.listdir("/proc/self/fd"))
    for _ in range(20):
        with pytest.raises(PermissionError):
            write_atomic(path, b"new", keep_backup=False)
    assert len(os.listdir("/proc/self/fd")) == before
    assert len(calls) == 20  # the chmod did run, and raised
    assert path.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["state.json"]


@pytest.mark.skipif(os.name != "posix", reason="file modes are POSIX")
def test_the_new_file_is_writable_by_its_owner(tmp_path: Path) -> None:
    path = tmp_path / "slot.ini"
    path.write_bytes(b"old")
    path.chmod(0o604)
    write_atomic(path, b"new", keep_backup=False)
    assert path.stat().st_mode & 0o777 == 0o604 and path.read_bytes() == b"new"
