"""One window per user: a second start brings the first window to the front and ends; a lock left by a
killed instance is taken over."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from PySide6.QtCore import QLockFile

from app.ui.single_instance import LOCK_NAME, SingleInstance, server_name
from app.ui.user_folders import DATA_FOLDER_VARIABLE, data_folder, log_folder

ROOT = Path(__file__).resolve().parents[2]
RAISED = "RobotAnno Studio is already running: its window was brought to the front."

pytestmark = pytest.mark.skipif(sys.platform != "linux", reason="processes and signals as on Linux")


def _env(data: Path) -> dict[str, str]:
    # The test's own display (Xvfb or offscreen) and XDG folders (conftest), a data folder of its own.
    return {**os.environ, DATA_FOLDER_VARIABLE: str(data), "LANG": "C.UTF-8"}


def _wait_for(condition, timeout_s: float = 30.0, what: str = "") -> None:
    deadline = time.monotonic() + timeout_s
    while not condition():
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.05)  # polling another process: there is no clock of ours to advance


def _lock_owner(folder: Path) -> int | None:
    try:
        first = (folder / LOCK_NAME).read_text().split("\n", 1)[0]
    except OSError:
        return None
    return int(first) if first.isdigit() else None


@pytest.fixture
def first(tmp_path: Path) -> Iterator[subprocess.Popen[str]]:
    """A first `python -m app`, once it holds the lock."""
    with subprocess.Popen([sys.executable, "-m", "app"], cwd=ROOT, env=_env(tmp_path), text=True,
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE) as process:  # fmt: skip
        try:
            _wait_for(lambda: _lock_owner(tmp_path) == process.pid or process.poll() is not None,
                      what="the first instance's lock")  # fmt: skip
            assert process.poll() is None, process.communicate()
            yield process
        finally:
            process.kill()
            process.communicate(timeout=30)


def test_a_second_start_brings_the_first_window_up_and_exits_0(tmp_path: Path, first) -> None:
    command = [sys.executable, "-m", "app", "--connect", "sim://"]
    second = subprocess.run(command, cwd=ROOT, env=_env(tmp_path), capture_output=True, text=True, timeout=90)
    # The first answers only from its handler, after it raised its window: the message says it did.
    assert (second.returncode, second.stdout.strip(), second.stderr) == (0, RAISED, "")
    assert first.poll() is None  # the first goes on
    assert _lock_owner(tmp_path) == first.pid
    # And it answers each later start, not just one.
    third = subprocess.run([sys.executable, "-m", "app"], cwd=ROOT, env=_env(tmp_path),
                           capture_output=True, text=True, timeout=90)  # fmt: skip
    assert (third.returncode, third.stdout.strip()) == (0, RAISED)


_HOLDER = """
import sys
from PySide6.QtCore import QCoreApplication, QLockFile
from PySide6.QtNetwork import QLocalServer
app = QCoreApplication([])
lock = QLockFile(sys.argv[1])
assert lock.tryLock(0)
server = QLocalServer()
assert server.listen(sys.argv[2])
print("holding", flush=True)
sys.stdin.read()
"""


def test_a_lock_and_socket_left_by_a_killed_instance_are_taken_over(qapp, tmp_path: Path) -> None:
    lock_path, name = tmp_path / LOCK_NAME, server_name(tmp_path)
    with subprocess.Popen([sys.executable, "-c", _HOLDER, str(lock_path), name], text=True,
                          stdin=subprocess.PIPE, stdout=subprocess.PIPE) as holder:  # fmt: skip
        assert holder.stdout is not None and holder.stdout.readline() == "holding\n"
        alive = SingleInstance(tmp_path)
        assert not alive.claim()  # its owner runs: not stale, however old
        holder.send_signal(signal.SIGKILL)
        holder.wait(timeout=30)
    assert _lock_owner(tmp_path) == holder.pid  # left behind
    instance = SingleInstance(tmp_path)
    try:
        assert instance.claim()
        assert _lock_owner(tmp_path) == os.getpid()
        assert instance.listen()  # past the dead server's socket file
    finally:
        instance.release()
    assert not lock_path.exists()


def test_a_held_lock_stays_held_past_qts_default_stale_time(qapp, tmp_path: Path) -> None:
    owner = SingleInstance(tmp_path)
    assert owner.claim()
    try:
        old = time.time() - 3600  # QLockFile takes a lock older than 30 s for stale unless told otherwise
        os.utime(tmp_path / LOCK_NAME, (old, old))
        assert not SingleInstance(tmp_path).claim()
        lock = QLockFile(str(tmp_path / LOCK_NAME))
        assert not lock.tryLock(0)
    finally:
        owner.release()
    assert SingleInstance(tmp_path).claim()


def test_a_second_start_that_gets_no_answer_says_so(qapp, tmp_path: Path) -> None:
    owner = SingleInstance(tmp_path)
    assert owner.claim()  # and never listens, as a hung first instance
    try:
        later = SingleInstance(tmp_path)
        assert not later.claim()
        assert not later.ask_to_raise(connect_timeout_s=0.3, answer_timeout_s=0.3)
        assert "did not answer" in later.already_running(False)
    finally:
        owner.release()


def test_the_data_and_log_folders_follow_the_override(monkeypatch, tmp_path: Path) -> None:
    monkeypatch.setenv(DATA_FOLDER_VARIABLE, str(tmp_path / "portable"))
    assert data_folder() == tmp_path / "portable"
    assert log_folder() == tmp_path / "portable" / "log"
    monkeypatch.delenv(DATA_FOLDER_VARIABLE)
    assert data_folder() != tmp_path / "portable"
