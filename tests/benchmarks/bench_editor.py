"""Benchmarks of the program editor: opening a 10,000-line program, and a keystroke to its repaint."""

from __future__ import annotations

import functools
import statistics
import sys
import time

from bench_program import taught_program
from harness import benchmark
from PySide6.QtCore import QEvent, QEventLoop, QObject, Qt, QTimer
from PySide6.QtGui import QTextCursor
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QApplication

from app.editor.live_check import DEBOUNCE_MS, CheckResult
from app.editor.program_editor import ProgramEditor
from app.robot.params.document import vendor_parameters

LINES = 10_000
OPENS = 5
TYPED = "G00 J1=12.5 J2=-30\n"  # what a technician types, line end included
BURSTS = 24
BURST = 8  # keystrokes per burst
KEY_GAP_MS = 40  # between keystrokes of a burst (a fast typist)
# The pauses between bursts let the check start (DEBOUNCE_MS after the last key was handled). After a
# short one the next burst's first key is pressed while the check runs: once the check has run (on the
# GUI thread nothing else can), the key is taken as due at a point of its run (MEET_AT: a share of its
# time) and handled at once, as Qt would handle a key queued meanwhile. After a long one it is due well
# after the check delivered its findings.
PAUSES_MS = (DEBOUNCE_MS + 40, DEBOUNCE_MS + 400)
MEET_AT = (0.0, 0.25, 0.5, 0.75)


def _application() -> QApplication:
    app = QApplication.instance()
    return app if isinstance(app, QApplication) else QApplication([])


