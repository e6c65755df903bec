"""The simulated arm with the controller's live settings and registers: motion, values, teach output.

Refusals are answered here (`ERR SERVO OFF`, `ALM LIMIT J2+`); modes are the controller's."""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

from app.device import conventions
from app.device.simulator.capture import InputCapture
from app.device.simulator.cartesian import CartesianArm, CartesianJog, make_cartesian_arm
from app.device.simulator.commands import CartesianCode, Setting, Speed
from app.device.simulator.homing import HomeSeek, InputWait
from app.device.simulator.motion import (
    Activity,
    CartesianLimitReached,
    JointJog,
    LimitReached,
    MotionEngine,
    PathMove,
    Swing,
    Wait,
)
from app.device.simulator.registers import IoPins, Registers
from app.program.arc import arc_path
from app.robot.kinematics.base import CartesianAxis, Pose
from app.robot.params.model import DH, JOINTS, RobotParameters

SWING_END_DEG = 90.0
COM2_LOG_MAX = 1000
Reply = Callable[[str | bytes], None]  # text, or raw bytes where a line is echoed


@dataclass
class LiveSettings:
    """What the controller holds in RAM and the parameter file only initialises."""

    ve: float
    ac: float
    de: float
    vpp: float
    vp: float
    rcm: int
    gcm: int
    unit_mm: float = 1.0
    servo_on: bool = True
    brake_released: bool = True

    @classmethod
    def from_parameters(cls, params: RobotParameters) -> LiveSettings:
        return cls(params.ve, params.ac, params.de, params.vpp, params.vp, params.run_code_mode,
                   params.get_code_mode)  # fmt: skip


class Deferred:
    """An activity built from the joint positions at the moment it may start (after what drove the
    joints has come to rest), so that a move never starts from a stale point."""

    def __init__(self, build: Callable[[Sequence[float]], Activity | None]) -> None:
        self._build = build
        self.inner: Activity | None = None
        self._done = False

    @property
    def joints(self) -> frozenset[int]:
        return frozenset(range(JOINTS))

    @property
    def finished(self) -> bool:
        return self._done or (self.inner is not None and self.inner.finished)

    def stop(self) -> None:
        if self.inner is None:
            self._done = True
        else:
            self.inner.stop()

    def halt(self) -> None:
        self._done = True
        if self.inner is not None:
            self.inner.halt()

    def step(self, positions: list[float], dt: float) -> list[LimitReached | CartesianLimitReached]:
        if self._done:
            return []
        if self.inner is None:
            self.inner = self._build(tuple(positions))
            if self.inner is None:
                self._done = True
                return []
        return self.inner.step(positions, dt)

    def remaining(self) -> Deferred:
        """The rest of an interrupted move (the same target), to run on continue."""
        inner = self.inner
        if isinstance(inner, PathMove):
            return Deferred(lambda _positions: inner.remaining())
        return Deferred(self._build)


