"""The command line on any console: output the console can encode, a closed pipe without a traceback, and
the language of the user's display (Windows's own, not LANG)."""

from __future__ import annotations

import ctypes
import errno
import json
import os
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest

from app import command_line
from app.command_line import EXIT_CLOSED_PIPE, display_language, run_to_closed_pipe

ROOT = Path(__file__).resolve().parents[1]
FULL_WIDTH_COLON = "G08 MOV V0=#2\r\nG08 LABEL1：\r\n"


def _env(**extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("LC_", "PYTHONIOENCODING"))}
    return {**env, "LANG": "C.UTF-8", **extra}


def _app(*args: str, **env: str) -> subprocess.CompletedProcess[str]:
    # Read back as cp1252, the way an English Windows console redirected to a file writes it.
    return subprocess.run([sys.executable, "-m", "app", *args], capture_output=True, cwd=ROOT, timeout=60,
                          env=_env(PYTHONIOENCODING="cp1252", **env), encoding="cp1252")  # fmt: skip


# --- output a cp1252 console can take ------------------------------------------------------------
def test_lint_quotes_a_full_width_colon_on_a_cp1252_console(tmp_path: Path) -> None:
    program = tmp_path / "loop.txt"
    program.write_bytes(FULL_WIDTH_COLON.encode("gbk"))
    out = _app("lint", str(program))
    assert out.stderr == ""
    assert out.returncode == 1  # the finding's exit status, not a crash's
    line = out.stdout.splitlines()[0]
    assert line.startswith(f"{program}:2:11: error P003 full-width `\\uff1a`")


def test_chinese_messages_on_a_cp1252_console_are_escaped_not_raised(tmp_path: Path) -> None:
    program = tmp_path / "loop.txt"
    program.write_bytes(FULL_WIDTH_COLON.encode("gbk"))
    out = _app("lint", str(program), "--lang", "zh")
    assert out.stderr == "" and out.returncode == 1
    assert out.stdout.isascii() and "\\u" in out.stdout


def test_lint_json_on_a_cp1252_console_is_valid_json(tmp_path: Path) -> None:
    program = tmp_path / "loop.txt"
    program.write_bytes(FULL_WIDTH_COLON.encode("gbk"))
    out = _app("lint", str(program), "--json", "--lang", "zh")
    assert out.stderr == "" and out.returncode == 1
    rows = json.loads(out.stdout)
    assert rows[0]["code"] == "P003" and "：" in rows[0]["message"]


def test_params_check_quotes_a_full_width_digit_on_a_cp1252_console(tmp_path: Path) -> None:
    data = (ROOT / "app/resources/Parameter.ini").read_bytes().replace(b"_dir2=1;", "_dir2=１;".encode("gbk"))
    path = tmp_path / "Parameter.ini"
    path.write_bytes(data)
    out = _app("params", "check", str(path))
    assert out.stderr == ""
    assert out.returncode == 1
    assert "error R003 _dir2=\\uff11: the value is not a number" in out.stdout


def test_a_clean_file_still_exits_0_on_a_cp1252_console() -> None:
    out = _app("params", "check", str(ROOT / "app/resources/Parameter.ini"))
    assert (out.returncode, out.stdout, out.stderr) == (0, "", "")


# --- a pipe the reader closes early --------------------------------------------------------------
def test_lint_into_a_pipe_closed_after_one_line_ends_without_a_traceback(tmp_path: Path) -> None:
    program = tmp_path / "many.txt"
    program.write_text("G05\n" * 5_000, encoding="utf-8")  # ~300 kB of findings: more than a pipe holds
    with subprocess.Popen([sys.executable, "-m", "app", "lint", str(program)], cwd=ROOT, env=_env(),
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE) as child:  # fmt: skip
        assert child.stdout is not None and child.stderr is not None
        first = child.stdout.readline()  # as `| head -1` does
        child.stdout.close()
        err = child.stderr.read()
        status = child.wait(timeout=60)
    assert first.startswith(f"{program}:1:1: error P001".encode())
    assert err == b""
    assert status == EXIT_CLOSED_PIPE