def _wait(predicate, timeout_s: float = 30.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not predicate():
        if time.monotonic() > deadline:
            raise RuntimeError("timed out")
        QTest.qWait(5)


class _Painted(QObject):
    """Notes that a widget got a paint event (the paint is done when the event loop turn ends)."""

    def __init__(self, widget) -> None:
        super().__init__(widget)
        self.painted = False
        widget.installEventFilter(self)

    def eventFilter(self, watched, event) -> bool:
        if event.type() == QEvent.Type.Paint:
            self.painted = True
        return False


def _open(text: str) -> tuple[ProgramEditor, float, float]:
    """A shown editor with `text`; the milliseconds from the call to the first screen painted coloured, and
    to every line coloured."""
    t0 = time.perf_counter()
    editor = ProgramEditor()
    editor.resize(900, 700)
    painted = _Painted(editor.view.viewport())
    editor.set_text(text)
    editor.show()
    document = editor.view.document()
    first = document.firstBlock()
    last = document.lastBlock()
    while not last.text().startswith("G"):  # the last line the highlighter colours (an instruction)
        last = last.previous()
    deadline = time.monotonic() + 30
    first_ms = None
    # The first screen is coloured with the text and painted at the first turns of the event loop; the rest
    # is coloured in slices after that paint. The first screen counts once a turn that painted it ends.
    while not last.layout().formats():
        if time.monotonic() > deadline:
            raise RuntimeError("the last line was never highlighted")
        QApplication.processEvents(QEventLoop.ProcessEventsFlag.AllEvents, 5)
        if first_ms is None and painted.painted and first.layout().formats():
            first_ms = (time.perf_counter() - t0) * 1000
    total_ms = (time.perf_counter() - t0) * 1000
    return editor, first_ms if first_ms is not None else total_ms, total_ms


@functools.cache
def _opens() -> tuple[float, float]:
    """Medians (ms) of opening a 10,000-line taught program in a new editor: to the first screen coloured
    and painted, and to every line coloured."""
    _application()
    text = taught_program(LINES)
    firsts, totals = [], []
    for _ in range(OPENS):
        editor, first_ms, total_ms = _open(text)
        firsts.append(first_ms)
        totals.append(total_ms)
        # Its first check (on the worker, once the colouring is done) would run into the next opening.
        _wait(lambda shown=editor: shown.live_check.current)
        editor.close()
        editor.deleteLater()
        QApplication.processEvents()
    return statistics.median(firsts), statistics.median(totals)


@benchmark("editor_open_10k_ms", "ms", "< 500")
def editor_open_10k_ms() -> float:
    """Median of opening a 10,000-line program until every line is highlighted."""
    return _opens()[1]


@benchmark("editor_first_screen_ms", "ms", "< 100")
def editor_first_screen_ms() -> float:
    """Median of opening a 10,000-line program until its first screen is painted highlighted."""
    return _opens()[0]


@functools.cache
def _keystrokes() -> tuple[float, float]:
    """Median and 99th percentile (ms) of a keystroke to the repaint of what it changed, on a 10,000-line
    program with the live check on (the vendor's parameters: limit and reach checks too). Each key is
    due at a set time; its latency runs from then, so a GUI thread held up (by the check, by its
    results, or by a worker holding the interpreter) counts."""
    _application()
    editor, _, _ = _open(taught_program(LINES))
    editor.set_parameters(vendor_parameters())
    _wait(lambda: editor.live_check.current)
    view = editor.view
    view.go_to_line(LINES // 2)
    view.moveCursor(QTextCursor.MoveOperation.EndOfLine)
    view.activateWindow()
    view.setFocus()
    samples: list[float] = []
    checks: list[tuple[float, float]] = []  # when each check delivered while typing ran: start, end
    met: set[int] = set()  # keystrokes due while a check ran (on the worker, or on the GUI thread)

    def count(result: CheckResult) -> None:
        end = time.perf_counter()
        start = end - result.seconds
        checks.append((start, end))
        i = state["next"]
        if 0 < i < len(keys) and i % BURST == 0 and (i // BURST) % 2 == 1 and due[i] > end:
            due[i] = start + (end - start) * MEET_AT[i // BURST // 2 % len(MEET_AT)]
            timer.start(0)

    editor.live_check.checked.connect(count)
    keys = [c for _ in range(BURSTS * BURST // len(TYPED) + 1) for c in TYPED][: BURSTS * BURST]
    due = [0.0] * len(keys)
    due[0] = time.perf_counter() + 0.05
    loop = QEventLoop()
    state = {"next": 0}
    timer = QTimer()
    timer.setTimerType(Qt.TimerType.PreciseTimer)
    timer.setSingleShot(True)

    def press() -> None:
        i = state["next"]
        if editor.live_check.running:
            met.add(i)
        key = keys[i]
        if key == "\n":
            QTest.keyClick(view, Qt.Key.Key_Return)
        else:
            QTest.keyClick(view, key)
        # Qt paints what the key changed (its dirty region) from the event loop; whatever else is due
        # then (a check's findings arriving) holds the repaint up just as it would hold up the user.
        QApplication.processEvents()
        handled = time.perf_counter()
        samples.append((handled - due[i]) * 1000)
        state["next"] = i + 1
        if i + 1 == len(keys):
            loop.quit()
            return
        burst = i // BURST
        if (i + 1) % BURST:
            due[i + 1] = due[i] + KEY_GAP_MS / 1000
        else:
            due[i + 1] = handled + PAUSES_MS[burst % 2] / 1000
        timer.start(max(0, round((due[i + 1] - time.perf_counter()) * 1000)))

    timer.timeout.connect(press)
    timer.start(max(0, round((due[0] - time.perf_counter()) * 1000)))
    loop.exec()
    _wait(lambda: editor.live_check.current)
    # Keys due while a check ran, on the worker or on the GUI thread (such a key waits for its end).
    met.update(i for i, d in enumerate(due) if any(start <= d <= end for start, end in checks))
    if len(checks) < BURSTS // 4 or len(met) < BURSTS // 8:
        raise RuntimeError(f"{len(checks)} checks delivered, {len(met)} keystrokes met a check: too few")
    seconds = sorted(end - start for start, end in checks)
    print(
        f"editor_keystroke: {len(samples)} keys, {len(met)} due during a check, {len(checks)} results shown, "
        f"checks took {seconds[len(seconds) // 2] * 1000:.1f} ms median, {seconds[-1] * 1000:.1f} ms at most",
        file=sys.stderr,
    )
    editor.close()
    editor.deleteLater()
    ordered = sorted(samples)
    return statistics.median(ordered), ordered[min(len(ordered) - 1, round(0.99 * (len(ordered) - 1)))]


@benchmark("editor_keystroke_ms", "ms", "< 16")
def editor_keystroke_ms() -> float:
    """Median of a keystroke to its repaint, 10,000 lines, live checking on."""
    return _keystrokes()[0]


@benchmark("editor_keystroke_p99_ms", "ms", "< 33")
def editor_keystroke_p99_ms() -> float:
    """99th percentile of a keystroke to its repaint, 10,000 lines, live checking on."""
    return _keystrokes()[1]
