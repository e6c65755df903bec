"""The three-point arc: the circle through the current point, G22's and G23's; the orientation along it."""

from __future__ import annotations

import math

import pytest

from app.program.arc import arc_path
from app.robot.kinematics.base import Pose

pytestmark = pytest.mark.kinematics  # on the backend in use: scripts/test.sh runs it on NumPy too

# the vendor's example: current point, G22, G23
START = Pose(200, 0, 200, -180, 150, 0)
SECOND = Pose(300, 100, 200, -180, 150, 90)
THIRD = Pose(400, 0, 200, -180, 150, 300)


def circle_of(a: Pose, b: Pose, c: Pose) -> tuple[tuple[float, float, float], float]:
    """Centre and radius of the circle through three points in a plane z = const (for the check)."""
    (ax, ay), (bx, by), (cx, cy) = (a.x, a.y), (b.x, b.y), (c.x, c.y)
    d = 2 * (ax * (by - cy) + bx * (cy - ay) + cx * (ay - by))
    ux = ((ax**2 + ay**2) * (by - cy) + (bx**2 + by**2) * (cy - ay) + (cx**2 + cy**2) * (ay - by)) / d
    uy = ((ax**2 + ay**2) * (cx - bx) + (bx**2 + by**2) * (ax - cx) + (cx**2 + cy**2) * (bx - ax)) / d
    return (ux, uy, a.z), math.hypot(ax - ux, ay - uy)


def near(p: Pose, q: Pose) -> float:
    return math.dist((p.x, p.y, p.z), (q.x, q.y, q.z))


def test_degree_arc_runs_through_the_second_point_to_the_third() -> None:
    path = arc_path(START, SECOND, THIRD, None, 1.0)
    assert path is not None
    centre, radius = circle_of(START, SECOND, THIRD)
    assert path.radius == pytest.approx(radius)
    for pose in path.poses:
        assert math.dist((pose.x, pose.y, pose.z), centre) == pytest.approx(radius)
    assert near(path.poses[-1], THIRD) < 1e-6
    assert min(near(p, SECOND) for p in path.poses) < 1.0
    assert path.length == pytest.approx(math.pi * radius)  # half the circle here
    assert max(near(p, q) for p, q in zip(path.poses, path.poses[1:], strict=False)) <= 1.0 + 1e-9


def test_orientation_is_each_points_own_where_the_arc_passes_it() -> None:
    path = arc_path(START, SECOND, THIRD, None, 1.0)
    assert path is not None
    at_second = min(path.poses, key=lambda p: near(p, SECOND))
    assert (at_second.b, at_second.c) == pytest.approx((150.0, 90.0), abs=1.0)
    end = path.poses[-1]
    assert end.b == pytest.approx(150.0) and abs(math.remainder(end.c - THIRD.c, 360.0)) < 1e-6


@pytest.mark.parametrize("degrees", [90.0, 300.0, -45.0])
def test_degree_n_runs_n_degrees_along_the_circle(degrees: float) -> None:
    path = arc_path(START, SECOND, THIRD, degrees, 2.0)
    assert path is not None
    centre, radius = circle_of(START, SECOND, THIRD)
    end = path.poses[-1]
    start_angle = math.atan2(START.y - centre[1], START.x - centre[0])
    end_angle = math.atan2(end.y - centre[1], end.x - centre[0])
    # start → second turns clockwise seen from above in this example
    turned = math.degrees(start_angle - end_angle) % 360.0
    assert turned == pytest.approx(degrees % 360.0)
    assert path.length == pytest.approx(radius * math.radians(abs(degrees)))


def test_points_on_one_line_make_no_circle() -> None:
    assert arc_path(START, Pose(300, 0, 200, 0, 180, 0), Pose(400, 0, 200, 0, 180, 0), None, 1.0) is None
    assert arc_path(START, START, THIRD, None, 1.0) is None