def test_a_short_output_into_a_closed_pipe_ends_without_a_traceback() -> None:
    # Shorter than stdout's buffer: the write only fails in the flush at the end.
    read_end, write_end = os.pipe()
    os.close(read_end)  # closed before a byte is written
    try:
        out = subprocess.run([sys.executable, "-m", "app", "ports"], cwd=ROOT, env=_env(), stdout=write_end,
                             stderr=subprocess.PIPE, timeout=60)  # fmt: skip
    finally:
        os.close(write_end)
    assert out.stderr == b""
    assert out.returncode == EXIT_CLOSED_PIPE


class _ClosedWindowsPipe:
    """sys.stdout as Windows has it once the reader is gone: every write and flush fails with EINVAL."""

    encoding = "cp1252"

    def write(self, text: str) -> int:
        raise OSError(errno.EINVAL, "Invalid argument")

    def flush(self) -> None:
        raise OSError(errno.EINVAL, "Invalid argument")

    def fileno(self) -> int:
        raise OSError(errno.EBADF, "no descriptor in this test")


def test_windows_einval_on_a_closed_pipe_counts_as_a_closed_pipe(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(sys, "platform", "win32")
    monkeypatch.setattr(sys, "stdout", _ClosedWindowsPipe())

    def command() -> int:
        print("a finding")
        return 1

    assert run_to_closed_pipe(command) == EXIT_CLOSED_PIPE


def test_an_einval_from_elsewhere_is_not_taken_for_a_closed_pipe(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(sys, "platform", "win32")

    def command() -> int:
        raise OSError(errno.EINVAL, "Invalid argument: 'a:b?'")

    with pytest.raises(OSError, match="a:b"):
        run_to_closed_pipe(command)


# --- the language ---------------------------------------------------------------------------------
def _windows(monkeypatch: pytest.MonkeyPatch, langid: int | None) -> None:
    monkeypatch.setattr(sys, "platform", "win32")
    if langid is None:
        monkeypatch.delattr(ctypes, "windll", raising=False)
        return
    kernel32 = SimpleNamespace(GetUserDefaultUILanguage=lambda: langid)
    monkeypatch.setattr(ctypes, "windll", SimpleNamespace(kernel32=kernel32), raising=False)


@pytest.mark.parametrize(
    ("langid", "lang"),
    [(0x0804, "zh"), (0x0404, "zh"), (0x0C04, "zh"), (0x1004, "zh"), (0x0409, "en"), (0x0809, "en"),
     (0x0407, "en"), (None, "en")],
)  # fmt: skip
def test_on_windows_the_display_language_decides(monkeypatch: pytest.MonkeyPatch, langid, lang) -> None:
    monkeypatch.setenv("LANG", "en_US.UTF-8" if lang == "zh" else "zh_CN.UTF-8")  # Git Bash sets it
    _windows(monkeypatch, langid)
    assert display_language() == lang


def test_both_command_lines_and_the_window_take_the_display_language(monkeypatch: pytest.MonkeyPatch) -> None:
    from app.program import cli as program_cli
    from app.robot.params import cli as params_cli

    monkeypatch.setenv("LANG", "en_US.UTF-8")
    _windows(monkeypatch, 0x0804)
    assert program_cli.default_lang() == params_cli.default_lang() == "zh"


def test_elsewhere_the_locale_variables_decide_in_posix_order(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(sys, "platform", "linux")
    for name in ("LC_ALL", "LC_MESSAGES", "LANG"):
        monkeypatch.delenv(name, raising=False)
    assert display_language() == "en"
    monkeypatch.setenv("LANG", "zh_CN.UTF-8")
    assert display_language() == "zh"
    monkeypatch.setenv("LC_MESSAGES", "en_GB.UTF-8")
    assert display_language() == "en"
    monkeypatch.setenv("LC_ALL", "zh_TW.UTF-8")
    assert display_language() == "zh"


def test_a_chinese_windows_lints_in_chinese(monkeypatch, tmp_path: Path, capsys) -> None:
    from app.program import cli as program_cli

    monkeypatch.setenv("LANG", "C.UTF-8")
    _windows(monkeypatch, 0x0804)
    program = tmp_path / "bad.txt"
    program.write_text("G05\n", encoding="utf-8")
    assert program_cli.main([str(program)]) == 1
    assert capsys.readouterr().out.strip() == f"{program}:1:1: error P001 未知指令 `G05`"
    assert command_line.display_language() == "zh"
