"""What a kinematics backend computes: TCP placement, frame placements and the TCP Jacobian of the chain."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

import numpy as np


class Chain(Protocol):
    """Forward kinematics of the section 8 chain; joint angles in radians, lengths in mm.

    The Jacobian is 6×6: rows are the TCP's linear velocity (mm/rad) then its angular velocity, both in base
    axes; columns are J1…J6. An object keeps scratch data: use one per thread."""

    name: str

    def tcp(self, q: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
        """Rotation (3×3) and position (3) of the TCP in the base frame."""
        ...

    def tcp_rows(self, q: Sequence[float]) -> list[list[float]]:
        """The TCP's 4×4 placement as rows of floats (the cheapest form for a pose)."""
        ...

    def tcp_jacobian(self, q: Sequence[float]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Rotation, position and Jacobian of the TCP."""
        ...

    def frames(self, q: Sequence[float]) -> list[np.ndarray]:
        """4×4 placements of the base, J1…J6 and the TCP. A joint's frame sits at its origin and turns with
        it: at all joints 0 every frame is parallel to the base, and joint i turns about its section 8
        axis in its own frame. The TCP frame is the flange's, moved d6 along its Z (the tool axis)."""
        ...
