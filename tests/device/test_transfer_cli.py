"""`python -m app upload|read|backup|restore` against a simulated controller whose slots live in a folder."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from app.__main__ import main
from app.device import protocol
from app.device.slot_records import content_hash
from app.device.transfer_cli import (
    EXIT_CHECK_ERRORS,
    EXIT_FAILED,
    EXIT_NO_CONTROLLER,
    EXIT_NOT_CONFIRMED,
    EXIT_OK,
    EXIT_USAGE,
)

PROGRAM = "G06 T=10\r\nG00 J1=5 // 第一点\r\n"


def _run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def _url(tmp_path: Path) -> str:
    return f"sim://?state={tmp_path / 'sim'}&clock=manual"


def test_upload_then_read_round_trip_for_a_program(tmp_path, capsys) -> None:
    source = tmp_path / "pick.txt"
    source.write_bytes(("WR=T_5\r\npick_and_place\r\n3\r\n" + PROGRAM).encode("gbk"))  # a stale length
    code, out, _ = _run(capsys, "upload", str(source), "--port", _url(tmp_path), "--slot", "T_5", "--json")
    assert code == EXIT_OK
    body = protocol.upload_body(PROGRAM, "gbk")
    result = json.loads(out)
    assert result == {
        "result": "ok",
        "command": "upload",
        "slot": "T_5",
        "name": "pick_and_place",  # the header's, which is stripped from the body
        "bytes": len(body),
        "sha256": content_hash(body),
        "verified": True,
        "warnings": 0,
        "parameters": "controller",  # checked against the controller's own parameter file
        "seconds": result["seconds"],
    }
    # A second run, a second session: the same slots (the simulator's state folder).
    copy = tmp_path / "back.txt"
    code, out, _ = _run(
        capsys, "read", "--port", _url(tmp_path), "--slot", "T_5", "--out", str(copy), "--json"
    )
    assert code == EXIT_OK and copy.read_bytes() == body
    assert json.loads(out)["sha256"] == content_hash(body)


def test_upload_then_read_round_trip_for_the_homing_file(tmp_path, capsys) -> None:
    source = tmp_path / "home.txt"
    source.write_text("G06 T=2\n", encoding="utf-8")
    code, out, err = _run(capsys, "upload", str(source), "--port", _url(tmp_path), "--slot", "oq")
    assert code == EXIT_OK and out == "" and err == ""  # quiet off a terminal
    code, out, _ = _run(capsys, "read", "--port", _url(tmp_path), "--slot", "oq", "--json")
    result = json.loads(out)
    assert code == EXIT_OK and result["slot"] == "oq" and result["text"] == "G06 T=2\r\n"


def test_an_upload_with_checker_errors_is_refused_unless_forced(tmp_path, capsys) -> None:
    source = tmp_path / "bad.txt"
    source.write_text("G06 T=1\nFOO 12\n", encoding="utf-8")
    url = _url(tmp_path)
    code, out, err = _run(capsys, "upload", str(source), "--port", url, "--slot", "T_2", "--lang", "en")
    assert code == EXIT_CHECK_ERRORS
    assert "P001" in err and "1 error(s): not uploaded (--force uploads it anyway)" in err
    code, out, _ = _run(capsys, "upload", str(source), "--port", url, "--slot", "T_2", "--json")
    assert code == EXIT_CHECK_ERRORS and json.loads(out)["findings"][0]["code"] == "P001"
    code, out, _ = _run(capsys, "upload", str(source), "--port", url, "--slot", "T_2", "--force", "--json")
    assert code == EXIT_OK and json.loads(out)["verified"] is True


def test_failures_have_their_exit_codes_and_speak_the_user_s_language(tmp_path, capsys) -> None:
    source = tmp_path / "p.txt"
    source.write_text("G06 T=1\n", encoding="utf-8")
    url = _url(tmp_path)
    code, _, err = _run(capsys, "upload", str(source), "--port", url, "--slot", "T_999")
    assert code == EXIT_USAGE and "not a controller slot" in err
    code, _, err = _run(
        capsys, "upload", str(tmp_path / "none.txt"), "--port", url, "--slot", "T_1", "--lang", "zh"
    )
    assert code == EXIT_USAGE and "无法读取" in err
    code, out, _ = _run(capsys, "read", "--port", "sim://?nonsense=1", "--slot", "T_1", "--json")
    assert code == EXIT_NO_CONTROLLER and json.loads(out)["result"] == "error"


def test_a_byte_changed_on_the_line_fails_the_upload(tmp_path, capsys) -> None:
    source = tmp_path / "p.txt"
    source.write_text("G06 T=1 // " + "x" * 4000 + "\n", encoding="utf-8")
    # Every byte either way has a 1 % chance of a flipped bit: 4 kB do not come through unchanged.
    url = f"sim://?state={tmp_path / 'sim'}&clock=manual&corrupt=0.01&seed=3"
    code, out, _ = _run(capsys, "upload", str(source), "--port", url, "--slot", "T_1", "--json")
    result = json.loads(out)
    assert code in (EXIT_FAILED, EXIT_NO_CONTROLLER) and result["result"] == "error"


def test_backup_then_restore_through_the_command_line(tmp_path, capsys) -> None:
    url = _url(tmp_path)
    for slot, text in (("T_1", "G06 T=1\n"), ("T_3", "G06 T=3\n")):
        (tmp_path / f"{slot}.txt").write_text(text, encoding="utf-8")
        assert _run(capsys, "upload", str(tmp_path / f"{slot}.txt"), "--port", url, "--slot", slot)[0] == 0
    code, out, _ = _run(capsys, "backup", "--port", url, "--to", str(tmp_path / "backups"), "--json")
    made = json.loads(out)
    assert code == EXIT_OK and made["firmware"] == "ROBOTANNO 180521"
    stored = {e["slot"] for e in made["slots"] if not e["empty"]}
    assert stored == {"INI", "oq", "T_1", "T_3"} or stored == {"INI", "T_1", "T_3"}
    folder = made["folder"]
    (tmp_path / "T_1.txt").write_text("G06 T=100\n", encoding="utf-8")
    (tmp_path / "T_3.txt").write_text("G06 T=300\n", encoding="utf-8")
    for slot in ("T_1", "T_3"):
        assert _run(capsys, "upload", str(tmp_path / f"{slot}.txt"), "--port", url, "--slot", slot)[0] == 0
    code, out, _ = _run(capsys, "restore", folder, "--port", url, "--json")  # no --yes, no terminal
    refused = json.loads(out)
    assert code == EXIT_NOT_CONFIRMED and "--yes" in refused["error"]
    assert refused["slots"] and all(not e["written"] and not e["verified"] for e in refused["slots"])
    code, out, _ = _run(capsys, "restore", folder, "--port", url, "--only", "T_1", "--yes", "--json")
    result = json.loads(out)
    assert code == EXIT_OK and result["written"] == ["T_1"]
    assert result["slots"] == [{"slot": "T_1", "changed": True, "written": True, "verified": True}]
    code, out, _ = _run(capsys, "read", "--port", url, "--slot", "T_1", "--json")
    assert json.loads(out)["text"] == "G06 T=1\r\n"
    code, out, _ = _run(capsys, "read", "--port", url, "--slot", "T_3", "--json")
    assert json.loads(out)["text"] == "G06 T=300\r\n"  # not named by --only: left as it is
    Path(folder, "T_1.txt").write_bytes(b"G06 T=7\r\n")
    code, _, err = _run(capsys, "restore", folder, "--port", url, "--yes", "--lang", "en")
    assert code == EXIT_USAGE and "T_1.txt (T_1) was changed since the backup" in err


def test_help_documents_the_exit_codes() -> None:
    done = subprocess.run(
        [sys.executable, "-m", "app", "restore", "--help"], capture_output=True, text=True, timeout=60
    )
    assert done.returncode == 0 and "exit codes:" in done.stdout and "5  restore not confirmed" in done.stdout


@pytest.mark.parametrize("command", ["upload", "read", "backup", "restore"])
def test_every_subcommand_is_registered(command) -> None:
    from app.__main__ import build_parser

    parser = build_parser()
    with pytest.raises(SystemExit):
        parser.parse_args([command])  # missing required arguments: argparse's usage error, not unknown
