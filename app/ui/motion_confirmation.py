"""Asking before reset, run or homing move the arm; "don't ask again" lasts until the link closes."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from enum import Enum, auto

from PySide6.QtCore import QCoreApplication
from PySide6.QtWidgets import QCheckBox, QMessageBox, QWidget

from app.device.events import SessionState
from app.device.messages import Mode
from app.widgets.mode_buttons import mode_name

# Entering one of these starts motion by itself: reset drives every joint to 0°, run starts T_0, homing oq.
MOVING_MODES: frozenset[Mode] = frozenset({Mode.RESET, Mode.RUN, Mode.HOMING})


class Answer(Enum):
    CANCEL = auto()
    YES = auto()
    YES_UNTIL_DISCONNECT = auto()  # and do not ask about this mode again on this connection


@dataclass(frozen=True, slots=True)
class MotionQuestion:
    mode: Mode
    title: str
    text: str


def _angles(degrees: Sequence[float | None]) -> str:
    if all(d is None for d in degrees):
        return QCoreApplication.translate("MotionConfirmation", "The current joint angles are not known.")
    joints = "  ".join(f"J{j} {'?' if d is None else f'{d:.1f}'}°" for j, d in enumerate(degrees, start=1))
    return QCoreApplication.translate("MotionConfirmation", "Now: {angles}").format(angles=joints)


def _what_moves(mode: Mode, degrees: Sequence[float | None], run_program: str | None) -> str:
    if mode is Mode.RESET:
        reset = QCoreApplication.translate(
            "MotionConfirmation", "Reset drives every joint to 0°, from where it stands now."
        )
        return f"{reset}\n{_angles(degrees)}"
    if mode is Mode.RUN:
        program = (
            QCoreApplication.translate("MotionConfirmation", "the program in slot T_0")
            if run_program is None
            else QCoreApplication.translate("MotionConfirmation", "the program “{name}” in slot T_0").format(
                name=run_program
            )
        )
        text = QCoreApplication.translate(
            "MotionConfirmation", "Run starts {program} and repeats it from its first line until stopped."
        )
        return text.format(program=program)
    if mode is Mode.HOMING:
        return QCoreApplication.translate(
            "MotionConfirmation",
            "Homing runs the homing file oq: the arm moves as that file says, then it idles by itself.",
        )
    raise ValueError(f"{mode} does not move the arm by itself")


def _not_homed() -> str:
    return QCoreApplication.translate(
        "MotionConfirmation",
        "Warning: the positions are not homed (the controller was soft-reset and its counters restarted "
        "wherever the arm stood): the angles it drives to are not where they should be. Run homing first.",
    )


def motion_question(
    mode: Mode, degrees: Sequence[float | None], run_program: str | None, not_homed: bool = False
) -> MotionQuestion:
    """What will move, for a mode of MOVING_MODES: `degrees` are J1…J6 now (None: not reported),
    `run_program` the name of the program in T_0 where known; `not_homed` after a soft reset."""
    if mode is Mode.RESET:
        stop = QCoreApplication.translate(
            "MotionConfirmation",
            "The vendor documents no stop of reset mode: Esc or the red EMERGENCY STOP button sends the "
            "stops, and only a soft reset (0x18, where enabled) or the controller's own emergency stop is "
            "sure to end it.",
        )
    else:
        stop = QCoreApplication.translate(
            "MotionConfirmation", "Once it moves, Esc or the red EMERGENCY STOP button stops the arm."
        )
    path = QCoreApplication.translate("MotionConfirmation", "Is the arm's whole path clear?")
    title = QCoreApplication.translate("MotionConfirmation", "{mode} mode: the arm will move").format(
        mode=mode_name(mode)
    )
    parts = [_what_moves(mode, degrees, run_program), stop, path]
    if not_homed and mode is not Mode.HOMING:
        parts.insert(0, _not_homed())
    return MotionQuestion(mode, title, "\n\n".join(parts))


def ask(parent: QWidget, question: MotionQuestion) -> Answer:
    """The dialog: Yes or Cancel (the default, also Esc), with a "don't ask again until I disconnect" box."""
    box = QMessageBox(QMessageBox.Icon.Warning, question.title, question.text, parent=parent)
    box.setObjectName("motion_confirmation")
    box.setStandardButtons(QMessageBox.StandardButton.Yes | QMessageBox.StandardButton.Cancel)
    box.setDefaultButton(QMessageBox.StandardButton.Cancel)
    box.setEscapeButton(QMessageBox.StandardButton.Cancel)
    again = QCheckBox(
        QCoreApplication.translate("MotionConfirmation", "Don't ask again until I disconnect"), box
    )
    box.setCheckBox(again)
    box.exec()
    if box.clickedButton() is not box.button(QMessageBox.StandardButton.Yes):
        return Answer.CANCEL
    return Answer.YES_UNTIL_DISCONNECT if again.isChecked() else Answer.YES


class ConnectionMemory:
    """The moving modes the technician said not to ask about again; forgotten whenever the link closes."""

    def __init__(self) -> None:
        self._unasked: set[Mode] = set()
        self.connection = 0  # counts link closures: an answer given across one is void

    def needs_asking(self, mode: Mode) -> bool:
        return mode in MOVING_MODES and mode not in self._unasked

    def remember(self, mode: Mode) -> None:
        self._unasked.add(mode)

    def note_state(self, state: SessionState) -> None:
        if not state.is_open:
            self._unasked.clear()
            self.connection += 1
