"""The session's commands that move or stop the arm with no reply expected: debug-mode lines (protocol.md
section 3), queued, or ahead of everything queued where they stop motion; pause and continue of run mode."""

from __future__ import annotations

from collections.abc import Mapping

from app.device import protocol
from app.device.link import Link, Origin
from app.device.messages import ControlByte, Mode
from app.robot.kinematics.base import CartesianAxis, Pose


class MotionCommands:
    """Mixed into `Session`, which provides `send` (queries in the bytes counted), `_link` and `_mode`."""

    _link: Link | None
    _mode: Mode | None

    def send(self, data: bytes, origin: Origin = Origin.USER) -> int | None:
        raise NotImplementedError

    def send_control(self, byte: ControlByte, origin: Origin = Origin.USER) -> int | None:
        return self.send(protocol.control(byte), origin)

    def jog(self, joint: int, direction: protocol.JogDirection) -> None:
        self.send(protocol.jog(joint, direction), Origin.JOG)

    def jog_stop(self, joint: int) -> None:
        """`J#0` ahead of anything queued: a stop never waits behind other lines."""
        link = self._link
        if link is not None:
            link.send_urgent(protocol.jog(joint, protocol.JogDirection.STOP), Origin.JOG)

    def stop_motion(self) -> None:
        """`0`: stop all motion (debug mode: the controller then reports the position)."""
        link = self._link
        if link is not None:
            link.send_urgent(protocol.stop_line(), Origin.JOG)

    def cartesian_jog(self, axis: CartesianAxis, direction: protocol.JogDirection) -> None:
        self.send(protocol.cartesian_jog(axis, direction), Origin.JOG)

    def swing(self, joint: int, positive: bool) -> None:
        self.send(protocol.swing(joint, positive), Origin.JOG)

    def move_joints(self, angles: Mapping[int, float], relative: bool = False) -> None:
        self.send(protocol.move_joints(angles, relative=relative), Origin.JOG)

    def move_linear(self, pose: Pose) -> None:
        """`G21`: the TCP on a straight line from where the arm stands (or will, after the moves queued)."""
        self.send(protocol.move_linear(pose), Origin.JOG)

    def set_value(self, name: str, value: int) -> None:
        self.send(protocol.set_value(name, value), Origin.USER)

    def servo(self, on: bool) -> None:
        self.send(protocol.servo(on))

    def brake_released(self, released: bool) -> None:
        self.send(protocol.brake_released(released))

    def clear_alarm(self) -> None:
        self.send(protocol.clear_alarm())

    def clear_position(self) -> None:
        self.send(protocol.clear_position())

    def pause(self) -> None:
        """Pause run or homing mode (0x30); `resume` continues."""
        link = self._link
        if link is not None:
            link.send_urgent(protocol.control(ControlByte.STOP), Origin.USER)

    def resume(self) -> None:
        if self._mode in (Mode.RUN, Mode.HOMING):
            self.send_control(ControlByte(self._mode.value))
