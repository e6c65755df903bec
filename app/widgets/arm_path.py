"""The path preview's geometry (NumPy, no Qt): segments sorted into line styles, dashes, target points."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from enum import Enum
from typing import NamedTuple

import numpy as np

from app.program.dry_run import MoveKind

DASH_SHARE = 0.012  # a dash and a gap each this share of the path's extent


class PathSegment(NamedTuple):
    """One move of the path preview: its kind, the TCP's points (N×3, mm, from the move's start to its
    target), the program line it comes from, and whether the dry run could place it. A plain tuple
    `(kind, points, line, reachable)` does as well."""

    kind: MoveKind
    points: np.ndarray
    line: int
    reachable: bool


class LineStyle(Enum):
    """How a move is drawn: point-to-point and joint moves dashed (the TCP does not run straight there),
    straight lines solid, arcs solid in their own colour, moves the dry run cannot place red."""

    DASHED = "dashed"
    SOLID = "solid"
    ARC = "arc"
    UNREACHABLE = "unreachable"


def style_of(kind: MoveKind, reachable: bool) -> LineStyle:
    if not reachable:
        return LineStyle.UNREACHABLE
    if kind is MoveKind.LINE:
        return LineStyle.SOLID
    if kind is MoveKind.ARC:
        return LineStyle.ARC
    return LineStyle.DASHED


@dataclass(slots=True)
class PathGeometry:
    """Line pieces per style (pairs of points, for GL `lines` mode), and the targets: positions (n, 3),
    their program lines, and which are reachable."""

    pieces: dict[LineStyle, np.ndarray] = field(default_factory=dict)
    targets: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    lines: tuple[int, ...] = ()
    reachable: tuple[bool, ...] = ()

    @property
    def all_points(self) -> np.ndarray:
        parts = [p for p in self.pieces.values() if len(p)] + [self.targets]
        return np.concatenate(parts) if parts else np.zeros((0, 3))


def as_segment(raw: PathSegment | tuple) -> PathSegment:
    kind, points, line, reachable = raw
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    return PathSegment(kind, pts, int(line), bool(reachable))


def _pairs(points: np.ndarray) -> np.ndarray:
    """A polyline as pairs of points: p0 p1, p1 p2, …"""
    if len(points) < 2:
        return np.zeros((0, 3))
    return np.repeat(points, 2, axis=0)[1:-1]


def dashes(points: np.ndarray, dash: float) -> np.ndarray:
    """A polyline cut into dashes of length `dash` with gaps as long, as pairs of points."""
    if len(points) < 2 or dash <= 0:
        return _pairs(points)
    steps = np.linalg.norm(np.diff(points, axis=0), axis=1)
    along = np.concatenate([[0.0], np.cumsum(steps)])
    total = along[-1]
    if total <= 0:
        return np.zeros((0, 3))
    starts = np.arange(0.0, total, 2 * dash)
    ends = np.minimum(starts + dash, total)
    out = np.empty((2 * len(starts), 3))
    for axis in range(3):
        out[0::2, axis] = np.interp(starts, along, points[:, axis])
        out[1::2, axis] = np.interp(ends, along, points[:, axis])
    return out


def path_geometry(segments: Iterable[PathSegment | tuple]) -> PathGeometry:
    moves = [as_segment(s) for s in segments]
    if not moves:
        return PathGeometry()
    every = np.concatenate([m.points for m in moves if len(m.points)] or [np.zeros((0, 3))])
    extent = float(np.ptp(every, axis=0).max()) if len(every) else 0.0
    dash = max(extent * DASH_SHARE, 1.0)
    collected: dict[LineStyle, list[np.ndarray]] = {}
    for move in moves:
        style = style_of(move.kind, move.reachable)
        piece = dashes(move.points, dash) if style is LineStyle.DASHED else _pairs(move.points)
        collected.setdefault(style, []).append(piece)
    pieces = {style: np.concatenate(parts) for style, parts in collected.items()}
    placed = [m for m in moves if len(m.points)]
    return PathGeometry(
        pieces=pieces,
        targets=np.array([m.points[-1] for m in placed]).reshape(-1, 3),
        lines=tuple(m.line for m in placed),
        reachable=tuple(m.reachable for m in placed),
    )
