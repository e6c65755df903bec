"""The position readout: J1–J6 in degrees and pulses, X Y Z A B C by forward kinematics, and the teach button.

Where the controller reports a Cartesian teach position itself (GCM=1), it is compared with our forward
kinematics of the same pose: a difference beyond 0.5 mm means the kinematic model needs adapting
(protocol.md section 9).
"""

from __future__ import annotations

import math

from PySide6.QtCore import Qt, QTimer, Signal, Slot
from PySide6.QtGui import QAction
from PySide6.QtWidgets import (
    QComboBox,
    QGridLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QMessageBox,
    QPushButton,
    QToolButton,
    QVBoxLayout,
    QWidget,
)

from app.device.messages import Message, TeachForm, TeachPosition
from app.device.position_trust import PositionTrust
from app.device.positions import POSITION_QUERY_NAMES, JointPositions
from app.ui.context import StudioContext
from app.ui.teach_action import TeachAction

MODEL_TOLERANCE_MM = 0.5
REDRAW_MS = 50  # the readout is redrawn at most 20 times a second
_CARTESIAN = ("X", "Y", "Z", "A", "B", "C")
_NONE = "—"
_AMBER = "#b26a00"


class PositionPanel(QWidget):
    """`line_taught(str)` carries a taught program line; `teach_action` is the QAction (Ctrl+T) for a menu."""

    line_taught = Signal(str)

    def __init__(self, context: StudioContext, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._context = context
        self._positions = context.session.positions
        self._difference_mm: float | None = None  # controller's Cartesian teach position vs our model
        self._redraw = QTimer(self)
        self._redraw.setSingleShot(True)
        self._redraw.setInterval(REDRAW_MS)
        self._redraw.timeout.connect(self._refresh)

        joints = QGroupBox(self.tr("Joints"), self)
        grid = QGridLayout(joints)
        grid.addWidget(QLabel(self.tr("°"), joints), 0, 1, Qt.AlignmentFlag.AlignRight)
        grid.addWidget(QLabel(self.tr("pulses"), joints), 0, 2, Qt.AlignmentFlag.AlignRight)
        self.degrees: list[QLabel] = []
        self.pulses: list[QLabel] = []
        for j in range(1, 7):
            grid.addWidget(QLabel(f"J{j}", joints), j, 0)
            for column, store in ((1, self.degrees), (2, self.pulses)):
                label = QLabel(_NONE, joints)
                label.setAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
                label.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
                label.setMinimumWidth(90)
                grid.addWidget(label, j, column)
                store.append(label)
        # In the header row's empty corner, so that it makes the panel no taller.
        self.not_homed = QLabel(self.tr("Not homed"), joints)
        self.not_homed.setObjectName("not_homed")
        self.not_homed.setStyleSheet(f"color: {_AMBER}; font-weight: bold;")
        self.not_homed.setToolTip(
            self.tr(
                "The controller was soft-reset (0x18): its counters restarted at the power-on angles "
                "wherever the arm stood. Run homing, or confirm that the arm stands at its power-on pose."
            )
        )
        grid.addWidget(self.not_homed, 0, 0)
        tcp = QGroupBox(self.tr("Tool centre point (forward kinematics)"), self)
        tcp_grid = QGridLayout(tcp)
        self.cartesian: dict[str, QLabel] = {}
        for index, name in enumerate(_CARTESIAN):
            unit = "mm" if index < 3 else "°"
            tcp_grid.addWidget(QLabel(f"{name} ({unit})", tcp), index % 3, (index // 3) * 2)
            label = QLabel(_NONE, tcp)
            label.setAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
            label.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
            label.setMinimumWidth(80)
            tcp_grid.addWidget(label, index % 3, (index // 3) * 2 + 1)
            self.cartesian[name] = label
        self.model_check = QLabel(self)
        self.model_check.setObjectName("model_check")
        self.model_check.setWordWrap(True)
        self.read_button = QPushButton(self.tr("Read positions"), self)
        self.read_button.setObjectName("read_positions")
        self.read_button.setToolTip(self.tr("Asks the controller for J1…J6 (P=J1 … P=J6)"))
        self.read_button.clicked.connect(self.read_positions)
        self.power_on_pose = QPushButton(self.tr("Arm is at its power-on pose…"), self)
        self.power_on_pose.setObjectName("power_on_pose")
        self.power_on_pose.clicked.connect(self._confirm_power_on_pose)

        self.teach = TeachAction(context, self)
        self.addAction(self.teach.action)  # the shortcut works while the panel's window is active
        self.teach_button = QToolButton(self)
        self.teach_button.setObjectName("teach_button")
        self.teach_button.setDefaultAction(self.teach.action)
        self.teach_button.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextOnly)
        self.teach_form = QComboBox(self)
        self.teach_form.setObjectName("teach_form")
        self.teach_form.addItem(self.tr("Joint line (G00 J1=… J6=…)"), TeachForm.JOINT)
        self.teach_form.addItem(self.tr("Cartesian line (G20 X= Y= Z= A= B= C= D=)"), TeachForm.CARTESIAN)
        self.teach_form.setCurrentIndex(self.teach_form.findData(self.teach.form))
        self.teach_form.currentIndexChanged.connect(self._on_form)
        self.teach_message = QLabel(self)
        self.teach_message.setObjectName("teach_message")
        self.teach_message.setWordWrap(True)
        self.teach.line_taught.connect(self.line_taught)
        self.teach.line_taught.connect(self._on_taught)
        self.teach.failed.connect(self._on_teach_failed)
        self.teach.action.enabledChanged.connect(self.read_button.setEnabled)  # same rule as teach
        self.teach.action.enabledChanged.connect(self._show_trust)  # `P J#=` needs debug mode too
        teach_row = QHBoxLayout()
        teach_row.addWidget(self.teach_button)
        teach_row.addWidget(self.teach_form, 1)

        layout = QVBoxLayout(self)
        layout.addWidget(joints)
        layout.addWidget(tcp)
        layout.addWidget(self.model_check)
        read_row = QHBoxLayout()
        read_row.addWidget(self.read_button)
        read_row.addWidget(self.power_on_pose)
        layout.addLayout(read_row)
        layout.addLayout(teach_row)
        layout.addWidget(self.teach_message)
        layout.addStretch(1)

        context.bridge.positions_changed.connect(self.show_positions)
        context.bridge.message_received.connect(self._on_message)
        context.bridge.position_trust_changed.connect(self._show_trust)
        context.robot.changed.connect(self._refresh)
        self.read_button.setEnabled(self.teach.available)
        self._show_trust()
        self._refresh()

    @property
    def teach_action(self) -> QAction:
        return self.teach.action

    # --- readout --------------------------------------------------------------------------------
    @Slot(object)
    def show_positions(self, positions: JointPositions) -> None:
        # One report per joint arrives (60 a second while polling): the labels follow at their own rate.
        self._positions = positions
        if not self._redraw.isActive():
            self._redraw.start()

    @Slot()
    def _refresh(self) -> None:
        params = self._context.robot.parameters
        degrees = self._positions.degrees(params)
        for j in range(6):
            pulses = self._positions.pulses[j]
            self.pulses[j].setText(_NONE if pulses is None else str(pulses))
            self.degrees[j].setText(_NONE if degrees[j] is None else f"{degrees[j]:.3f}")
        if all(d is not None for d in degrees):
            pose = self._context.robot.kinematics.fk([float(d) for d in degrees if d is not None])
            for name, value in zip(_CARTESIAN, pose.as_tuple(), strict=True):
                self.cartesian[name].setText(f"{value:.3f}")
        else:
            for label in self.cartesian.values():
                label.setText(_NONE)

    @Slot()
    def read_positions(self) -> None:
        if self.teach.available:
            for name in POSITION_QUERY_NAMES:
                self._context.session.query(name)

    # --- not homed ------------------------------------------------------------------------------
    @Slot(object)
    def _show_trust(self, _changed: object = None) -> None:
        not_homed = self._context.session.position_trust is PositionTrust.NOT_HOMED
        self.not_homed.setVisible(not_homed)
        self.power_on_pose.setVisible(not_homed)
        self.power_on_pose.setEnabled(self.teach.available)
        self.power_on_pose.setToolTip(
            self.tr("Sets the joint counters to the power-on angles (P J1=… P J6=…) and trusts them again")
            if self.teach.available
            else self.tr("Only in debug mode: switch to Debug first.")
        )
        for label in self.degrees:
            label.setStyleSheet(f"color: {_AMBER};" if not_homed else "")

    def confirm_power_on_pose(self) -> bool:
        """Asks the technician; tests replace it on the instance."""
        params = self._context.robot.parameters
        pose = ", ".join(f"J{j} {angle:g}°" for j, angle in enumerate(params.power_on_angles, start=1))
        answer = QMessageBox.question(
            self,
            self.tr("Arm at its power-on pose"),
            self.tr(
                "Does the arm stand exactly at its power-on pose ({pose})? The joint counters are then set "
                "to these angles, and Cartesian jogs and teaching are allowed again. If unsure, run homing "
                "instead."
            ).format(pose=pose),
            QMessageBox.StandardButton.Yes | QMessageBox.StandardButton.No,
            QMessageBox.StandardButton.No,
        )
        return answer == QMessageBox.StandardButton.Yes

    @Slot()
    def _confirm_power_on_pose(self) -> None:
        if self.teach.available and self.confirm_power_on_pose():
            self._context.session.confirm_power_on_pose()

    # --- the controller's own Cartesian position ------------------------------------------------
    @Slot(object)
    def _on_message(self, message: Message) -> None:
        if isinstance(message, TeachPosition) and message.form is TeachForm.CARTESIAN:
            self.compare_with_model(message)

    def compare_with_model(self, position: TeachPosition) -> None:
        degrees = self._context.session.positions.degrees(self._context.robot.parameters)
        self._difference_mm = None
        if any(d is None for d in degrees):
            self.model_check.setText(
                self.tr("The controller reported X Y Z; the joints are not known: our model is not checked.")
            )
            self.model_check.setStyleSheet("")
            return
        pose = self._context.robot.kinematics.fk([float(d) for d in degrees if d is not None])
        x, y, z = position.values[:3]
        distance = math.dist((x, y, z), (pose.x, pose.y, pose.z))
        self._difference_mm = distance
        if distance > MODEL_TOLERANCE_MM:
            text = self.tr(
                "Warning: the controller's Cartesian position differs from our forward kinematics by "
                "{distance} mm (controller X={cx} Y={cy} Z={cz}, ours X={ox} Y={oy} Z={oz}). The kinematic "
                "model may need adapting to this arm (protocol.md section 9)."
            )
            self.model_check.setText(
                text.format(
                    distance=f"{distance:.3f}",
                    cx=f"{x:.3f}", cy=f"{y:.3f}", cz=f"{z:.3f}",
                    ox=f"{pose.x:.3f}", oy=f"{pose.y:.3f}", oz=f"{pose.z:.3f}",
                )
            )  # fmt: skip
            self.model_check.setStyleSheet("color: #b26a00; font-weight: bold;")
        else:
            text = self.tr("The controller's Cartesian position matches our model ({distance} mm)")
            self.model_check.setText(text.format(distance=f"{distance:.3f}"))
            self.model_check.setStyleSheet("color: #2e7d32;")

    @property
    def model_mismatch(self) -> bool:
        """Whether the last Cartesian position of the controller differed from our model beyond 0.5 mm."""
        return self._difference_mm is not None and self._difference_mm > MODEL_TOLERANCE_MM

    # --- teach ----------------------------------------------------------------------------------
    @Slot(int)
    def _on_form(self, _index: int) -> None:
        form = self.teach_form.currentData()
        if isinstance(form, TeachForm):
            self.teach.set_form(form)

    @Slot(str)
    def _on_taught(self, line: str) -> None:
        self.teach_message.setText(self.tr("Taught: {line}").format(line=line))
        self.teach_message.setStyleSheet("")

    @Slot(str)
    def _on_teach_failed(self, text: str) -> None:
        self.teach_message.setText(text)
        self.teach_message.setStyleSheet("color: #b00020;")
