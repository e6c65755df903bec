"""The arm's motion in pulses: jogs, synchronised moves, swings, waits, and the engine that steps them.

Moves run along joint-space paths (a joint move is a two-point path); the engine says when the arm is at
rest."""

from __future__ import annotations

import bisect
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Protocol

from app.device.simulator.profile import Profile

JOINTS = 6
Limits = Sequence[tuple[float, float]]  # (negative, positive) soft limit of each joint, in pulses


@dataclass(frozen=True, slots=True)
class LimitReached:
    """A jog stopped at a soft limit: joint 1…6, side +1/−1."""

    joint: int
    side: int


@dataclass(frozen=True, slots=True)
class CartesianLimitReached:
    """A Cartesian jog stopped at the edge of the reachable space: axis letter X…C, side +1/−1."""

    axis: str
    side: int


MotionEvent = LimitReached | CartesianLimitReached


class Activity(Protocol):
    """Something that moves joints (or only takes time) until it finishes or is stopped."""

    @property
    def joints(self) -> frozenset[int]:
        """0-based joints it drives; two activities never drive the same joint at once."""
        ...

    @property
    def finished(self) -> bool: ...

    def step(self, positions: list[float], dt: float) -> list[MotionEvent]: ...

    def stop(self) -> None:
        """Come to rest with the deceleration of the activity."""
        ...

    def halt(self) -> None:
        """End at once, where it stands (servo off, soft reset)."""
        ...


def integrate_velocity(
    p: float, v: float, target: float, accel: float, decel: float, dt: float
) -> tuple[float, float]:
    """Position and speed after `dt` of approaching speed `target` from `v`: speeding up at `accel`,
    slowing down at `decel` (through zero where the sign changes). Exact for piecewise constant
    acceleration."""
    remaining = dt
    while remaining > 0.0:
        if v == target:
            return p + v * remaining, v
        slowing = v != 0.0 and (target * v <= 0.0 or abs(target) < abs(v))
        if slowing:
            a = -math.copysign(decel, v)
            goal = target if target * v > 0.0 else 0.0
        else:
            a = math.copysign(accel, target)
            goal = target
        if math.isinf(a):
            v = goal
            continue
        t_goal = (goal - v) / a
        if t_goal >= remaining:
            return p + v * remaining + 0.5 * a * remaining * remaining, v + a * remaining
        p += v * t_goal + 0.5 * a * t_goal * t_goal
        v = goal
        remaining -= t_goal
    return p, v


class _OneJoint:
    """What a jog and a swing share: the one joint they drive (0-based) and whether they are done."""

    def __init__(self, joint: int) -> None:
        self._joint = joint - 1
        self._finished = False

    @property
    def joints(self) -> frozenset[int]:
        return frozenset((self._joint,))

    @property
    def finished(self) -> bool:
        return self._finished


class JointJog(_OneJoint):
    """`J#+` / `J#-`: one joint runs at ±VE until stopped; with soft limits enforced it brakes so that it
    comes to rest exactly at the limit and reports it."""

    def __init__(
        self,
        joint: int,
        direction: int,
        ve: float,
        ac: float,
        de: float,
        limits: Callable[[], Limits | None],
    ) -> None:
        super().__init__(joint)
        self._target = math.copysign(ve, direction)
        self._ac = ac
        self._de = de
        self._brake = de
        self._limits = limits
        self._v = 0.0
        self._limit_side = 0

    def stop(self) -> None:
        self._target = 0.0

    def halt(self) -> None:
        self._v = 0.0
        self._finished = True

    def step(self, positions: list[float], dt: float) -> list[MotionEvent]:
        p = positions[self._joint]
        limits = self._limits()
        if limits is not None and self._limit_side == 0 and self._target != 0.0:
            self._check_limit(p, limits[self._joint], dt)
        p, self._v = integrate_velocity(p, self._v, self._target, self._ac, self._brake, dt)
        stopped = self._target == 0.0 and self._v == 0.0
        if self._limit_side and limits is not None:
            lo, hi = limits[self._joint]
            bound = hi if self._limit_side > 0 else lo
            # the braking was planned to end on the limit: land there exactly, not a rounding error short
            p = bound if stopped else (min(p, hi) if self._limit_side > 0 else max(p, lo))
        positions[self._joint] = p
        if stopped:
            self._finished = True
            if self._limit_side:
                return [LimitReached(self._joint + 1, self._limit_side)]
        return []

    def _check_limit(self, p: float, limit: tuple[float, float], dt: float) -> None:
        side = 1 if self._target > 0 else -1
        bound = limit[1] if side > 0 else limit[0]
        room = (bound - p) * side  # distance left toward the limit
        speed = abs(self._v)
        next_speed = min(speed + self._ac * dt, abs(self._target)) if self._v * side >= 0 else 0.0
        travel = (speed + next_speed) / 2.0 * dt if self._v * side >= 0 else 0.0
        if room - travel - next_speed * next_speed / (2.0 * self._de) > 0.0:
            return
        self._limit_side = side
        self._target = 0.0
        if speed == 0.0 or room <= 0.0:
            self._v = 0.0
            self._brake = math.inf
        else:
            # the deceleration that ends exactly at the limit (a little below DE, or above it when the
            # jog was started close to the limit at speed)
            self._brake = speed * speed / (2.0 * room)


