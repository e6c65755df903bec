"""One window per user: a second start brings the first window to the front and ends.

Two windows would fight over the COM port (Windows opens it for one program only: "Access is denied")
and both write the simulator's state and the support log. A QLockFile in the data folder says who is
first; a QLocalServer, named after that folder, takes the second start's request to show the window.
"""

from __future__ import annotations

import hashlib
import sys
from pathlib import Path

from PySide6.QtCore import QDeadlineTimer, QLockFile, QObject, Qt, QThread, Signal, Slot
from PySide6.QtNetwork import QLocalServer, QLocalSocket
from PySide6.QtWidgets import QWidget

LOCK_NAME = "instance.lock"
RAISE = b"raise\n"
RAISED = b"raised\n"
CONNECT_TIMEOUT_S = 5.0  # the first instance may still be starting: its lock taken, not yet listening
ANSWER_TIMEOUT_S = 15.0  # it answers from its event loop, once its window is built
_RETRY_MS = 100


def server_name(folder: Path) -> str:
    """The local server's name: one per data folder (hence per user), a name a pipe or socket may have."""
    digest = hashlib.sha256(str(folder.resolve()).encode("utf-8")).hexdigest()[:16]
    return f"robotanno-studio-{digest}"


class SingleInstance(QObject):
    """`claim()` decides who is first. The first `listen()`s at once and `show_on_request(window)` once it
    has one: each request of a later start brings the window to the front (`raise_requested` fires, then
    the request is answered), and `release()`s at its end. A later start `ask_to_raise()`s and ends."""

    raise_requested = Signal()

    def __init__(self, folder: Path, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._folder = folder
        self._lock = QLockFile(str(folder / LOCK_NAME))
        # By default a lock older than 30 s counts as stale even while its owner runs; ours lasts the
        # whole session, so only a lock whose process is gone is stale (QLockFile checks the PID).
        self._lock.setStaleLockTime(0)
        self._server: QLocalServer | None = None
        self._window: QWidget | None = None

    @property
    def name(self) -> str:
        return server_name(self._folder)

    def claim(self) -> bool:
        """True where this is the first instance (a lock left by a killed one is taken over); also True
        where the folder cannot hold a lock at all, so that a read-only profile still starts."""
        try:
            self._folder.mkdir(parents=True, exist_ok=True)
        except OSError:
            return True
        if self._lock.tryLock(0):
            return True
        return self._lock.error() != QLockFile.LockError.LockFailedError

    def listen(self) -> bool:
        """Listen for later starts (requests wait for the event loop); False where the server cannot
        listen (later starts then open a window of their own, as before this guard)."""
        server = QLocalServer(self)
        server.setSocketOptions(QLocalServer.SocketOption.UserAccessOption)
        if not server.listen(self.name):
            # A killed first instance leaves its socket file behind (Unix); we hold the lock, so it is dead.
            QLocalServer.removeServer(self.name)
            if not server.listen(self.name):
                return False
        server.newConnection.connect(self._on_connection)
        self._server = server
        return True

    def show_on_request(self, window: QWidget) -> None:
        self._window = window

    def release(self) -> None:
        """Stop listening and give up the lock (the application ends)."""
        if self._server is not None:
            self._server.close()
            self._server = None
        self._lock.unlock()

    def already_running(self, raised: bool) -> str:
        """What a later start says before it ends."""
        if raised:
            return self.tr("RobotAnno Studio is already running: its window was brought to the front.")
        return self.tr(
            "RobotAnno Studio is already running, but it did not answer. Close it (or end it in the Task "
            "Manager) and start again."
        )

    @Slot()
    def _on_connection(self) -> None:
        server = self._server
        while server is not None and server.hasPendingConnections():
            socket = server.nextPendingConnection()
            socket.readyRead.connect(self._on_request)
            socket.disconnected.connect(socket.deleteLater)
            if socket.bytesAvailable():
                self._answer(socket)

    @Slot()
    def _on_request(self) -> None:
        socket = self.sender()
        if isinstance(socket, QLocalSocket):
            self._answer(socket)

    def _answer(self, socket: QLocalSocket) -> None:
        if not socket.canReadLine():
            return
        if bytes(socket.readLine().data()) == RAISE:
            self.bring_to_front()
            socket.write(RAISED)
            socket.flush()
        socket.disconnectFromServer()

    @Slot()
    def bring_to_front(self) -> None:
        window = self._window
        if window is not None:
            state = window.windowState() & ~Qt.WindowState.WindowMinimized
            window.setWindowState(state | Qt.WindowState.WindowActive)
            window.show()
            window.raise_()
            window.activateWindow()
        self.raise_requested.emit()

    def ask_to_raise(
        self, connect_timeout_s: float = CONNECT_TIMEOUT_S, answer_timeout_s: float = ANSWER_TIMEOUT_S
    ) -> bool:
        """From a later start: ask the first instance to show its window; True once it says it did. This
        start has no window yet, so waiting here blocks nothing a user sees."""
        _let_first_take_the_foreground(self._lock)
        socket = QLocalSocket()
        deadline = QDeadlineTimer(int(connect_timeout_s * 1000))
        while True:
            socket.connectToServer(self.name)
            if socket.waitForConnected(_RETRY_MS):
                break
            socket.abort()
            if deadline.hasExpired():
                return False
            QThread.msleep(_RETRY_MS)  # the first has its lock but does not listen yet
        socket.write(RAISE)
        if not socket.waitForBytesWritten(int(answer_timeout_s * 1000)):
            return False
        answer = b""
        deadline = QDeadlineTimer(int(answer_timeout_s * 1000))
        while not answer.endswith(b"\n") and not deadline.hasExpired():
            if socket.waitForReadyRead(max(1, deadline.remainingTime())):
                answer += bytes(socket.readAll().data())
            elif socket.state() is not QLocalSocket.LocalSocketState.ConnectedState:
                break
        socket.abort()
        return answer == RAISED


def _let_first_take_the_foreground(lock: QLockFile) -> None:
    """Windows lets only the foreground program (this start, just launched) bring a window to the front;
    it passes that right to the first instance, whose PID the lock file holds."""
    if sys.platform != "win32":
        return
    info = lock.getLockInfo()
    pid = info[0] if isinstance(info, tuple) and info else 0
    if not isinstance(pid, int) or pid <= 0:
        return
    try:
        import ctypes

        ctypes.windll.user32.AllowSetForegroundWindow(pid)  # type: ignore[attr-defined]
    except (AttributeError, OSError):
        pass
