"""The simulated arm as the program interpreter sees it (app.program.machine.ProgramMachine), and the
interpreter's requests carried out on it: moves, waits, seeks."""

from __future__ import annotations

from collections.abc import Callable, MutableMapping, MutableSequence, Sequence

from app.device import conventions
from app.device.simulator.commands import CartesianCode, Setting
from app.device.simulator.homing import HomeSeek, SeekOutcome
from app.device.simulator.machine import Machine
from app.device.simulator.motion import Activity
from app.program import actions as act
from app.program.instructions import Axis, Motion, SettingName
from app.program.parsed import Program
from app.robot.kinematics.base import Pose

_SETTINGS = {
    SettingName.VE: Setting.VE, SettingName.AC: Setting.AC, SettingName.DE: Setting.DE,
    SettingName.VPP: Setting.VPP, SettingName.VP: Setting.VP, SettingName.H0: Setting.H0,
    SettingName.RCM: Setting.RCM, SettingName.GCM: Setting.GCM, SettingName.UNIT: Setting.UNIT,
}  # fmt: skip
_CARTESIAN = {
    Motion.CARTESIAN_PTP: CartesianCode.G20, Motion.CARTESIAN_LINE: CartesianCode.G21,
    Motion.CARTESIAN_PTP_DIRECT: CartesianCode.G40, Motion.CARTESIAN_LINE_SMOOTH: CartesianCode.G41,
}  # fmt: skip
ENCODING = conventions.WIRE_ENCODING_DEFAULT


def wire_text(text: str) -> bytes:
    return text.encode(ENCODING, errors="replace")


class SimProgramMachine:
    """`send` puts a line (without CR LF) on the serial port; `run_file(n)` is what slot T_n holds;
    `now()` the controller's time in seconds."""

    def __init__(
        self,
        machine: Machine,
        send: Callable[[bytes], None],
        run_file: Callable[[int], Program | None],
        now: Callable[[], float],
    ) -> None:
        self._m = machine
        self._send = send
        self._run_file = run_file
        self._now = now

    # --- ProgramMachine -----------------------------------------------------------------------
    @property
    def registers(self) -> MutableSequence[int | float]:
        return self._m.registers.values

    @property
    def memory(self) -> MutableMapping[int, int | float]:
        return self._m.memory

    def echo(self, text: str) -> None:
        if self._m.settings.rcm == 1:
            self._send(wire_text(text))

    def print_value(self, register: int, value: int | float, floating: bool) -> None:
        if floating:
            self._send(wire_text(conventions.format_printf(register, float(value))))
        else:
            self._send(wire_text(conventions.format_print(register, int(value))))

    def report_memory(self, address: int, value: int | float) -> None:
        self._send(wire_text(conventions.format_value(f"U{address}", value)))

    def copyright(self) -> None:
        self._send(wire_text(conventions.COPYRIGHT_TEXT))

    def send_com2(self, data: str | int) -> None:
        self._m.com2.append(bytes([data]) if isinstance(data, int) else wire_text(data) + conventions.EOL)

    def encoder_command(self, text: str) -> None:
        """[convention] No absolute encoders are simulated: passed over."""

    def set_output(self, port: int, high: bool) -> None:
        self._m.pins.outputs[port] = high

    def input_levels(self) -> Sequence[bool]:
        return self._m.port_levels()

    def output_levels(self) -> Sequence[bool]:
        return self._m.pins.outputs

    def clock_values(self) -> tuple[int, int, int, int]:
        """[convention] V176–V179: hours, minutes, seconds, milliseconds of the controller's time since
        power-on (the vendor does not say what the four values are)."""
        ms = int(self._now() * 1000.0)
        return ms // 3_600_000 % 24, ms // 60_000 % 60, ms // 1000 % 60, ms % 1000

    def apply_setting(self, name: SettingName, value: float) -> bool:
        return self._m.apply_setting(_SETTINGS[name], value)

    def calibrate_joint(self, joint: int, value: float) -> bool:
        """`G07 P J#=n`: joint #'s position counter to n pulses, as `P J#=n` does in debug mode."""
        self._m.set_counter(joint, round(value))
        return True

    def run_file(self, slot: int) -> Program | None:
        return self._run_file(slot)

    # --- carrying out requests ----------------------------------------------------------------
    def perform(self, action: act.Action, quote: bytes) -> tuple[Activity | None, bool]:
        """The activity that carries out `action`, and whether it was refused (answered already: `ERR
        SERVO OFF`, `ALM LIMIT …`, or `ERR <quote>` for a target out of reach)."""
        m = self._m
        activity: Activity | None
        match action:
            case act.MoveJoints(goals=goals):
                angles = list(m.joints_deg)
                for g in goals:
                    angles[g.joint - 1] = angles[g.joint - 1] + g.value if g.relative else g.value
                activity = m.move_joints(angles)
            case act.MoveCartesian(motion=motion, goals=goals):
                if not m.cartesian_available:
                    self._send(conventions.ERR_PREFIX.encode("ascii") + quote)
                    return None, True
                pose = self._pose(goals)
                activity = m.move_cartesian(_CARTESIAN[motion], pose, quote)
            case act.MoveArc(second=second, third=third, degrees=degrees):
                activity = m.move_arc(second, third, degrees, quote)
            case act.WaitTime(seconds=seconds):
                return m.wait(seconds), False
            case act.WaitForInput(port=port, high=high):
                return m.wait_for_input(port, high), False
            case act.SeekHome(joint=joint, direction=direction, until_high=until_high):
                activity = m.seek_home(joint, direction, until_high)
            case _:
                return None, False
        return activity, activity is None

    def _pose(self, goals: tuple[act.AxisGoal, ...]) -> Pose:
        values = {g.axis: g.value for g in goals}
        if any(g.relative for g in goals) or Axis.D not in values:
            here = self._m.pose
            base = {Axis.X: here.x, Axis.Y: here.y, Axis.Z: here.z, Axis.A: here.a, Axis.B: here.b,
                    Axis.C: here.c, Axis.D: here.d}  # fmt: skip
            for g in goals:
                values[g.axis] = base[g.axis] + g.value if g.relative else g.value
            values.setdefault(Axis.D, 0.0)
        return Pose(values[Axis.X], values[Axis.Y], values[Axis.Z], values[Axis.A], values[Axis.B],
                    values[Axis.C], values[Axis.D])  # fmt: skip


def seek_failed(activity: Activity) -> str | None:
    """The alarm of a HOME seek that ended without finding its sensor (None: anything else). A seek
    stopped at a soft limit has reported `ALM LIMIT J#±` already."""
    if isinstance(activity, HomeSeek):
        if activity.outcome is SeekOutcome.NOT_FOUND:
            return f"{conventions.ALM_PREFIX}HOME J{activity.joint}"
        if activity.outcome is SeekOutcome.LIMIT:
            return ""
    return None
