"""`python -m app params check|set|diff`: output format and exit status, as a shell user sees them."""

from __future__ import annotations

import argparse
import json
import re
from pathlib import Path

import pytest

from app.robot.params import cli

LINE_RE = re.compile(r"^(?P<file>.+):(?P<line>\d+):(?P<col>\d+): (?:error|warning) R\d{3} .+$")


@pytest.fixture(autouse=True)
def english(monkeypatch: pytest.MonkeyPatch) -> None:
    for name in ("LC_ALL", "LC_MESSAGES"):  # they come before LANG
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv("LANG", "C.UTF-8")


@pytest.fixture
def vendor_file(tmp_path: Path, vendor_bytes: bytes) -> Path:
    path = tmp_path / "Parameter.ini"
    path.write_bytes(vendor_bytes)
    return path


@pytest.fixture
def broken_file(tmp_path: Path, vendor_bytes: bytes) -> Path:
    path = tmp_path / "broken.ini"
    path.write_bytes(vendor_bytes.replace(b"_dir2=1;", b"_dir2=3;").replace(b"_sLp5=359 ", b"_sLp5=400 "))
    return path


# --- check ---------------------------------------------------------------------------------------
def test_check_of_the_vendor_file_is_silent_and_succeeds(vendor_file: Path, capsys) -> None:
    assert cli.main(["check", str(vendor_file)]) == 0
    assert capsys.readouterr().out == ""


def test_check_prints_one_finding_a_line_and_fails_on_an_error(broken_file: Path, capsys) -> None:
    assert cli.main(["check", str(broken_file)]) == 1
    lines = capsys.readouterr().out.splitlines()
    assert [LINE_RE.match(line) is not None for line in lines] == [True, True]
    assert lines[0] == f"{broken_file}:14:7: error R004 _dir2=3: motor direction must be -1 or 1"
    assert lines[1].startswith(f"{broken_file}:60:7: warning R006 _sLp5=400")


def test_check_with_only_warnings_succeeds(tmp_path: Path, vendor_bytes: bytes, capsys) -> None:
    path = tmp_path / "stale.ini"
    path.write_bytes(vendor_bytes.replace(b"\r\n1546 //", b"\r\n510 //", 1))
    assert cli.main(["check", str(path)]) == 0
    assert capsys.readouterr().out.startswith(f"{path}:3:1: warning R013 ")


def test_check_json(broken_file: Path, capsys) -> None:
    assert cli.main(["check", str(broken_file), "--json"]) == 1
    rows = json.loads(capsys.readouterr().out)
    assert rows[0] == {
        "file": str(broken_file), "line": 14, "col": 7, "severity": "error", "code": "R004",
        "message": "_dir2=3: motor direction must be -1 or 1",
    }  # fmt: skip
    assert [r["code"] for r in rows] == ["R004", "R006"]


def test_check_speaks_chinese_by_option_or_by_lang(broken_file: Path, capsys, monkeypatch) -> None:
    cli.main(["check", str(broken_file), "--lang", "zh"])
    assert "电机方向只能是 -1 或 1" in capsys.readouterr().out
    monkeypatch.setenv("LANG", "zh_CN.UTF-8")
    cli.main(["check", str(broken_file)])
    assert "电机方向只能是 -1 或 1" in capsys.readouterr().out
    cli.main(["check", str(broken_file), "--lang", "en"])
    assert "motor direction" in capsys.readouterr().out


