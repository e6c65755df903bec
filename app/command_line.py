"""What every subcommand needs from the console it runs in: the user's language, and output that cannot fail.

On an English Windows a redirected stdout is cp1252, which has no full-width `：` to quote; a reader that
closes the pipe early (`lint … | head`) must not end the run in a traceback; and the language is the
Windows display language (as in the window), not `LANG`, which Windows does not set.
"""

from __future__ import annotations

import errno
import json
import os
import sys
from collections.abc import Callable
from typing import Any, TextIO

EXIT_CLOSED_PIPE = 141  # what a POSIX shell reports for a tool ended by SIGPIPE (128 + 13)
_LANG_CHINESE = 0x04  # the primary language of zh-CN 0x0804, zh-TW 0x0404, zh-HK 0x0C04, zh-SG 0x1004 …
_PRIMARY_LANGUAGE_MASK = 0x3FF


def display_language() -> str:
    """`zh` where the user's display language is Chinese, else `en`: on Windows the UI language of the
    user's account, elsewhere the locale variables in POSIX order (LC_ALL, LC_MESSAGES, LANG)."""
    if sys.platform == "win32":
        return "zh" if _windows_ui_language() & _PRIMARY_LANGUAGE_MASK == _LANG_CHINESE else "en"
    for name in ("LC_ALL", "LC_MESSAGES", "LANG"):
        value = os.environ.get(name, "")
        if value:
            return "zh" if value.lower().startswith("zh") else "en"
    return "en"


def _windows_ui_language() -> int:
    """The LANGID of the user's display language; 0 (no language: English) where it cannot be asked."""
    try:
        import ctypes

        return int(ctypes.windll.kernel32.GetUserDefaultUILanguage())  # type: ignore[attr-defined]
    except (AttributeError, OSError):
        return 0


def prepare_streams() -> None:
    """Characters the console's encoding lacks are written as `\\uff1a` escapes instead of raising
    (stdout and stderr keep their encoding). A GUI start on Windows has no streams at all."""
    for stream in (sys.stdout, sys.stderr):
        reconfigure = getattr(stream, "reconfigure", None)
        if reconfigure is not None:
            reconfigure(errors="backslashreplace")


def json_text(data: Any) -> str:
    """JSON as the console can take it: readable Chinese where stdout encodes it, JSON's own `\\u`
    escapes otherwise (a backslash escape of the stream would not always be valid JSON)."""
    text = json.dumps(data, ensure_ascii=False, indent=2)
    try:
        text.encode(getattr(sys.stdout, "encoding", None) or "utf-8")
    except (UnicodeEncodeError, LookupError):
        return json.dumps(data, ensure_ascii=True, indent=2)
    return text


def run_to_closed_pipe(command: Callable[[], int]) -> int:
    """Run `command` and flush its output; where the reader has closed the pipe, end quietly with
    EXIT_CLOSED_PIPE. As Python's documentation recommends, stdout then points at the null device, so
    that the flush at exit does not fail a second time."""
    try:
        try:
            return command()
        finally:  # also after SystemExit: `--help | head -1`
            if sys.stdout is not None:
                sys.stdout.flush()
    except BrokenPipeError:
        pass
    except OSError as error:
        # Windows reports a write to a closed pipe as EINVAL; only a stdout that fails again is one.
        if sys.platform != "win32" or error.errno != errno.EINVAL or _stdout_writes():
            raise
    _stdout_to_null()
    return EXIT_CLOSED_PIPE


def _stdout_writes() -> bool:
    try:
        if sys.stdout is not None:
            sys.stdout.flush()
    except OSError:
        return False
    return True


def _stdout_to_null() -> None:
    stdout: TextIO | None = sys.stdout
    try:
        fd = stdout.fileno() if stdout is not None else -1
    except (OSError, ValueError):  # a stream without a descriptor (a test's capture): nothing to point
        return
    if fd < 0:
        return
    null = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(null, fd)
    finally:
        os.close(null)
