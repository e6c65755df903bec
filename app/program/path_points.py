"""The path preview's geometry: a dry run's moves as TCP path segments (mm), each line's target joints, and
the findings for the lines the dry run cannot place (unreachable: P017; outside the soft limits: P010)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from enum import Enum
from types import MappingProxyType
from typing import NamedTuple

import numpy as np

from app.findings import Finding, Text
from app.program.codes import SEVERITY
from app.program.dry_run import DryRun, MoveKind, PlannedMove, StopReason, dry_run
from app.program.parsed import Program
from app.robot.kinematics.base import Kinematics, Pose
from app.robot.params.model import RobotParameters

# A preview stops where a loop comes round to a state it was in, else after this many moves or steps: a loop
# would otherwise draw the same path thousands of times over, for seconds on the worker and in the view.
PREVIEW_MOVES = 500
PREVIEW_STEPS = 20_000
JOINT_STEP_DEG = 5.0  # a joint or point-to-point move is drawn with a point per this much joint travel
JOINT_POINTS_MAX = 24  # … at most, plus its start


class PathSegment(NamedTuple):
    """One move's stretch of the TCP path: `points` (N×3, mm, base frame) from where the move starts to
    where it ends (its target, the last point); `reachable` False where the arm cannot go there (drawn
    marked, the arm stays at the start) or a joint ends outside its soft limits."""

    kind: MoveKind
    points: np.ndarray
    line: int
    reachable: bool


class PreviewCut(Enum):
    """Why a preview ends before the program would."""

    REPEATS = "repeats"  # the program came round to where it was after an earlier move: it loops from there
    LIMIT = "limit"  # PREVIEW_MOVES moves (or PREVIEW_STEPS steps) and the program goes on


_CUTS = {
    StopReason.REPEATS: PreviewCut.REPEATS,
    StopReason.MOVE_LIMIT: PreviewCut.LIMIT,
    StopReason.STEP_LIMIT: PreviewCut.LIMIT,
}


@dataclass(frozen=True)
class PathPlan:
    """A program's preview: its segments in the order they first run (a move made again the same way is drawn
    once), the joints each line's move first takes the arm to (the ghost's pose for the line), the findings,
    the dry run it came from, and where the preview stops short of the program's end, why (None where it
    runs to its end, an exit or a fault)."""

    segments: tuple[PathSegment, ...]
    targets: MappingProxyType[int, tuple[float, ...]]
    findings: tuple[Finding, ...]
    run: DryRun | None = field(default=None, repr=False)
    cut: PreviewCut | None = None


EMPTY_PLAN = PathPlan((), MappingProxyType({}), ())


def plan_path(
    program: Program,
    params: RobotParameters,
    kinematics: Kinematics,
    start_joints: Sequence[float] | None = None,
    step_limit: int = PREVIEW_STEPS,
    move_limit: int = PREVIEW_MOVES,
) -> PathPlan:
    """Dry-run `program` (past unreachable targets) from `start_joints` (default: the power-on angles) and
    turn its moves into a path, up to where a loop repeats itself or `move_limit`. Pure computation: meant
    for a worker thread, with a `kinematics` of its own (a backend's state is not shared between threads)."""
    start = tuple(float(v) for v in (start_joints if start_joints is not None else params.power_on_angles))
    run = dry_run(program, params, kinematics=kinematics, start_joints=start, step_limit=step_limit,
                  keep_going=True, move_limit=move_limit, stop_on_repeat=True)  # fmt: skip
    segments: list[PathSegment] = []
    drawn: set[tuple[object, ...]] = set()  # a move run again the same way (a loop's round) is drawn once
    targets: dict[int, tuple[float, ...]] = {}
    findings: dict[tuple[str, int], Finding] = {}
    joints, here = start, _xyz(kinematics.fk(start))
    for move in run.moves:
        if move.line is None or move.pose is None:
            continue
        points = _points(move, joints, here, kinematics)
        placed = move.reachable and move.within_limits
        key = (move.line, move.kind, placed, points.tobytes())
        if key not in drawn:
            drawn.add(key)
            segments.append(PathSegment(move.kind, points, move.line, placed))
        finding = _finding(move, params)
        if finding is not None:
            findings.setdefault((finding.code, finding.line), finding)
        if move.reachable:
            targets.setdefault(move.line, move.joints)
            joints, here = move.joints, points[-1]
    ordered = tuple(sorted(findings.values(), key=lambda f: (f.line, f.code)))
    return PathPlan(tuple(segments), MappingProxyType(targets), ordered, run, _CUTS.get(run.stop))


def _xyz(pose: Pose) -> np.ndarray:
    return np.array([pose.x, pose.y, pose.z], dtype=float)


def _points(move: PlannedMove, before: tuple[float, ...], here: np.ndarray, kin: Kinematics) -> np.ndarray:
    assert move.pose is not None
    end = _xyz(move.pose)
    if move.kind is MoveKind.ARC:
        return np.array([[p.x, p.y, p.z] for p in move.path], dtype=float)
    if move.kind is MoveKind.LINE or not move.reachable:
        return np.vstack((here, end))
    # Joint and point-to-point moves: the joints run together from start to end, so the TCP's path is the
    # forward kinematics of their straight line in joint space.
    travel = max((abs(b - a) for a, b in zip(before, move.joints, strict=True)), default=0.0)
    count = min(max(math.ceil(travel / JOINT_STEP_DEG), 1), JOINT_POINTS_MAX)
    a, b = np.asarray(before, dtype=float), np.asarray(move.joints, dtype=float)
    inside = [_xyz(kin.fk(a + (b - a) * (i / count))) for i in range(1, count)]
    return np.vstack((here, *inside, end))


def _deg(value: float) -> str:
    text = f"{value:.3f}".rstrip("0").rstrip(".")
    return "0" if text == "-0" else text


def _finding(move: PlannedMove, params: RobotParameters) -> Finding | None:
    assert move.line is not None
    if not move.reachable:
        what_en = "a point of this arc" if move.kind is MoveKind.ARC else "this target"
        what_zh = "此圆弧上的一点" if move.kind is MoveKind.ARC else "此目标"
        return Finding("P017", SEVERITY["P017"], move.line, 1, Text(
            f"the dry run cannot place {what_en}: the arm cannot reach it within the limits of the "
            "parameter file (the path preview marks it)",
            f"试运行无法定位{what_zh}：在参数文件的限位内，机械臂无法到达（路径预览中已标出）",
        ))  # fmt: skip
    if move.within_limits:
        return None
    for joint, (angle, limit) in enumerate(zip(move.joints, params.limits, strict=True), start=1):
        if not limit.contains(angle):
            span = f"{_deg(limit.negative)}° … {_deg(limit.positive)}°"
            return Finding("P010", SEVERITY["P010"], move.line, 1, Text(
                f"the dry run takes J{joint} to {_deg(angle)}° here, outside the soft limits {span} of the "
                "parameter file",
                f"试运行在此将 J{joint} 移到 {_deg(angle)}°，超出参数文件的软限位 {span}",
            ))  # fmt: skip
    return None