class PathMove:
    """A move along a polyline in joint space (pulses), the path coordinate running a trapezoid: every
    joint starts and arrives together. A joint move is a two-point path whose coordinate is the pulses of
    the joint with the longest travel."""

    def __init__(
        self,
        points: Sequence[Sequence[float]],
        lengths: Sequence[float],
        vmax: float,
        accel: float,
        decel: float,
        brake: float | None = None,
    ) -> None:
        """`lengths[i]`: path coordinate at `points[i]`, increasing from 0. `brake`: the deceleration of a
        stop on the way (a move without acceleration still stops with DE); `decel` where None."""
        self._points = [tuple(p) for p in points]
        self._lengths = list(lengths)
        self._vmax, self._accel, self._decel = vmax, accel, decel
        self._brake = decel if brake is None else brake
        self._profile = Profile.trapezoid(self._lengths[-1], vmax, accel, decel)
        self._t = 0.0
        self._u = 0.0
        self._finished = self._profile.total_time == 0.0
        self._joints = frozenset(range(JOINTS))

    @classmethod
    def joint_move(
        cls,
        start: Sequence[float],
        target: Sequence[float],
        ve: float,
        ac: float,
        de: float,
        brake: float | None = None,
    ) -> PathMove:
        lead = max(abs(b - a) for a, b in zip(start, target, strict=True))
        return cls([start, target], [0.0, lead], ve, ac, de, brake)

    @property
    def joints(self) -> frozenset[int]:
        return self._joints

    @property
    def finished(self) -> bool:
        return self._finished

    @property
    def target(self) -> tuple[float, ...]:
        return self._points[-1]

    def stop(self) -> None:
        if self._finished:
            return
        _, v = self._profile.sample(self._t)
        self._profile = Profile.braking(self._u, v, self._brake)
        self._t = 0.0

    def halt(self) -> None:
        self._finished = True

    def remaining(self) -> PathMove:
        """The rest of the path from where this move stands, as a new move from rest."""
        i = bisect.bisect_right(self._lengths, self._u)
        here = self._point_at(self._u)
        points = [here, *self._points[i:]]
        lengths = [0.0, *(length - self._u for length in self._lengths[i:])]
        if len(points) == 1:
            points, lengths = [here, here], [0.0, 0.0]
        return PathMove(points, lengths, self._vmax, self._accel, self._decel, self._brake)

    def step(self, positions: list[float], dt: float) -> list[MotionEvent]:
        if self._finished:
            return []
        self._t += dt
        self._u, _ = self._profile.sample(self._t)
        for j, value in enumerate(self._point_at(self._u)):
            positions[j] = value
        if self._t >= self._profile.total_time:
            self._finished = True
        return []

    def _point_at(self, u: float) -> tuple[float, ...]:
        lengths = self._lengths
        if u >= lengths[-1]:
            return self._points[-1]
        i = max(bisect.bisect_right(lengths, u) - 1, 0)
        span = lengths[i + 1] - lengths[i]
        f = 0.0 if span <= 0 else (u - lengths[i]) / span
        a, b = self._points[i], self._points[i + 1]
        return tuple(x + (y - x) * f for x, y in zip(a, b, strict=True))


