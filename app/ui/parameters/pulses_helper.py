"""A joint's pulses per revolution worked out from motor steps per turn, driver microsteps and gear ratio."""

from __future__ import annotations

from PySide6.QtCore import Slot
from PySide6.QtGui import QFont, QPalette
from PySide6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QFormLayout,
    QLabel,
    QLineEdit,
    QVBoxLayout,
    QWidget,
)

from app.robot.params.drive_math import pulses_per_revolution
from app.robot.params.value_text import parse_number

DEFAULT_MOTOR_STEPS = "200"  # a 1.8° stepper, the commonest
DEFAULT_MICROSTEPS = "16"
# A product of decimals typed by hand (200 × 16 × 33.3) lands a hair off the whole number it is.
_WHOLE_TOLERANCE = 1e-9


def whole_pulses(value: float) -> int | None:
    """The value as a whole number of pulses, or None where it has a fraction."""
    nearest = round(value)
    return nearest if abs(value - nearest) <= _WHOLE_TOLERANCE * max(1.0, abs(value)) else None


def short_number(value: float) -> str:
    """`102`, `50.5`, `50.0003125`: the shortest text of a value, up to ten digits."""
    return f"{value:.10g}"


class PulsesHelper(QDialog):
    """`joint` is 1…6 (as in `_j#pul`), `current` the file's value (None where unreadable). OK only while the
    three fields give a positive whole number; `result_value()` is that number, else None."""

    def __init__(self, joint: int, current: int | None, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("pulses_helper")
        self.setWindowTitle(self.tr("Pulses per revolution of J{joint}").format(joint=joint))
        self._joint = joint
        self._current = current if current is not None and current > 0 else None
        self._result: int | None = None

        intro = QLabel(
            self.tr(
                "The pulses the controller sends for one turn of the joint: motor steps per turn × driver "
                "microsteps × gear ratio."
            ),
            self,
        )
        intro.setWordWrap(True)

        self.motor_steps = self._number_field(
            DEFAULT_MOTOR_STEPS,
            self.tr("e.g. 200"),
            self.tr("Full steps per motor turn: 200 for a 1.8° motor"),
        )
        self.microsteps = self._number_field(
            DEFAULT_MICROSTEPS, self.tr("e.g. 16"), self.tr("The microstep setting of the driver")
        )
        gear = ""
        if self._current is not None:
            # Prefilled so that the three fields first give the file's value: changing one of them then
            # shows the effect of that change alone.
            gear = short_number(self._current / (float(DEFAULT_MOTOR_STEPS) * float(DEFAULT_MICROSTEPS)))
        self.gear_ratio = self._number_field(
            gear, self.tr("e.g. 50 or 50.5"), self.tr("Motor turns per turn of the joint")
        )
        self.motor_steps.setObjectName("motor_steps")
        self.microsteps.setObjectName("microsteps")
        self.gear_ratio.setObjectName("gear_ratio")

        self.result_label = QLabel(self)
        self.result_label.setObjectName("result")
        bold = QFont(self.result_label.font())
        bold.setBold(True)
        self.result_label.setFont(bold)
        current_text = (
            self.tr("{pulses} pulses/rev").format(pulses=self._current)
            if self._current is not None
            else self.tr("unknown")
        )
        self.current_label = QLabel(current_text, self)
        self.message = QLabel(self)
        self.message.setObjectName("message")
        self.message.setWordWrap(True)

        form = QFormLayout()
        form.addRow(self.tr("Motor steps per turn:"), self.motor_steps)
        form.addRow(self.tr("Driver microsteps:"), self.microsteps)
        form.addRow(self.tr("Gear ratio:"), self.gear_ratio)
        form.addRow(self.tr("Pulses per revolution:"), self.result_label)
        form.addRow(self.tr("In the file now:"), self.current_label)

        self.buttons = QDialogButtonBox(
            QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel, self
        )
        self.buttons.accepted.connect(self.accept)
        self.buttons.rejected.connect(self.reject)

        layout = QVBoxLayout(self)
        layout.addWidget(intro)
        layout.addLayout(form)
        layout.addWidget(self.message)
        layout.addWidget(self.buttons)
        self.setMinimumWidth(400)

        for field in (self.motor_steps, self.microsteps, self.gear_ratio):
            field.textChanged.connect(self._recompute)
        self._recompute()

    def _number_field(self, text: str, placeholder: str, tip: str) -> QLineEdit:
        field = QLineEdit(text, self)
        field.setPlaceholderText(placeholder)
        field.setToolTip(tip)
        return field

    @property
    def ok_button(self):
        return self.buttons.button(QDialogButtonBox.StandardButton.Ok)

    def result_value(self) -> int | None:
        return self._result

    def problem_text(self) -> str:
        """Why OK is disabled ("" while it is enabled)."""
        return "" if self._result is not None else self.message.text()

    @Slot()
    def _recompute(self) -> None:
        self._result = None
        numbers: list[float] = []
        names = (self.tr("motor steps per turn"), self.tr("driver microsteps"), self.tr("gear ratio"))
        for field, name in zip((self.motor_steps, self.microsteps, self.gear_ratio), names, strict=True):
            text = field.text().strip()
            value = parse_number(text)
            if not text:
                return self._show(None, self.tr("Enter the {name}.").format(name=name))
            if value is None or value <= 0:
                message = self.tr("The {name} must be a number above zero, not “{text}”.")
                return self._show(None, message.format(name=name, text=text))
            numbers.append(value)
        try:
            pulses = pulses_per_revolution(*numbers)
        except ValueError as error:  # not reached past the checks above: the function's own word then
            return self._show(None, str(error))
        product = " × ".join(short_number(n) for n in numbers)
        whole = whole_pulses(pulses)
        if whole is None:
            message = self.tr(
                "Pulses per revolution must be whole: {product} = {pulses}. Choose microsteps that give a "
                "whole number with this gear ratio."
            )
            return self._show(
                short_number(pulses), message.format(product=product, pulses=short_number(pulses))
            )
        self._result = whole
        if whole == self._current:
            note = self.tr("{product} = {pulses}, the same as in the file.")
        else:
            note = self.tr("{product} = {pulses}.")
        return self._show(str(whole), note.format(product=product, pulses=whole), problem=False)

    def _show(self, pulses: str | None, message: str, problem: bool = True) -> None:
        self.result_label.setText(self.tr("{pulses} pulses/rev").format(pulses=pulses) if pulses else "—")
        self.message.setText(message)
        red = "#c62828" if self.palette().color(QPalette.ColorRole.Window).lightness() >= 128 else "#ef5350"
        self.message.setStyleSheet(f"color: {red};" if problem else "")
        self.ok_button.setEnabled(self._result is not None)