def test_check_of_an_unreadable_file_exits_2_with_a_message(tmp_path: Path, capsys) -> None:
    missing = tmp_path / "missing.ini"
    assert cli.main(["check", str(missing)]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert str(missing) in captured.err and "cannot read" in captured.err
    assert cli.main(["check", str(tmp_path)]) == 2  # a folder


def test_check_with_a_chosen_encoding(tmp_path: Path, vendor_bytes: bytes, capsys) -> None:
    path = tmp_path / "p.ini"
    path.write_bytes(vendor_bytes)
    assert cli.main(["check", str(path), "--encoding", "gbk"]) == 0


# --- set -----------------------------------------------------------------------------------------
def test_set_changes_values_in_place_and_keeps_a_bak(vendor_file: Path, vendor_bytes: bytes, capsys) -> None:
    assert cli.main(["set", str(vendor_file), "_vp=20", "_sLp1=95"]) == 0
    assert capsys.readouterr().out.splitlines() == ["_vp: 10 -> 20", "_sLp1: 90 -> 95"]
    expected = vendor_bytes.replace(b"_vp=10;", b"_vp=20;").replace(b"_sLp1=90 ", b"_sLp1=95 ")
    assert vendor_file.read_bytes() == expected
    assert vendor_file.with_name("Parameter.ini.bak").read_bytes() == vendor_bytes


def test_set_recomputes_the_header_length(vendor_file: Path) -> None:
    assert cli.main(["set", str(vendor_file), "_vpp=1000000.0"]) == 0
    lines = vendor_file.read_bytes().split(b"\r\n")
    assert int(lines[2].split(b" ")[0]) == len(b"\r\n".join(lines[3:])) == 1547


def test_set_refuses_a_result_with_an_error(vendor_file: Path, vendor_bytes: bytes, capsys) -> None:
    assert cli.main(["set", str(vendor_file), "_vp=20", "_sLn0=200"]) == 1
    captured = capsys.readouterr()
    assert captured.out.splitlines() == [
        f"{vendor_file}:51:7: error R006 _sLn0=200 is not below _sLp0=175: "
        "the negative soft limit of joint 1 must be below the positive one"
    ]
    assert "not saved" in captured.err
    assert vendor_file.read_bytes() == vendor_bytes
    assert not vendor_file.with_name("Parameter.ini.bak").exists()


def test_set_to_another_file(vendor_file: Path, vendor_bytes: bytes, tmp_path: Path) -> None:
    out = tmp_path / "out.ini"
    assert cli.main(["set", str(vendor_file), "_vp=30", "-o", str(out)]) == 0
    assert vendor_file.read_bytes() == vendor_bytes
    assert out.read_bytes() == vendor_bytes.replace(b"_vp=10;", b"_vp=30;")


def test_set_of_an_absent_key_fails_unless_added(vendor_file: Path, vendor_bytes: bytes, capsys) -> None:
    assert cli.main(["set", str(vendor_file), "_mine=5"]) == 1
    assert "_mine" in capsys.readouterr().err
    assert vendor_file.read_bytes() == vendor_bytes
    assert cli.main(["set", str(vendor_file), "_mine=5", "--add"]) == 0
    assert vendor_file.read_bytes().endswith(b"_sLn5=-359 //\xb5\xda 6 \xd6\xe1....\r\n_mine=5;\r\n")


def test_set_with_a_malformed_assignment_exits_2(vendor_file: Path, vendor_bytes: bytes, capsys) -> None:
    assert cli.main(["set", str(vendor_file), "_vp"]) == 2
    assert "KEY=VALUE" in capsys.readouterr().err
    assert cli.main(["set", str(vendor_file), "_vp=1;2"]) == 1
    assert vendor_file.read_bytes() == vendor_bytes


def test_set_on_an_unreadable_file_exits_2(tmp_path: Path) -> None:
    assert cli.main(["set", str(tmp_path / "none.ini"), "_vp=20"]) == 2


# --- diff ----------------------------------------------------------------------------------------
def test_diff_by_key(tmp_path: Path, vendor_file: Path, vendor_bytes: bytes, capsys) -> None:
    other = tmp_path / "other.ini"
    other.write_bytes(
        vendor_bytes.replace(b"_vp=10;", b"_vp=25;").replace(b"_h0=203;", b"_mine=1;").replace(b"\r\n", b"\n")
    )
    assert cli.main(["diff", str(vendor_file), str(other)]) == 1
    assert capsys.readouterr().out.splitlines() == [
        "_h0: 203 -> (missing)", "_vp: 10 -> 25", "_mine: (missing) -> 1",
    ]  # fmt: skip
    assert cli.main(["diff", str(vendor_file), str(other), "--json"]) == 1
    assert json.loads(capsys.readouterr().out) == [
        {"key": "_h0", "old": "203", "new": None},
        {"key": "_vp", "old": "10", "new": "25"},
        {"key": "_mine", "old": None, "new": "1"},
    ]


def test_diff_of_files_that_only_differ_in_form_is_empty(tmp_path: Path, vendor_file: Path, variant, capsys):
    other = tmp_path / "utf8.ini"
    other.write_bytes(variant("utf-8", False, "\n"))
    assert cli.main(["diff", str(vendor_file), str(other)]) == 0
    assert capsys.readouterr().out == ""
    assert cli.main(["diff", str(vendor_file), str(tmp_path / "none.ini")]) == 2


# --- registration --------------------------------------------------------------------------------
def test_register_adds_params_to_a_parent_parser(vendor_file: Path, capsys) -> None:
    parser = argparse.ArgumentParser(prog="python -m app")
    register_into = parser.add_subparsers(dest="command")
    cli.register(register_into)
    args = parser.parse_args(["params", "check", str(vendor_file), "--json"])
    assert args.run(args) == 0
    assert json.loads(capsys.readouterr().out) == []
    with pytest.raises(SystemExit):
        parser.parse_args(["params"])