class Swing(_OneJoint):
    """`J#<` / `J#>`: one joint moves back and forth between its far end and 0, until stopped."""

    def __init__(self, joint: int, ends_pulses: tuple[float, float], ve: float, ac: float, de: float) -> None:
        super().__init__(joint)
        self._ends = ends_pulses  # (far end, 0)
        self._ve, self._ac, self._de = ve, ac, de
        self._leg = 0
        self._move: PathMove | None = None
        self._stopping = False

    def stop(self) -> None:
        self._stopping = True
        if self._move is not None:
            self._move.stop()
        else:
            self._finished = True

    def halt(self) -> None:
        self._finished = True

    def step(self, positions: list[float], dt: float) -> list[MotionEvent]:
        if self._finished:
            return []
        if self._move is None:
            target = self._ends[self._leg % 2]
            self._leg += 1
            self._move = PathMove(
                [[positions[self._joint]], [target]],
                [0.0, abs(target - positions[self._joint])],
                self._ve,
                self._ac,
                self._de,
            )
        single = [positions[self._joint]]
        self._move.step(single, dt)
        positions[self._joint] = single[0]
        if self._move.finished:
            self._move = None
            if self._stopping:
                self._finished = True
        return []


class Wait:
    """`G06 T=500`: takes time, moves nothing."""

    def __init__(self, seconds: float) -> None:
        self._left = seconds
        self._finished = seconds <= 0

    @property
    def joints(self) -> frozenset[int]:
        return frozenset()

    @property
    def finished(self) -> bool:
        return self._finished

    def stop(self) -> None:
        self._finished = True

    def halt(self) -> None:
        self._finished = True

    def step(self, positions: list[float], dt: float) -> list[MotionEvent]:
        self._left -= dt
        if self._left <= 1e-12:
            self._finished = True
        return []


class MotionEngine:
    """Positions of the six joints in pulses and the activities that drive them. An activity that needs a
    joint another one drives first brings that one to rest."""

    def __init__(self, positions: Sequence[float]) -> None:
        self.positions: list[float] = [float(p) for p in positions]
        self._running: list[Activity] = []
        self._waiting: list[Activity] = []

    @property
    def at_rest(self) -> bool:
        """Nothing moves and nothing waits to move (waits for time do not count)."""
        return not any(a.joints for a in (*self._running, *self._waiting))

    @property
    def idle(self) -> bool:
        return not self._running and not self._waiting

    def activities(self) -> tuple[Activity, ...]:
        return (*self._running, *self._waiting)

    def start(self, activity: Activity) -> None:
        """Run `activity` as soon as the joints it needs are free; what drives them now is stopped."""
        if activity.finished:
            return
        for other in (*self._running, *self._waiting):
            if other.joints & activity.joints:
                other.stop()
        self._waiting = [a for a in self._waiting if not a.finished]
        self._waiting.append(activity)
        self._admit()

    def stop_all(self) -> None:
        """Every activity comes to rest with its deceleration; nothing waiting starts."""
        for a in self._waiting:
            a.halt()
        self._waiting = []
        for a in self._running:
            a.stop()

    def halt_all(self) -> None:
        for a in (*self._running, *self._waiting):
            a.halt()
        self._running, self._waiting = [], []

    def stop_joint(self, joint: int) -> None:
        """Stop what drives joint 1…6: a jog or swing, or a move that drives it with others (its joints
        arrive together, so they stop together, with the move's deceleration)."""
        for a in (*self._running, *self._waiting):
            if joint - 1 in a.joints:
                a.stop()

    def step(self, dt: float) -> list[MotionEvent]:
        events: list[MotionEvent] = []
        for a in self._running:
            events += a.step(self.positions, dt)
        self._running = [a for a in self._running if not a.finished]
        self._admit()
        return events

    def _admit(self) -> None:
        busy: set[int] = set()
        for a in self._running:
            busy |= a.joints
        still: list[Activity] = []
        for a in self._waiting:
            if a.finished:
                continue
            if a.joints & busy:
                still.append(a)
            else:
                self._running.append(a)
                busy |= a.joints
        self._waiting = still
