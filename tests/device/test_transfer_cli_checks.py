"""`python -m app upload` checks the program against the controller's own parameter file (or --params),
refuses what the wire cannot carry in both languages, and reports early failures as fully as late ones."""

from __future__ import annotations

import json
from pathlib import Path

from test_transfer_cli import _run, _url

from app.device.transfer_cli import EXIT_CHECK_ERRORS, EXIT_OK, EXIT_USAGE
from app.robot.params.document import vendor_document

BEYOND_LIMIT = "G00 J2=999\n"  # the vendor's file limits J2 to -90° … 90°


def _program(tmp_path: Path, text: str) -> str:
    path = tmp_path / "p.txt"
    path.write_text(text, encoding="utf-8")
    return str(path)


def _without_parameter_file(tmp_path: Path) -> None:
    """The simulated controller's INI slot holds nothing: its parameter file cannot be read."""
    (tmp_path / "sim" / "slots").mkdir(parents=True)
    (tmp_path / "sim" / "slots" / "INI.slot").write_bytes(b"Parameter.ini\n")


def test_a_target_beyond_the_controller_s_soft_limit_is_refused(tmp_path, capsys) -> None:
    source = _program(tmp_path, BEYOND_LIMIT)
    code, out, err = _run(capsys, "upload", source, "--port", _url(tmp_path), "--slot", "T_2", "--json")
    # Before: checked without any parameter file, so the target passed and was uploaded.
    result = json.loads(out)
    assert code == EXIT_CHECK_ERRORS and result["exit"] == EXIT_CHECK_ERRORS
    assert [f["code"] for f in result["findings"]] == ["P010"]
    assert result["parameters"] == "controller" and "seconds" in result
    assert "P010" in err
    code, out, _ = _run(capsys, "read", "--port", _url(tmp_path), "--slot", "T_2", "--json")
    assert code == EXIT_OK and json.loads(out)["bytes"] == 0  # nothing was written


def test_params_gives_the_limits_and_an_unreadable_controller_file_is_a_warning(tmp_path, capsys) -> None:
    _without_parameter_file(tmp_path)
    source = _program(tmp_path, BEYOND_LIMIT)
    url = _url(tmp_path)
    ini = tmp_path / "Parameter.ini"
    vendor_document().save(ini)
    code, out, _ = _run(
        capsys, "upload", source, "--port", url, "--slot", "T_2", "--params", str(ini), "--json"
    )
    result = json.loads(out)
    assert code == EXIT_CHECK_ERRORS and result["parameters"] == str(ini)
    code, out, err = _run(capsys, "upload", source, "--port", url, "--slot", "T_2", "--json", "--lang", "en")
    result = json.loads(out)
    assert "the controller's parameter file cannot be read" in err and "without soft limits" in err
    assert code == EXIT_OK and result["verified"] is True
    assert result["parameters"] is None and "without soft limits" in result["parameters_warning"]


def test_an_unreadable_params_file_fails_before_connecting(tmp_path, capsys) -> None:
    source = _program(tmp_path, "G06 T=1\n")
    missing = str(tmp_path / "none.ini")
    argv = ["upload", source, "--port", "sim://?nonsense=1", "--slot", "T_2", "--params", missing, "--json"]
    code, out, _ = _run(capsys, *argv)
    result = json.loads(out)
    assert code == EXIT_USAGE and "cannot read" in result["error"] and "seconds" in result


def test_an_unencodable_character_is_refused_in_chinese_too(tmp_path, capsys) -> None:
    source = _program(tmp_path, "G06 T=1\nG06 T=2 // 好 😀\n")
    argv = ["upload", source, "--port", "sim://?nonsense=1", "--slot", "T_2", "--json"]
    code, out, _ = _run(capsys, *argv, "--lang", "zh")
    result = json.loads(out)
    # Before: the English text in both languages, and only once connected.
    assert code == EXIT_USAGE and "第 2 行第 14 列的字符 '😀' 无法用 gbk 编码" in result["error"]
    assert isinstance(result["seconds"], float)
    code, out, _ = _run(capsys, *argv, "--lang", "en")
    assert code == EXIT_USAGE and "cannot be encoded in gbk" in json.loads(out)["error"]


def test_read_out_replaces_a_file_in_one_step_and_keeps_the_old_one(tmp_path, capsys) -> None:
    url = _url(tmp_path)
    assert _run(capsys, "upload", _program(tmp_path, "G06 T=3\n"), "--port", url, "--slot", "T_4")[0] == 0
    out_file = tmp_path / "copy.txt"
    out_file.write_bytes(b"older\r\n")
    code, _, _ = _run(capsys, "read", "--port", url, "--slot", "T_4", "--out", str(out_file))
    assert code == EXIT_OK and out_file.read_bytes() == b"G06 T=3\r\n"
    assert (tmp_path / "copy.txt.bak").read_bytes() == b"older\r\n"