class Machine:
    def __init__(self, params: RobotParameters, pulses: Sequence[float], reply: Reply) -> None:
        self.params = params
        self.settings = LiveSettings.from_parameters(params)
        self.registers = Registers()
        self.registers.reset(params)
        self.pins = IoPins()
        self.pins.home_positions = list(params.power_on_angles)
        self.capture = InputCapture()
        self.memory: dict[int, int | float] = {}  # G30 memory words by U address (RAM)
        self.com2: deque[bytes] = deque(maxlen=COM2_LOG_MAX)  # what went out on serial port 2, in order
        self.engine = MotionEngine(pulses)
        self._reply = reply
        self._arm: CartesianArm | None = make_cartesian_arm(params)

    # --- positions ----------------------------------------------------------------------------
    @property
    def joints_deg(self) -> tuple[float, ...]:
        return tuple(self.params.pulses_to_degrees(j + 1, p) for j, p in enumerate(self.engine.positions))

    def to_pulses(self, joints_deg: Sequence[float]) -> tuple[float, ...]:
        return tuple(d * self.params.pulses_per_rev[j] / 360.0 for j, d in enumerate(joints_deg))

    @property
    def at_rest(self) -> bool:
        return self.engine.at_rest

    # --- power and parameters -----------------------------------------------------------------
    def power_on(self, params: RobotParameters) -> None:
        """As after a board reset: RAM from the parameter file, counters at the power-on angles."""
        self.engine.halt_all()
        self.params = params
        self.settings = LiveSettings.from_parameters(params)
        self.registers.reset(params)
        self.pins.reset_outputs()
        self.memory.clear()
        self.engine.positions = list(self.to_pulses(params.power_on_angles))
        self._arm = make_cartesian_arm(params)

    def apply_parameters(self, params: RobotParameters) -> None:
        """A parameter file was stored: it takes effect at once, the position counters are kept."""
        self.params = params
        gcm, servo, brake, unit = (self.settings.gcm, self.settings.servo_on, self.settings.brake_released,
                                   self.settings.unit_mm)  # fmt: skip
        self.settings = LiveSettings.from_parameters(params)
        self.settings.servo_on, self.settings.brake_released, self.settings.unit_mm = servo, brake, unit
        self.settings.gcm = params.get_code_mode if params.get_code_mode in (0, 1) else gcm
        self.registers.apply_parameters(params)
        self._arm = make_cartesian_arm(params)

    # --- values -------------------------------------------------------------------------------
    def query(self, name: str) -> str:
        """Reply to `P=NAME` (NAME one of commands.QUERY_NAMES)."""
        s, dh = self.settings, self.params.dh
        if name in ("VE", "AC", "DE"):
            speed = {"VE": s.ve, "AC": s.ac, "DE": s.de}[name]
            return conventions.format_value(name, speed)
        if name.startswith("CYCP"):
            return conventions.format_value(name, self.params.pulses_per_rev[int(name[4]) - 1])
        if name.startswith("J"):
            return conventions.format_value(name, round(self.engine.positions[int(name[1]) - 1]))
        lengths = {"H0": dh.h0, "D1": dh.d1, "H2": dh.h2, "D3": dh.d3, "H4": dh.h4, "H5": dh.h5, "D6": dh.d6}
        return conventions.format_value(name, float(lengths[name]))

    def teach_text(self) -> str | None:
        """The position as a program line (GCM 0: joints, 1: Cartesian); None where the Cartesian form
        cannot be computed (no kinematics)."""
        joints = self.joints_deg
        if self.settings.gcm != 1:
            return conventions.format_teach_joint(joints)
        if self._arm is None:
            return None
        pose = self._arm.pose(joints)
        return conventions.format_teach_cartesian(pose.x, pose.y, pose.z, pose.a, pose.b, pose.c, pose.d)

    def set_speed(self, which: Speed, value: float) -> None:
        setattr(self.settings, which.value.lower(), value)

    def set_pulses_per_rev(self, joint: int, pulses: int) -> None:
        ppr = list(self.params.pulses_per_rev)
        ppr[joint - 1] = pulses
        self.params = replace(self.params, pulses_per_rev=tuple(ppr))
        self._arm = make_cartesian_arm(self.params)

    def set_counter(self, joint: int, pulses: int) -> None:
        self.engine.positions[joint - 1] = float(pulses)

    def clear_counters(self) -> None:
        self.engine.positions = [0.0] * JOINTS

    def apply_setting(self, setting: Setting, value: float) -> bool:
        """`G07 NAME=value`; False where the value is out of range (nothing changes)."""
        s = self.settings
        if setting in (Setting.VE, Setting.AC, Setting.DE, Setting.VPP) and value <= 0:
            return False
        if setting is Setting.VP and not 0 < value <= 100:
            return False
        if setting in (Setting.RCM, Setting.GCM) and value not in (0, 1):
            return False
        if setting in (Setting.UNIT, Setting.H0) and (value <= 0 if setting is Setting.UNIT else value < 0):
            return False
        match setting:
            case Setting.VE | Setting.AC | Setting.DE:
                setattr(s, setting.value.lower(), value)
            case Setting.VPP:
                s.vpp, s.ve = value, value * s.vp / 100.0
            case Setting.VP:
                s.vp, s.ve = value, s.vpp * value / 100.0
            case Setting.RCM:
                s.rcm = int(value)
            case Setting.GCM:
                s.gcm = int(value)
            case Setting.UNIT:
                s.unit_mm = value
            case Setting.H0:
                dh: DH = replace(self.params.dh, h0=value)
                self.params = replace(self.params, dh=dh)
                self._arm = make_cartesian_arm(self.params)
        return True

    # --- motion -------------------------------------------------------------------------------
    def servo_refuses(self) -> bool:
        """With the servo off every motion command is answered `ERR SERVO OFF`."""
        if self.settings.servo_on:
            return False
        self._reply(conventions.format_error(conventions.ERR_SERVO_OFF))
        return True

    def set_servo(self, on: bool) -> None:
        if not on:
            self.engine.halt_all()
        self.settings.servo_on = on

    def _limits_pulses(self) -> list[tuple[float, float]] | None:
        if not self.registers.soft_limits_active:
            return None
        out = []
        for j in range(JOINTS):
            lim = self.params.limits[j]
            ppr = self.params.pulses_per_rev[j]
            out.append((lim.negative * ppr / 360.0, lim.positive * ppr / 360.0))
        return out

    def _refuse_beyond_limits(self, joints_deg: Sequence[float | None]) -> bool:
        """A target beyond an enforced soft limit: `ALM LIMIT J#±` for the first such joint."""
        if not self.registers.soft_limits_active:
            return False
        for j, angle in enumerate(joints_deg):
            if angle is None:
                continue
            lim = self.params.limits[j]
            if not lim.contains(angle):
                self._reply(conventions.format_limit_alarm(j + 1, 1 if angle > lim.positive else -1))
                return True
        return False

    def jog(self, joint: int, direction: int) -> None:
        if self.servo_refuses():
            return
        if self.registers.soft_limits_active:
            lim = self.params.limits[joint - 1]
            angle = self.joints_deg[joint - 1]
            if (direction > 0 and angle >= lim.positive) or (direction < 0 and angle <= lim.negative):
                self._reply(conventions.format_limit_alarm(joint, direction))
                return
        s = self.settings
        self.engine.start(JointJog(joint, direction, s.ve, s.ac, s.de, self._limits_pulses))

    def swing(self, joint: int, side: int) -> None:
        if self.servo_refuses():
            return
        far = side * SWING_END_DEG
        for angle in (far, 0.0):
            if self._refuse_beyond_limits([angle if j == joint - 1 else None for j in range(JOINTS)]):
                return
        ppr = self.params.pulses_per_rev[joint - 1]
        s = self.settings
        self.engine.start(Swing(joint, (far * ppr / 360.0, 0.0), s.ve, s.ac, s.de))

    def stop_joint(self, joint: int) -> None:
        self.engine.stop_joint(joint)

    def stop_all(self) -> None:
        self.engine.stop_all()

    def move_joints(self, targets_deg: Sequence[float], accelerate: bool = True) -> Activity | None:
        """All six joints to `targets_deg`, starting and arriving together."""
        if self.servo_refuses() or self._refuse_beyond_limits(targets_deg):
            return None
        target = self.to_pulses(targets_deg)
        s = self.settings
        ve, de = s.ve, s.de
        ac, decel = (s.ac, s.de) if accelerate else (math.inf, math.inf)
        move = Deferred(lambda start: PathMove.joint_move(start, target, ve, ac, decel, brake=de))
        self.engine.start(move)
        return move

    def wait(self, seconds: float) -> Activity:
        activity = Wait(seconds)
        self.engine.start(activity)
        return activity

    # --- Cartesian ----------------------------------------------------------------------------
    @property
    def cartesian_available(self) -> bool:
        return self._arm is not None

    @property
    def pose(self) -> Pose:
        """The TCP pose where the arm stands (only where `cartesian_available`)."""
        assert self._arm is not None
        return self._arm.pose(self.joints_deg)

    def cartesian_jog(self, axis: CartesianAxis, direction: int) -> bool:
        """False where there is no kinematics to jog with."""
        arm = self._arm
        if arm is None:
            return False
        if self.servo_refuses():
            return True
        s = self.settings
        full = (conventions.CARTESIAN_JOG_MM_S if axis.is_linear else conventions.CARTESIAN_JOG_DEG_S)
        rate = full * s.vp / 100.0
        jog = CartesianJog(arm, axis, direction, rate, s.ve, s.ac, s.de, self.params.pulses_per_rev)
        self.engine.start(jog)
        return True

    def move_cartesian(self, code: CartesianCode, pose: Pose, original: bytes) -> Activity | None:
        """G20/G40 point to point (IK of the target, then a joint move), G21/G41 straight line. A target or
        a point of the line out of reach is answered `ERR <original>`."""
        arm = self._arm
        if arm is None or self.servo_refuses():
            return None
        solved = arm.solve(pose, self.joints_deg)
        if solved is None:
            self._reply(conventions.ERR_PREFIX.encode("ascii") + original)
            return None
        if code in (CartesianCode.G20, CartesianCode.G40):
            return self.move_joints(solved, accelerate=code is CartesianCode.G20)
        if self._refuse_beyond_limits(solved):
            return None
        start_deg = self.joints_deg
        poses, lengths, turn = arm.line_path(arm.pose(start_deg), pose, self.settings.unit_mm)
        full = conventions.CARTESIAN_JOG_DEG_S if turn else conventions.CARTESIAN_JOG_MM_S
        return self._path(start_deg, poses, lengths, full, code is CartesianCode.G41, original)

    def move_arc(self, second: Pose, third: Pose, degrees: float | None, original: bytes) -> Activity | None:
        """`G06 DEGREE=`: the three-point arc from where the arm stands, at the speed of a G41 line. No
        circle through the points, or a point of the arc out of reach: `ERR <original>`."""
        arm = self._arm
        if arm is None:
            self._reply(conventions.ERR_PREFIX.encode("ascii") + original)
            return None
        if self.servo_refuses():
            return None
        start_deg = self.joints_deg
        path = arc_path(arm.pose(start_deg), second, third, degrees, self.settings.unit_mm)
        if path is None:
            self._reply(conventions.ERR_PREFIX.encode("ascii") + original)
            return None
        return self._path(start_deg, list(path.poses), list(path.lengths), conventions.CARTESIAN_JOG_MM_S,
                          True, original)  # fmt: skip

    def _path(
        self,
        start_deg: Sequence[float],
        poses: Sequence[Pose],
        lengths: Sequence[float],
        full_rate: float,
        accelerate: bool,
        original: bytes,
    ) -> Activity | None:
        arm = self._arm
        assert arm is not None
        solved = arm.solve_path(start_deg, poses[1:])
        if solved is None:
            self._reply(conventions.ERR_PREFIX.encode("ascii") + original)
            return None
        if solved and self._refuse_beyond_limits(solved[-1]):
            return None
        points = [self.to_pulses(start_deg), *(self.to_pulses(j) for j in solved)]
        s = self.settings
        vp, ve, ac, de = s.vp, s.ve, s.ac, s.de

        def build(start: Sequence[float]) -> Activity | None:
            # from where the arm really stands when the path may start
            return arm.path_move([tuple(start), *points[1:]], lengths, full_rate, vp, ve, ac, de, accelerate)

        move = Deferred(build)
        self.engine.start(move)
        return move

    # --- homing and inputs --------------------------------------------------------------------
    def port_level(self, port: int) -> bool:
        """P0–P15 inputs, P16–P21 HOME sensors HM0–HM5, P22–P27 limit switches, P28–P31 drive alarms."""
        pins = self.pins
        if port < 16:
            return pins.inputs[port]
        if port < 22:
            return pins.home_level(port - 15, self.joints_deg[port - 16])
        if port < 28:
            return pins.limit_switches[port - 22]
        return pins.drive_alarms[port - 28]

    def port_levels(self) -> list[bool]:
        return [self.port_level(p) for p in range(32)]

    def wait_for_input(self, port: int, high: bool) -> Activity:
        activity = InputWait(lambda: self.port_level(port), high)
        self.engine.start(activity)
        return activity

    def seek_home(self, joint: int, direction: int, until_high: bool) -> HomeSeek | None:
        """`G06 REPOS`; None where the servo is off (answered)."""
        if self.servo_refuses():
            return None
        ppr = self.params.pulses_per_rev[joint - 1]
        pins = self.pins

        def sensor(pulses: float) -> bool:
            return pins.home_level(joint, pulses * 360.0 / ppr)

        s = self.settings
        seek = HomeSeek(joint, direction, until_high, sensor, s.ve, s.ac, s.de, ppr, self._limits_pulses)
        self.engine.start(seek)
        return seek

    # --- time ---------------------------------------------------------------------------------
    def step(self, dt: float) -> None:
        self.capture.step(dt, self.registers, self.pins.inputs)
        for event in self.engine.step(dt):
            if isinstance(event, LimitReached):
                self._reply(conventions.format_limit_alarm(event.joint, event.side))
            else:
                self._reply(conventions.format_cartesian_limit_alarm(event.axis, event.side))
