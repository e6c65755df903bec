"""Acting on one debug command (protocol.md section 3); program lines go to the program runner.

The controller hands every complete line of debug mode that `commands.parse_debug_line` reads to
`DebugExecutor`, in order behind the move in progress; queries, jogs and `J#0` as they arrive, also
during a move (and queries in run and homing mode too)."""

from __future__ import annotations

from collections.abc import Callable

from app.device import conventions
from app.device.simulator import commands as c
from app.device.simulator.machine import Machine
from app.device.simulator.motion import Activity


class DebugExecutor:
    def __init__(self, machine: Machine, send: Callable[[bytes], None]) -> None:
        self._m = machine
        self._send = send

    def execute(self, command: c.DebugCommand, line: bytes) -> Activity | None:
        """Act on `command` read from `line` (without its CR LF); return what the next line must wait for."""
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
                    self._send(conventions.ERR_PREFIX.encode("ascii") + line + conventions.EOL)
            case c.SetSpeed(which, value):
                m.set_speed(which, value)
            case c.SetPulsesPerRev(joint, pulses):
                m.set_pulses_per_rev(joint, pulses)
            case c.SetCounter(joint, pulses):
                m.set_counter(joint, pulses)
            case c.Query(name):
                self._send(m.query(name).encode("ascii") + conventions.EOL)
        return None
