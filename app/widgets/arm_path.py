"""The path preview's geometry (NumPy, no Qt): segments sorted into line styles, dashes, target points, and
the arrays the view hands to OpenGL as they are (built on the preview's worker, not the GUI thread)."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from enum import Enum

import numpy as np

from app.program.dry_run import MoveKind
from app.program.path_points import PathSegment
from app.widgets import arm_colours as colours

DASH_SHARE = 0.012  # a dash and a gap each this share of the path's extent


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


PATH_COLOURS = {
    LineStyle.DASHED: colours.PATH_DASHED,
    LineStyle.SOLID: colours.PATH_SOLID,
    LineStyle.ARC: colours.PATH_ARC,
    LineStyle.UNREACHABLE: colours.PATH_UNREACHABLE,
}


def _empty(columns: int) -> np.ndarray:
    return np.zeros((0, columns), dtype=np.float32)


@dataclass(slots=True)
class PathGeometry:
    """Line pieces per style (pairs of points, for GL `lines` mode), and the targets: positions (n, 3),
    their program lines, and which are reachable. `line_points`/`line_colours` (float32, every style in
    one array) and `target_colours` are what the view draws."""

    pieces: dict[LineStyle, np.ndarray] = field(default_factory=dict)
    targets: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    lines: tuple[int, ...] = ()
    reachable: tuple[bool, ...] = ()
    line_points: np.ndarray = field(default_factory=lambda: _empty(3))
    line_colours: np.ndarray = field(default_factory=lambda: _empty(4))
    target_colours: np.ndarray = field(default_factory=lambda: _empty(4))

    @property
    def all_points(self) -> np.ndarray:
        parts = [p for p in self.pieces.values() if len(p)] + [self.targets]
        return np.concatenate(parts) if parts else np.zeros((0, 3))


def as_segment(raw: PathSegment | tuple) -> PathSegment:
    kind, points, line, reachable = raw
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    return PathSegment(kind, pts, int(line), bool(reachable))


def _joined(polylines: Sequence[np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Polylines of two points or more, end to end: their points, each one's first index, its point count."""
    kept = [p for p in polylines if len(p) >= 2]
    if not kept:
        return np.zeros((0, 3)), np.zeros(0, dtype=np.intp), np.zeros(0, dtype=np.intp)
    counts = np.array([len(p) for p in kept], dtype=np.intp)
    return np.concatenate(kept), np.cumsum(counts) - counts, counts


def pairs(polylines: Sequence[np.ndarray]) -> np.ndarray:
    """Polylines as pairs of points: p0 p1, p1 p2, … of each, none across from one to the next."""
    points, first, counts = _joined(polylines)
    inner = np.ones(len(points), dtype=bool)
    inner[first + counts - 1] = False  # a polyline's last point starts no pair
    starts = np.flatnonzero(inner)
    out = np.empty((2 * len(starts), 3))
    out[0::2], out[1::2] = points[starts], points[starts + 1]
    return out


def many_dashes(polylines: Sequence[np.ndarray], dash: float) -> np.ndarray:
    """Each polyline cut into dashes of length `dash` with gaps as long (each starting with a dash), as pairs
    of points: all in one pass, however many polylines (a loop in Python cost seconds at 10,000 moves)."""
    if dash <= 0:
        return pairs(polylines)
    points, first, counts = _joined(polylines)
    if not len(points):
        return np.zeros((0, 3))
    steps = np.linalg.norm(np.diff(points, axis=0), axis=1)
    # Each polyline on its own stretch of one distance axis, a gap of 1 between (no dash falls in it, and
    # no distance is where one polyline ends and the next begins).
    steps[first[1:] - 1] = 1.0
    along = np.concatenate([[0.0], np.cumsum(steps)])
    base = along[first]
    total = along[first + counts - 1] - base
    count = np.where(total > 0, np.ceil(total / (2 * dash)), 0).astype(np.intp)
    owner = np.repeat(np.arange(len(count)), count)
    index = np.arange(int(count.sum())) - np.repeat(np.cumsum(count) - count, count)
    starts = index * (2 * dash)
    ends = np.minimum(starts + dash, total[owner])
    out = np.empty((2 * len(starts), 3))
    for axis in range(3):
        out[0::2, axis] = np.interp(base[owner] + starts, along, points[:, axis])
        out[1::2, axis] = np.interp(base[owner] + ends, along, points[:, axis])
    return out


def dashes(points: np.ndarray, dash: float) -> np.ndarray:
    """A polyline cut into dashes of length `dash` with gaps as long, as pairs of points."""
    return many_dashes([points], dash)


def path_geometry(segments: Iterable[PathSegment | tuple]) -> PathGeometry:
    moves = [as_segment(s) for s in segments]
    placed = [m for m in moves if len(m.points)]
    if not placed:
        return PathGeometry()
    every = np.concatenate([m.points for m in placed])
    extent = float(np.ptp(every, axis=0).max())
    dash = max(extent * DASH_SHARE, 1.0)
    collected: dict[LineStyle, list[np.ndarray]] = {}
    for move in placed:
        collected.setdefault(style_of(move.kind, move.reachable), []).append(move.points)
    pieces = {
        style: many_dashes(lines, dash) if style is LineStyle.DASHED else pairs(lines)
        for style, lines in collected.items()
    }
    line_points, line_colours = _line_arrays(pieces)
    reachable = tuple(m.reachable for m in placed)
    target_colours = np.where(
        np.array(reachable)[:, None],
        np.asarray(colours.TARGET, np.float32),
        np.asarray(colours.PATH_UNREACHABLE, np.float32),
    )
    return PathGeometry(
        pieces=pieces,
        targets=np.array([m.points[-1] for m in placed]).reshape(-1, 3),
        lines=tuple(m.line for m in placed),
        reachable=reachable,
        line_points=line_points,
        line_colours=line_colours,
        target_colours=target_colours.astype(np.float32),
    )


def _line_arrays(pieces: dict[LineStyle, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Every style's pieces in one array of points and one of their colours (one GL item draws them all)."""
    drawn = [(style, p) for style, p in pieces.items() if len(p)]
    if not drawn:
        return _empty(3), _empty(4)
    points = np.concatenate([p for _, p in drawn]).astype(np.float32)
    rgba = np.concatenate([np.tile(np.asarray(PATH_COLOURS[s], np.float32), (len(p), 1)) for s, p in drawn])
    return points, rgba
