"""`python -m app params commission` against a simulated controller whose slots live in a folder."""

from __future__ import annotations

import io
import json
import shlex
from pathlib import Path

import pytest
from cable_faults import FlipFirst
from sim_state import parameter_file, sim_state, sim_url

from app.__main__ import main
from app.device import commission_cli
from app.device.backup import load_backup
from app.device.messages import Mode
from app.device.protocol import Slot
from app.device.slot_records import content_hash
from app.device.transfer_cli import EXIT_FAILED, EXIT_NO_CONTROLLER, EXIT_NOT_CONFIRMED, EXIT_OK

NEW = {"_sIRQ": 0, "_sLp1": 45, "_sLn1": -120}  # soft limits on; J2's negative limit widened: risky
PREVIOUS = parameter_file({}).body_bytes()


class _Terminal(io.StringIO):
    """Standard input as a technician's terminal, with the answers they will type."""

    def isatty(self) -> bool:
        return True


def _run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(["params", "commission", *argv])
    out = capsys.readouterr()
    return code, out.out, out.err


def _setup(tmp_path: Path) -> tuple[str, Path]:
    """A controller holding the vendor's file, and a file to commission with NEW's values."""
    url = sim_url(sim_state(tmp_path / "sim", PREVIOUS), "clock=manual")
    source = tmp_path / "Parameter.ini"
    parameter_file(NEW).save(source)
    return url, source


def _held(tmp_path: Path) -> bytes:
    """The controller's parameter file as its flash keeps it (the simulator's state folder)."""
    return (tmp_path / "sim" / "slots" / "INI.slot").read_bytes().split(b"\n", 1)[1]


def test_yes_uploads_verifies_and_reports_in_json(tmp_path, capsys) -> None:
    url, source = _setup(tmp_path)
    backups = tmp_path / "backups"
    code, out, _ = _run(capsys, str(source), "--port", url, "--yes", "--json", "--backup-dir", str(backups))
    assert code == EXIT_OK
    result = json.loads(out)
    body = parameter_file(NEW).body_bytes()
    assert result["result"] == "ok" and result["command"] == "params commission"
    assert result["uploaded"] is True and result["verified"] is True
    assert result["bytes"] == len(body) and result["sha256"] == content_hash(body)
    assert result["firmware"] == "ROBOTANNO 180521"
    assert result["changes"][0] == {
        "key": "_sLn1",
        "old": "-90",
        "new": "-120",
        "risky": True,
        "risk": "limit widened",
        "consequence": result["changes"][0]["consequence"],
    }
    assert "J2 may travel further in the negative direction" in result["changes"][0]["consequence"]
    assert [(c["key"], c["risky"]) for c in result["changes"][1:]] == [("_sIRQ", False), ("_sLp1", False)]
    folder = Path(result["backup"])
    assert folder.parent == backups and load_backup(folder).bodies == {Slot.parameters(): PREVIOUS}
    assert _held(tmp_path) == body


def test_the_changes_are_printed_risky_first_with_their_consequence(tmp_path, capsys) -> None:
    url, source = _setup(tmp_path)
    code, out, err = _run(capsys, str(source), "--port", url, "--yes", "--backup-dir", str(tmp_path / "b"))
    assert code == EXIT_OK and err == ""
    lines = out.splitlines()
    assert lines[0].startswith(f"backup of the controller's parameter file: {tmp_path / 'b'}")
    assert lines[1] == "3 change(s), 1 risky:"
    assert lines[2] == "  ! _sLn1: -90 -> -120"
    assert "J2 may travel further in the negative direction" in lines[3]
    assert lines[4:6] == ["    _sIRQ: 1 -> 0", "    _sLp1: 90 -> 45"]
    assert lines[-1].startswith(f"uploaded and verified: the controller holds {source}")
    # A second run finds the file there already: nothing to upload, and no question asked.
    code, out, _ = _run(
        capsys, str(source), "--port", url, "--backup-dir", str(tmp_path / "b"), "--lang", "zh"
    )
    assert code == EXIT_OK and "控制器已保存完全相同的参数文件" in out


@pytest.mark.parametrize(("answers", "uploaded"), [("n\n", False), ("y\nyes\n", False), ("y\nYES\n", True)])
def test_the_prompt_asks_and_risky_changes_need_the_full_word(
    tmp_path, capsys, monkeypatch, answers: str, uploaded: bool
) -> None:
    url, source = _setup(tmp_path)
    monkeypatch.setattr("sys.stdin", _Terminal(answers))
    code, _, err = _run(
        capsys, str(source), "--port", url, "--backup-dir", str(tmp_path / "b"), "--lang", "en"
    )
    assert "Upload? [y/N]" in err
    if answers.startswith("y"):
        assert "These changes are risky:" in err and "Type YES to upload them" in err
        assert "_sLn1 -90 → -120: J2 may travel further" in err.split("These changes are risky:")[1]
    else:
        assert "risky" not in err  # declined at the first question
    assert code == (EXIT_OK if uploaded else EXIT_NOT_CONFIRMED)
    assert _held(tmp_path) == (parameter_file(NEW).body_bytes() if uploaded else PREVIOUS)
    if not uploaded:
        assert "not confirmed: nothing uploaded" in err


def test_without_a_terminal_or_yes_nothing_is_uploaded(tmp_path, capsys) -> None:
    url, source = _setup(tmp_path)
    code, out, _ = _run(capsys, str(source), "--port", url, "--json", "--backup-dir", str(tmp_path / "b"))
    result = json.loads(out)
    assert code == EXIT_NOT_CONFIRMED and "--yes" in result["error"]
    assert result["uploaded"] is False and result["changes"][0]["risky"] is True
    assert Path(result["backup"]).is_dir()  # the backup is made before the question
    assert _held(tmp_path) == PREVIOUS


