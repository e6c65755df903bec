"""`python -m app lint`: what a technician sees on the terminal, and the exit status."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pytest

from app.program import cli
from app.resources import vendor_parameter_ini

CLEAN = "G08 MAIN:\nG00 J1=0 J2=0 J3=-90\nG06 T=500\nG08 AJMP MAIN\n"


def write(tmp_path: Path, name: str, data: str | bytes, encoding: str = "utf-8") -> str:
    path = tmp_path / name
    path.write_bytes(data if isinstance(data, bytes) else data.encode(encoding))
    return str(path)


def test_a_clean_file_prints_nothing_and_exits_0(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main([write(tmp_path, "ok.txt", CLEAN)]) == 0
    assert capsys.readouterr().out == ""


def test_one_finding_a_line_and_exit_1(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    name = write(tmp_path, "bad.txt", "G08 LOOP：\nG08 AJMP LOOP\nG05\n")
    assert cli.main([name, "--lang", "en"]) == 1
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith(f"{name}:1:9: error P003 full-width `：`")
    assert out[1] == f"{name}:3:1: error P001 unknown instruction `G05`"
    assert len(out) == 2


def test_warnings_alone_exit_0(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    name = write(tmp_path, "warn.txt", "G02 X=1\nG08 MOV V144=#1\n")
    assert cli.main([name]) == 0
    assert [line.split(": ")[1].split()[:2] for line in capsys.readouterr().out.splitlines()] == [
        ["warning", "P015"],
        ["warning", "P012"],
    ]


def test_chinese_messages(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    name = write(tmp_path, "bad.txt", "G05\n")
    cli.main([name, "--lang", "zh"])
    assert capsys.readouterr().out.strip() == f"{name}:1:1: error P001 未知指令 `G05`"


def test_json(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    a = write(tmp_path, "a.txt", "G05\n")
    b = write(tmp_path, "b.txt", CLEAN + "G00 J9=1\n")
    assert cli.main([a, b, "--json", "--lang", "en"]) == 1
    listed = json.loads(capsys.readouterr().out)
    assert [(d["file"], d["line"], d["col"], d["severity"], d["code"]) for d in listed] == [
        (a, 1, 1, "error", "P001"),
        (b, 5, 5, "error", "P009"),
    ]
    assert listed[0]["message"] == "unknown instruction `G05`"


def test_gbk_and_utf8_files(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    text = "G08 循环：\nG08 AJMP 循环\n"
    for encoding in ("gbk", "utf-8", "utf-8-sig"):
        name = write(tmp_path, f"{encoding}.txt", text, encoding)
        assert cli.main([name, "--json"]) == 1
        listed = json.loads(capsys.readouterr().out)
        assert [(d["line"], d["col"], d["code"]) for d in listed] == [(1, 7, "P003")]


def test_an_unreadable_file_exits_2_and_is_named(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    missing = str(tmp_path / "missing.txt")
    bad = write(tmp_path, "bad.txt", "G05\n")
    assert cli.main([bad, missing]) == 2
    captured = capsys.readouterr()
    assert missing in captured.err and "cannot read" in captured.err
    assert "P001" in captured.out  # the readable file is still checked


def test_parameter_file_brings_limits_and_reach(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    ini = write(tmp_path, "Parameter.ini", vendor_parameter_ini())
    prog = write(tmp_path, "p.txt", "G00 J2=95\nG20 X=3000 Y=0 Z=300 A=0 B=180 C=0\n")
    assert cli.main([prog]) == 0
    capsys.readouterr()
    assert cli.main([prog, "--params", ini, "--json"]) == 1
    assert [d["code"] for d in json.loads(capsys.readouterr().out)] == ["P010", "P017"]


def test_a_parameter_file_that_gives_no_parameters_exits_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    ini = write(tmp_path, "Parameter.ini", "_h0=203;\n")
    prog = write(tmp_path, "p.txt", CLEAN)
    assert cli.main([prog, "--params", ini]) == 2
    assert ini in capsys.readouterr().err
    assert cli.main([prog, "--params", str(tmp_path / "none.ini")]) == 2


def test_header_length_in_the_chosen_upload_encoding(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    body = "// 注释\r\n"
    prog = write(tmp_path, "h.txt", f"WR=T_1\r\nx\r\n{len(body.encode('gbk'))}\r\n{body}")
    assert cli.main([prog]) == 0
    assert capsys.readouterr().out == ""
    assert cli.main([prog, "--encoding", "utf-8", "--json"]) == 0  # a warning only
    assert [d["code"] for d in json.loads(capsys.readouterr().out)] == ["P023"]


def test_register_adds_the_lint_subcommand() -> None:
    parser = argparse.ArgumentParser()
    cli.register(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["lint", "a.txt", "b.txt", "--json", "--lang", "zh", "--params", "P.ini"])
    assert (args.command, args.files, args.json, args.lang, args.params) == (
        "lint",
        ["a.txt", "b.txt"],
        True,
        "zh",
        "P.ini",
    )
    assert args.run is cli.run_lint
