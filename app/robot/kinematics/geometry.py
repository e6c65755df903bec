"""The arm's geometry as protocol.md section 8 lays it out: joint origins and axes at all joints 0, TCP."""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

from app.robot.params.model import DH

Vector = tuple[float, float, float]

# Section 8: J1 +Z, J2 −Y, J3 −Y, J4 +Z (along the forearm), J5 −Y, J6 +Z.
JOINT_AXES: tuple[Vector, ...] = (
    (0.0, 0.0, 1.0),
    (0.0, -1.0, 0.0),
    (0.0, -1.0, 0.0),
    (0.0, 0.0, 1.0),
    (0.0, -1.0, 0.0),
    (0.0, 0.0, 1.0),
)


@dataclass(frozen=True, slots=True)
class ArmGeometry(DH):
    """The section 8 lengths of `DH` (mm), with the joint offsets and the constants the solvers need."""

    @classmethod
    def from_dh(cls, dh: DH) -> ArmGeometry:
        return cls(*(getattr(dh, f.name) for f in fields(DH)))

    @property
    def joint_offsets(self) -> tuple[Vector, ...]:
        """Origin of J1…J6, each relative to the previous joint's frame, at all joints 0."""
        return (
            (0.0, 0.0, 0.0),
            (self.d1, 0.0, self.h0),
            (0.0, 0.0, self.h2),
            (-self.d3, 0.0, 0.0),
            (0.0, 0.0, self.h4),
            (0.0, 0.0, self.h5),
        )

    @property
    def tcp_offset(self) -> Vector:
        """TCP relative to the flange (J6) frame."""
        return (0.0, 0.0, self.d6)

    @property
    def forearm_length(self) -> float:
        """Distance from J3 to the wrist centre (J5), across the d3 step and along h4."""
        return math.hypot(self.d3, self.h4)

    @property
    def forearm_angle(self) -> float:
        """Angle (rad) by which the J3→wrist line leans back from the forearm's J4 axis: atan2(d3, h4)."""
        return math.atan2(self.d3, self.h4)

    @property
    def wrist_to_tcp(self) -> float:
        """Distance from the wrist centre to the TCP along the tool axis: h5 + d6."""
        return self.h5 + self.d6

    @property
    def reach(self) -> float:
        """Length scale of the arm (mm) that weighs orientation errors against position errors."""
        return max(self.h2 + self.forearm_length + self.wrist_to_tcp, 1.0)
