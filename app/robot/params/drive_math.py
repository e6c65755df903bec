"""Arithmetic of the drive train: pulses per joint revolution, and joint speeds from the running speed."""

from __future__ import annotations

import math
from collections.abc import Sequence


def pulses_per_revolution(motor_steps: float, microsteps: float, gear_ratio: float) -> float:
    """Pulses for one turn of the joint: motor steps per turn × driver microsteps × gear ratio.
    ValueError for a value that is not finite or not above zero. The result may be fractional (a gear
    of 50.5 with an odd step count): the caller decides, since the file takes whole numbers only."""
    for name, value in (("motor steps", motor_steps), ("microsteps", microsteps), ("gear ratio", gear_ratio)):
        if not math.isfinite(value) or value <= 0:
            raise ValueError(f"{name} must be a number above zero, not {value!r}")
    return motor_steps * microsteps * gear_ratio


def joint_speeds(ve: float, pulses_per_rev: Sequence[int]) -> tuple[float, ...]:
    """Each joint's speed in °/s when its motor runs at VE pulses/s (VE = VPP·VP/100).
    ValueError for a VE that is not finite or below zero, or a pulses count not above zero."""
    if not math.isfinite(ve) or ve < 0:
        raise ValueError(f"VE must be a number of 0 or more, not {ve!r}")
    speeds = []
    for joint, pulses in enumerate(pulses_per_rev, start=1):
        if not math.isfinite(pulses) or pulses <= 0:
            raise ValueError(f"J{joint}: pulses per revolution must be above zero, not {pulses!r}")
        speeds.append(ve * 360.0 / pulses)
    return tuple(speeds)
