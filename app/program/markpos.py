"""The MARKPOS correction: the template's two mark points (`G07 MARKPOS_HERE`) matched to where they were
found (`G07 MARKPOS`) give a turn about the base Z axis and a shift in X Y, applied to later Cartesian
targets. Our reading of the vendor's two lines; the vendor gives no more."""

from __future__ import annotations

import math
from dataclasses import dataclass

MIN_SPAN_MM = 1e-6


@dataclass(frozen=True, slots=True)
class MarkTransform:
    """p' = Rz(turn) · p + (dx, dy); A' = A + turn."""

    turn_deg: float
    dx: float
    dy: float

    @classmethod
    def between(
        cls, template: tuple[float, float, float, float], found: tuple[float, float, float, float]
    ) -> MarkTransform | None:
        """From (X1, Y1, X2, Y2) of the template to the same of the found marks; None where either pair is
        one point (no direction to turn by)."""
        tx1, ty1, tx2, ty2 = template
        fx1, fy1, fx2, fy2 = found
        if math.hypot(tx2 - tx1, ty2 - ty1) < MIN_SPAN_MM or math.hypot(fx2 - fx1, fy2 - fy1) < MIN_SPAN_MM:
            return None
        turn = math.atan2(fy2 - fy1, fx2 - fx1) - math.atan2(ty2 - ty1, tx2 - tx1)
        c, s = math.cos(turn), math.sin(turn)
        return cls(math.degrees(turn), fx1 - (c * tx1 - s * ty1), fy1 - (s * tx1 + c * ty1))

    def point(self, x: float, y: float) -> tuple[float, float]:
        c, s = math.cos(math.radians(self.turn_deg)), math.sin(math.radians(self.turn_deg))
        return c * x - s * y + self.dx, s * x + c * y + self.dy

    def offset(self, dx: float, dy: float) -> tuple[float, float]:
        """A relative X Y step turns with the work; it is not shifted."""
        c, s = math.cos(math.radians(self.turn_deg)), math.sin(math.radians(self.turn_deg))
        return c * dx - s * dy, s * dx + c * dy