def test_a_file_with_errors_is_listed_and_refused_before_any_port_is_opened(tmp_path, capsys) -> None:
    source = tmp_path / "bad.ini"
    parameter_file({"_sLp1": -200}).save(source)  # positive limit below the negative one
    # The port cannot be opened: a run that tried would end with its exit code, not this one.
    code, _, err = _run(capsys, str(source), "--port", "sim://?nonsense=1", "--lang", "en")
    assert code == EXIT_FAILED
    assert f"{source}:" in err and " error R0" in err and "not sent" in err
    code, out, _ = _run(capsys, str(source), "--port", "sim://?nonsense=1", "--json")
    result = json.loads(out)
    assert code == EXIT_FAILED and result["findings"] and result["findings"][0]["severity"] == "error"


def test_an_unreachable_port_has_its_exit_code(tmp_path, capsys) -> None:
    _, source = _setup(tmp_path)
    code, out, _ = _run(capsys, str(source), "--port", "sim://?nonsense=1", "--json", "--yes")
    assert code == EXIT_NO_CONTROLLER and json.loads(out)["result"] == "error"
    assert not (tmp_path / "b").exists()


def test_a_failed_upload_reports_the_controller_s_state_and_the_way_back(
    tmp_path, capsys, monkeypatch
) -> None:
    url, source = _setup(tmp_path)
    real = commission_cli.commission
    # Another body byte each run: a file neither the previous nor the new one each time.
    flipped = iter((ord("_"), ord(";")))

    def on_a_disturbed_line(session, new, previous):
        # One bit of the body flipped on its way to the controller (the cable's own fault hook).
        session.link.port.cable._dice_out = FlipFirst(next(flipped))
        return real(session, new, previous)

    monkeypatch.setattr(commission_cli, "commission", on_a_disturbed_line)
    code, out, _ = _run(
        capsys, str(source), "--port", url, "--yes", "--json", "--backup-dir", str(tmp_path / "b")
    )
    result = json.loads(out)
    assert code == EXIT_FAILED and result["state"] == "other" and result["verified"] is False
    assert result["uploaded"] is False  # INI holds neither file: not the new one
    assert (
        "verification failed" in result["error"]
        and "neither its previous one nor the new one" in result["error"]
    )
    code, _, err = _run(capsys, str(source), "--port", url, "--yes", "--backup-dir", str(tmp_path / "b"))
    assert code == EXIT_FAILED and "--only INI --port" in err
    # The way back the message names: the restore command with the backup folder.
    folder = result["backup"]
    assert main(["restore", folder, "--only", "INI", "--port", url, "--yes"]) == EXIT_OK
    assert _held(tmp_path) == PREVIOUS


def test_backups_go_to_the_user_s_data_folder_by_default(tmp_path, capsys, monkeypatch) -> None:
    url, source = _setup(tmp_path)
    monkeypatch.setenv("ROBOTANNO_DATA_DIR", str(tmp_path / "data"))
    code, out, _ = _run(capsys, str(source), "--port", url, "--yes", "--json")
    assert (
        code == EXIT_OK and Path(json.loads(out)["backup"]).parent == tmp_path / "data" / "parameter-backups"
    )


def test_help_documents_the_exit_codes_and_the_confirmation(capsys) -> None:
    with pytest.raises(SystemExit) as done:
        main(["params", "commission", "--help"])
    out = capsys.readouterr().out
    assert done.value.code == 0
    assert "exit codes:" in out and "5  not confirmed" in out and "takes only YES" in out


def test_the_progress_bar_s_line_is_ended_before_the_changes_and_the_question(
    tmp_path, capsys, monkeypatch
) -> None:
    url, source = _setup(tmp_path)
    err = _Terminal()  # a terminal: the progress bar is drawn on it
    monkeypatch.setattr("sys.stdin", _Terminal("y\nYES\n"))
    monkeypatch.setattr("sys.stderr", err)
    code = main(["params", "commission", str(source), "--port", url, "--backup-dir", str(tmp_path / "b")])
    assert code == EXIT_OK
    drawn = err.getvalue()
    assert "\r[" in drawn  # the bar of the reads and of the upload
    before = drawn[: drawn.index("Upload? [y/N]")]  # (the answer's Enter ends the question's line)
    assert before.endswith("\n"), repr(before[-60:])
    assert drawn.endswith("\n")  # the upload's bar ended before the last line on standard output


def test_the_way_back_is_a_command_that_can_be_pasted_and_is_not_offered_where_nothing_changed(
    tmp_path, capsys, monkeypatch
) -> None:
    folder = tmp_path / "my backups" / "backup-20261218-101010"
    url = "sim://?state=/tmp/x&clock=manual"
    hint = commission_cli._restore_hint(folder, url).en
    command = hint.split("to put it back: ", 1)[1]
    assert shlex.split(command) == [
        "python",
        "-m",
        "app",
        "restore",
        str(folder),
        "--only",
        "INI",
        "--port",
        url,
    ]
    # A program running: refused before file mode, the controller still holds its file: no way back offered.
    url, source = _setup(tmp_path)
    real = commission_cli.commission

    def while_a_program_runs(session, new, previous):
        session.set_mode(Mode.RUN).result(5)
        return real(session, new, previous)

    monkeypatch.setattr(commission_cli, "commission", while_a_program_runs)
    code, _, err = _run(capsys, str(source), "--port", url, "--yes", "--backup-dir", str(tmp_path / "b"))
    assert code == EXIT_FAILED and "still holds its previous parameter file" in err
    assert "restore" not in err
