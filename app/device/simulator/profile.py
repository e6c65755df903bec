"""Trapezoidal speed profiles along one path coordinate: piecewise constant acceleration, sampled exactly."""

from __future__ import annotations

import math
from dataclasses import dataclass

from app.robot.motion_time import trapezoid_phases


@dataclass(frozen=True, slots=True)
class Segment:
    """From time `t0` (s, profile-relative) at coordinate `u0` and speed `v0`, accelerate at `a` for
    `duration` seconds."""

    t0: float
    u0: float
    v0: float
    a: float
    duration: float

    def at(self, t: float) -> tuple[float, float]:
        s = min(max(t - self.t0, 0.0), self.duration)
        return self.u0 + self.v0 * s + 0.5 * self.a * s * s, self.v0 + self.a * s


@dataclass(frozen=True, slots=True)
class Profile:
    """Coordinate and speed over time; at rest at `end` after `total_time`."""

    segments: tuple[Segment, ...]
    end: float

    @property
    def total_time(self) -> float:
        if not self.segments:
            return 0.0
        last = self.segments[-1]
        return last.t0 + last.duration

    def sample(self, t: float) -> tuple[float, float]:
        """(coordinate, speed) at profile time t; the end point, at rest, from total_time on."""
        if t >= self.total_time:
            return self.end, 0.0
        for seg in self.segments:
            if t < seg.t0 + seg.duration:
                return seg.at(t)
        return self.end, 0.0

    @staticmethod
    def trapezoid(distance: float, vmax: float, accel: float, decel: float, start: float = 0.0) -> Profile:
        """Rest to rest over `distance` ≥ 0: accelerate, cruise at `vmax`, decelerate; a triangle where the
        distance is too short to reach `vmax`. An infinite acceleration is a jump in speed."""
        phases = trapezoid_phases(distance, vmax, accel, decel)
        if phases.total_time == 0.0:
            return Profile((), start)
        peak, t_up, t_cruise, t_down = phases.peak, phases.t_up, phases.t_cruise, phases.t_down
        ramp_up, cruise = phases.d_up, phases.d_cruise
        segments = []
        t, u = 0.0, start
        if t_up > 0:
            segments.append(Segment(t, u, 0.0, accel, t_up))
            t, u = t + t_up, u + ramp_up
        if t_cruise > 0:
            segments.append(Segment(t, u, peak, 0.0, t_cruise))
            t, u = t + t_cruise, u + cruise
        if t_down > 0:
            segments.append(Segment(t, u, peak, -decel, t_down))
        return Profile(tuple(segments), start + distance)

    @staticmethod
    def braking(start: float, speed: float, decel: float) -> Profile:
        """From `speed` ≥ 0 at `start` to rest with deceleration `decel` (infinite: at once)."""
        if speed <= 0.0 or math.isinf(decel):
            return Profile((), start)
        duration = speed / decel
        return Profile((Segment(0.0, start, speed, -decel, duration),), start + speed * duration / 2.0)
