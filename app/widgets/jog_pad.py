"""The jog pad: joint and Cartesian jog buttons, step or hold, keyboard keys, swings; it knows no session."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from PySide6.QtCore import QEvent, Qt, Signal, Slot
from PySide6.QtGui import QKeyEvent
from PySide6.QtWidgets import (
    QButtonGroup,
    QCheckBox,
    QComboBox,
    QFrame,
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QPushButton,
    QRadioButton,
    QStyle,
    QTabWidget,
    QVBoxLayout,
    QWidget,
)

from app.robot.kinematics.base import CartesianAxis

STEP_SIZES = (0.1, 1.0, 5.0, 10.0)  # ° for joints and turns, mm for X Y Z
# Keyboard keys of the six rows (J1…J6, or X Y Z A B C on the Cartesian tab): plus key, minus key.
ROW_KEYS: tuple[tuple[Qt.Key, Qt.Key], ...] = (
    (Qt.Key.Key_Q, Qt.Key.Key_A),
    (Qt.Key.Key_W, Qt.Key.Key_S),
    (Qt.Key.Key_E, Qt.Key.Key_D),
    (Qt.Key.Key_R, Qt.Key.Key_F),
    (Qt.Key.Key_T, Qt.Key.Key_G),
    (Qt.Key.Key_Y, Qt.Key.Key_H),
)
CARTESIAN_AXES = tuple(CartesianAxis)


class JogMode(Enum):
    """How a jog button moves the arm (the value is what settings store)."""

    STEP = "step"  # each click moves a bounded step
    HOLD = "hold"  # moves while held


@dataclass(frozen=True, slots=True)
class JogKey:
    """One jog button: a joint (1–6) or a Cartesian axis, and the side (+1 / −1)."""

    target: int | CartesianAxis
    side: int

    @property
    def is_joint(self) -> bool:
        return isinstance(self.target, int)

    @property
    def wire_name(self) -> str:
        """`J1+`, `TX-`: the jog line this button stands for."""
        sign = "+" if self.side > 0 else "-"
        if isinstance(self.target, CartesianAxis):
            return f"T{self.target.value}{sign}"
        return f"J{self.target}{sign}"


def _key_label(key: Qt.Key) -> str:
    return chr(key.value)  # the letter keys' codes are their capital letters


def _shrinkable(button: QPushButton) -> QPushButton:
    """The button may get as narrow as its text: the styles' own minimum (75–80 px a button with text) made
    the pad's five columns wider than the Monitor layout's column, which then scrolled sideways."""
    style = button.style()
    margins = style.pixelMetric(QStyle.PixelMetric.PM_ButtonMargin, None, button)
    margins += 2 * style.pixelMetric(QStyle.PixelMetric.PM_DefaultFrameWidth, None, button)
    button.setMinimumWidth(button.fontMetrics().horizontalAdvance(button.text()) + 2 * margins)
    return button


class JogPad(QWidget):
    """Emits `hold_pressed` / `hold_released` in hold mode, `step_requested` in step mode (mouse or keys)."""

    hold_pressed = Signal(object)  # JogKey
    hold_released = Signal(object)  # JogKey
    step_requested = Signal(object)  # JogKey
    swing_requested = Signal(int, bool)  # joint, positive
    stop_requested = Signal()
    debug_requested = Signal()
    jog_mode_changed = Signal(object)  # JogMode
    step_changed = Signal(float)
    keyboard_toggled = Signal(bool)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        self._buttons: dict[JogKey, QPushButton] = {}
        self._swings: dict[tuple[int, bool], QPushButton] = {}
        self._keys: dict[Qt.Key, tuple[int, int]] = {}  # key -> (row 0…5, side)
        for row, (plus, minus) in enumerate(ROW_KEYS):
            self._keys[plus] = (row, +1)
            self._keys[minus] = (row, -1)
        self._key_down: JogKey | None = None

        # Shown outside debug mode: why nothing jogs, and the way there.
        self.debug_hint = QFrame(self)
        self.debug_hint.setObjectName("debug_hint")
        self.debug_hint.setFrameShape(QFrame.Shape.StyledPanel)
        hint_layout = QVBoxLayout(self.debug_hint)
        self.hint_label = QLabel(self)
        self.hint_label.setWordWrap(True)
        self.debug_button = QPushButton(self.tr("Switch to debug mode"), self)
        self.debug_button.setObjectName("switch_to_debug")
        self.debug_button.clicked.connect(self.debug_requested)
        hint_layout.addWidget(self.hint_label)
        hint_layout.addWidget(self.debug_button)

        self.step_radio = QRadioButton(self.tr("Step"), self)
        self.step_radio.setToolTip(self.tr("Each click moves one step of the chosen size"))
        self.hold_radio = QRadioButton(self.tr("Hold"), self)
        self.hold_radio.setToolTip(
            self.tr("The arm moves while the button (or key) is held and stops when it is released")
        )
        self._mode_group = QButtonGroup(self)
        self._mode_group.addButton(self.step_radio)
        self._mode_group.addButton(self.hold_radio)
        self.step_radio.setChecked(True)
        self.step_radio.toggled.connect(self._on_mode_toggled)
        self.step_size = QComboBox(self)
        self.step_size.setObjectName("step_size")
        for size in STEP_SIZES:
            self.step_size.addItem(self.tr("{size:g} ° / mm").format(size=size), size)
        self.step_size.setCurrentIndex(STEP_SIZES.index(1.0))
        self.step_size.setToolTip(self.tr("Step size: degrees for joints and turns, millimetres for X Y Z"))
        self.step_size.currentIndexChanged.connect(self._on_step_changed)
        mode_row = QHBoxLayout()
        mode_row.addWidget(QLabel(self.tr("Jog:"), self))
        mode_row.addWidget(self.step_radio)
        mode_row.addWidget(self.hold_radio)
        mode_row.addStretch(1)
        mode_row.addWidget(QLabel(self.tr("Step:"), self))
        mode_row.addWidget(self.step_size)

        self.tabs = QTabWidget(self)
        self.tabs.addTab(self._joint_page(), self.tr("Joints"))
        self.tabs.addTab(self._cartesian_page(), self.tr("Cartesian"))
        self.tabs.currentChanged.connect(self._release_key)

        # Short, and the whole of it in the tooltip: one line no wider than the buttons above it.
        self.keyboard = QCheckBox(self.tr("Keyboard jogging"), self)
        self.keyboard.setToolTip(
            self.tr("Keyboard jogging (the keys shown on the buttons, while the pad has focus)")
        )
        self.keyboard.setObjectName("keyboard_jog")
        self.keyboard.toggled.connect(self._on_keyboard_toggled)
        self.stop_button = QPushButton(self.tr("Stop all motion"), self)
        self.stop_button.setObjectName("stop_motion")
        self.stop_button.setToolTip(self.tr("Sends 0: every axis stops"))
        self.stop_button.clicked.connect(self.stop_requested)
        self.message = QLabel(self)
        self.message.setObjectName("jog_message")
        self.message.setWordWrap(True)
        self.message.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)

        layout = QVBoxLayout(self)
        layout.addWidget(self.debug_hint)
        layout.addLayout(mode_row)
        layout.addWidget(self.tabs)
        layout.addWidget(self.keyboard)
        layout.addWidget(self.stop_button)
        layout.addWidget(self.message)
        layout.addStretch(1)
        self._update_tooltips()

    # --- building -------------------------------------------------------------------------------
    def _jog_button(self, key: JogKey, keyboard_key: Qt.Key, text: str) -> QPushButton:
        button = QPushButton(self.tr("{name} ({key})").format(name=text, key=_key_label(keyboard_key)), self)
        button.setObjectName(f"jog_{key.wire_name}")
        button.setMinimumHeight(32)
        button.setAutoRepeat(False)  # one start per press: a held button never repeats
        button.pressed.connect(lambda k=key: self._on_pressed(k))
        button.released.connect(lambda k=key: self._on_released(k))
        button.clicked.connect(lambda _checked=False, k=key: self._on_clicked(k))
        self._buttons[key] = button
        return _shrinkable(button)

    def _joint_page(self) -> QWidget:
        page = QWidget(self)
        grid = QGridLayout(page)
        for row, joint in enumerate(range(1, 7)):
            plus_key, minus_key = ROW_KEYS[row]
            grid.addWidget(QLabel(f"J{joint}", page), row, 0)
            grid.addWidget(self._jog_button(JogKey(joint, -1), minus_key, f"J{joint}−"), row, 1)
            grid.addWidget(self._jog_button(JogKey(joint, +1), plus_key, f"J{joint}+"), row, 2)
            for column, positive in ((3, False), (4, True)):
                swing = QPushButton(f"J{joint}{'>' if positive else '<'}", page)
                swing.setObjectName(f"swing_J{joint}{'>' if positive else '<'}")
                tip = self.tr("Swing J{joint} repeatedly between 0° and {end}° (asks first; Stop ends it)")
                swing.setToolTip(tip.format(joint=joint, end="+90" if positive else "−90"))
                swing.clicked.connect(lambda _c=False, j=joint, p=positive: self.swing_requested.emit(j, p))
                self._swings[(joint, positive)] = swing
                grid.addWidget(_shrinkable(swing), row, column)
        return page

    def _cartesian_page(self) -> QWidget:
        page = QWidget(self)
        grid = QGridLayout(page)
        for row, axis in enumerate(CARTESIAN_AXES):
            plus_key, minus_key = ROW_KEYS[row]
            unit = "mm" if axis.is_linear else "°"
            grid.addWidget(QLabel(f"{axis.value} ({unit})", page), row, 0)
            grid.addWidget(self._jog_button(JogKey(axis, -1), minus_key, f"T{axis.value}−"), row, 1)
            grid.addWidget(self._jog_button(JogKey(axis, +1), plus_key, f"T{axis.value}+"), row, 2)
        return page

    def _update_tooltips(self) -> None:
        hold = self.jog_mode is JogMode.HOLD
        for key, button in self._buttons.items():
            if hold and key.is_joint:
                tip = self.tr("Hold: sends {line} on press and J{joint}0 on release")
                button.setToolTip(tip.format(line=key.wire_name, joint=key.target))
            elif hold:
                tip = self.tr("Hold: sends {line} on press and 0 (stop all motion) on release")
                button.setToolTip(tip.format(line=key.wire_name))
            elif key.is_joint:
                tip = self.tr("Step: moves J{joint} by the step size (a relative G00 move)")
                button.setToolTip(tip.format(joint=key.target))
            else:
                assert isinstance(key.target, CartesianAxis)
                what = (
                    self.tr("moves the tool centre point {sign}{step} mm along {axis}")
                    if key.target.is_linear
                    else self.tr("changes the angle {axis} of the tool by {sign}{step}°")
                )
                text = self.tr(
                    "Step: {what} on a straight line (a G21 move to the target pose). The line is checked "
                    "first, every millimetre or degree, and refused where it leaves the arm's reach, passes "
                    "a joint limit or needs another posture of the arm"
                )
                what = what.format(
                    sign="+" if key.side > 0 else "−", step=f"{self.step:g}", axis=key.target.value
                )
                button.setToolTip(text.format(what=what))

    # --- what the panel reads and sets ----------------------------------------------------------
    def button(self, key: JogKey) -> QPushButton:
        return self._buttons[key]

    def swing_button(self, joint: int, positive: bool) -> QPushButton:
        return self._swings[(joint, positive)]

    @property
    def jog_mode(self) -> JogMode:
        return JogMode.HOLD if self.hold_radio.isChecked() else JogMode.STEP

    def set_jog_mode(self, mode: JogMode) -> None:
        (self.hold_radio if mode is JogMode.HOLD else self.step_radio).setChecked(True)

    @property
    def step(self) -> float:
        return float(self.step_size.currentData())

    def set_step(self, size: float) -> None:
        nearest = min(STEP_SIZES, key=lambda s: abs(s - size))
        self.step_size.setCurrentIndex(STEP_SIZES.index(nearest))

    @property
    def keyboard_enabled(self) -> bool:
        return self.keyboard.isChecked()

    def set_keyboard_enabled(self, on: bool) -> None:
        self.keyboard.setChecked(on)

    def set_jog_available(self, available: bool) -> None:
        """Jog, swing and stop buttons usable (connected, debug mode) or not."""
        for button in (*self._buttons.values(), *self._swings.values(), self.stop_button):
            button.setEnabled(available)
        if not available:
            self._key_down = None

    def show_debug_hint(self, visible: bool, connected: bool) -> None:
        """Why the pad does not jog: not connected, or not in debug mode (with the switch offered)."""
        self.debug_hint.setVisible(visible)
        self.debug_button.setEnabled(connected)
        if connected:
            self.hint_label.setText(
                self.tr("Jogging works in debug mode only. Switch the controller to debug mode to jog.")
            )
        else:
            self.hint_label.setText(
                self.tr("Not connected. Connect to a controller, then switch it to debug mode to jog.")
            )

    def show_message(self, text: str, warning: bool = False) -> None:
        self.message.setText(text)
        self.message.setStyleSheet("color: #b26a00; font-weight: bold;" if warning else "")

    # --- mouse ----------------------------------------------------------------------------------
    def _on_pressed(self, key: JogKey) -> None:
        if self.jog_mode is JogMode.HOLD:
            self.hold_pressed.emit(key)

    def _on_released(self, key: JogKey) -> None:
        if self.jog_mode is JogMode.HOLD:
            self.hold_released.emit(key)

    def _on_clicked(self, key: JogKey) -> None:
        if self.jog_mode is JogMode.STEP:
            self.step_requested.emit(key)

    # --- keyboard -------------------------------------------------------------------------------
    def _key_of(self, event: QKeyEvent) -> JogKey | None:
        if not self.keyboard_enabled or event.modifiers() & ~Qt.KeyboardModifier.KeypadModifier:
            return None
        found = self._keys.get(Qt.Key(event.key()))
        if found is None:
            return None
        row, side = found
        target: int | CartesianAxis = row + 1 if self.tabs.currentIndex() == 0 else CARTESIAN_AXES[row]
        key = JogKey(target, side)
        return key if self._buttons[key].isEnabled() else None

    def keyPressEvent(self, event: QKeyEvent) -> None:
        key = self._key_of(event)
        if key is None:
            super().keyPressEvent(event)
            return
        event.accept()
        if event.isAutoRepeat():
            return  # a held key repeats: never a second start, never a second step
        if self.jog_mode is JogMode.STEP:
            self.step_requested.emit(key)
            return
        self._key_down = key
        self.hold_pressed.emit(key)

    def keyReleaseEvent(self, event: QKeyEvent) -> None:
        key = self._key_of(event)
        if key is None:
            super().keyReleaseEvent(event)
            return
        event.accept()
        if event.isAutoRepeat() or self.jog_mode is not JogMode.HOLD:
            return
        if self._key_down == key:
            self._key_down = None
        self.hold_released.emit(key)

    def event(self, event: QEvent) -> bool:
        # Letters that are shortcuts elsewhere in the window must reach the pad while it jogs by keys.
        if (
            event.type() == QEvent.Type.ShortcutOverride
            and isinstance(event, QKeyEvent)
            and self._key_of(event) is not None
        ):
            event.accept()
            return True
        return super().event(event)

    # --- selections -----------------------------------------------------------------------------
    @Slot(bool)
    def _on_mode_toggled(self, _checked: bool) -> None:
        self._release_key()
        self._update_tooltips()
        self.jog_mode_changed.emit(self.jog_mode)

    @Slot(int)
    def _on_step_changed(self, _index: int) -> None:
        self._update_tooltips()
        self.step_changed.emit(self.step)

    @Slot(bool)
    def _on_keyboard_toggled(self, on: bool) -> None:
        self._release_key()
        if on:
            self.setFocus(Qt.FocusReason.OtherFocusReason)
        self.keyboard_toggled.emit(on)

    @Slot()
    def _release_key(self) -> None:
        """A held key whose meaning changes (tab, mode, keyboard off) is released first."""
        key, self._key_down = self._key_down, None
        if key is not None:
            self.hold_released.emit(key)
