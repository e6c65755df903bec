"""Acting on one line from the serial port: the seam where a later program interpreter plugs in.

The controller hands every complete line of debug, homing and run mode to a `LineExecutor` and waits for
the activity it returns before it hands over the next one."""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

from app.device import conventions
from app.device.messages import Mode
from app.device.simulator import commands as c
from app.device.simulator.machine import Machine
from app.device.simulator.motion import Activity
from app.robot.kinematics.base import Pose


class LineExecutor(Protocol):
    def execute(self, line: bytes, mode: Mode) -> Activity | None:
        """Act on `line` (without its CR LF) in `mode`; return what the next line must wait for."""
        ...


class SerialLineExecutor:
    """Debug commands in debug mode, and the program lines that need no program (commands.py) in every
    mode that takes lines. A line it cannot act on is answered `ERR <the line>`."""

    def __init__(self, machine: Machine, send: Callable[[bytes], None]) -> None:
        self._m = machine
        self._send = send

    def _reply(self, text: str) -> None:
        self._send(text.encode("ascii") + conventions.EOL)

    def _refuse(self, line: bytes) -> None:
        self._send(conventions.ERR_PREFIX.encode("ascii") + line + conventions.EOL)

    def execute(self, line: bytes, mode: Mode) -> Activity | None:
        command = c.parse_debug_line(line) if mode is Mode.DEBUG else c.parse_program_line(line)
        m = self._m
        match command:
            case c.Servo(on):
                m.set_servo(on)
            case c.Brake(released):
                m.settings.brake_released = released
            case c.ClearCounters():
                m.clear_counters()
            case c.ClearDriveAlarms():
                m.pins.clear_drive_alarms()
            case c.Jog(joint, direction):
                m.jog(joint, direction)
            case c.JogStop(joint):
                m.stop_joint(joint)
            case c.Swing(joint, side):
                m.swing(joint, side)
            case c.CartesianJog(axis, direction):
                if not m.cartesian_jog(axis, direction):
                    self._refuse(line)
            case c.SetSpeed(which, value):
                m.set_speed(which, value)
            case c.SetPulsesPerRev(joint, pulses):
                m.set_pulses_per_rev(joint, pulses)
            case c.SetCounter(joint, pulses):
                m.set_counter(joint, pulses)
            case c.Query(name):
                self._reply(m.query(name))
            case c.JointMove(_, targets):
                return self._joint_move(targets)
            case c.CartesianMove(code, values):
                if not m.cartesian_available:
                    self._refuse(line)
                    return None
                v = {k: m.value_of(op) for k, op in values}
                pose = Pose(v["X"], v["Y"], v["Z"], v["A"], v["B"], v["C"], v.get("D", 0.0))
                return m.move_cartesian(code, pose, line)
            case c.WaitTime(operand):
                return m.wait(max(m.value_of(operand), 0.0) / 1000.0)
            case c.SetSetting(setting, operand):
                if not m.apply_setting(setting, m.value_of(operand)):
                    self._refuse(line)
            case c.Copyright():
                self._reply(conventions.COPYRIGHT_TEXT)
            case _:
                self._refuse(line)
        return None

    def _joint_move(self, targets: tuple[c.JointTarget, ...]) -> Activity | None:
        m = self._m
        angles = list(m.joints_deg)
        for t in targets:
            value = m.value_of(t.operand)
            angles[t.joint - 1] = angles[t.joint - 1] + value if t.relative else value
        return m.move_joints(angles)
