"""How long a rest-to-rest move takes on a trapezoidal speed profile: the one formula the simulated
controller's motion and the program dry run share."""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True, slots=True)
class TrapezoidPhases:
    """Speeding up, cruising and slowing down: the peak speed, each phase's duration (s) and distance."""

    peak: float
    t_up: float
    t_cruise: float
    t_down: float
    d_up: float
    d_cruise: float
    d_down: float

    @property
    def total_time(self) -> float:
        return self.t_up + self.t_cruise + self.t_down


def trapezoid_phases(distance: float, vmax: float, accel: float, decel: float) -> TrapezoidPhases:
    """Rest to rest over `distance` ≥ 0 with top speed `vmax`, acceleration `accel` and deceleration
    `decel` (any unit, consistently: pulses, pulses/s, pulses/s²); a triangle where the distance is too short
    to reach `vmax`. An infinite acceleration or deceleration is a jump in speed."""
    if distance <= 0.0 or vmax <= 0.0:
        return TrapezoidPhases(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    up_inf, down_inf = math.isinf(accel), math.isinf(decel)
    d_up = 0.0 if up_inf else vmax * vmax / (2.0 * accel)
    d_down = 0.0 if down_inf else vmax * vmax / (2.0 * decel)
    peak = vmax
    if d_up + d_down > distance:
        # triangle: the peak speed where both ramps together cover the distance
        inv = (0.0 if up_inf else 1.0 / accel) + (0.0 if down_inf else 1.0 / decel)
        peak = math.sqrt(2.0 * distance / inv)
        d_up = 0.0 if up_inf else peak * peak / (2.0 * accel)
        d_down = distance - d_up
    t_up = 0.0 if up_inf else peak / accel
    t_down = 0.0 if down_inf else peak / decel
    cruise = max(distance - d_up - d_down, 0.0)
    return TrapezoidPhases(peak, t_up, cruise / peak, t_down, d_up, cruise, d_down)


def trapezoid_time(distance: float, vmax: float, accel: float, decel: float) -> float:
    """Seconds of `trapezoid_phases(distance, vmax, accel, decel)`."""
    return trapezoid_phases(distance, vmax, accel, decel).total_time


def joint_move_time(
    start_deg: tuple[float, ...] | list[float],
    target_deg: tuple[float, ...] | list[float],
    pulses_per_rev: tuple[int, ...] | list[int],
    ve: float,
    ac: float,
    de: float,
) -> float:
    """A synchronised joint move: the joint with the longest travel in pulses runs the VE/AC/DE trapezoid
    (protocol.md section 3), the others are scaled to it."""
    lead = max(
        (abs(b - a) * ppr / 360.0 for a, b, ppr in zip(start_deg, target_deg, pulses_per_rev, strict=True)),
        default=0.0,
    )
    return trapezoid_time(lead, ve, ac, de)
