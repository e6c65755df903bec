"""What the 3D view draws, without a display: link solids from the kinematics' frames, path styles, dashes."""

from __future__ import annotations

import numpy as np
import pytest

from app.program.dry_run import MoveKind
from app.program.path_points import PathSegment
from app.robot.kinematics import make_kinematics
from app.robot.kinematics.geometry import ArmGeometry
from app.robot.params.document import vendor_parameters
from app.robot.params.model import JointLimit
from app.widgets import arm_colours
from app.widgets.arm_colours import LimitState, limit_state
from app.widgets.arm_meshes import arm_shape, link_boxes, local_offsets
from app.widgets.arm_path import PATH_COLOURS, LineStyle, dashes, many_dashes, pairs, path_geometry

PARAMS = vendor_parameters()
KIN = make_kinematics(PARAMS)
GEOMETRY = ArmGeometry.from_dh(PARAMS.dh)


def test_each_link_hangs_in_its_frame_as_the_section_8_offsets_say():
    offsets = local_offsets(KIN.frames((0.0,) * 6))
    expected = [(0.0, 0.0, 0.0), *GEOMETRY.joint_offsets[1:], GEOMETRY.tcp_offset]
    assert np.allclose(offsets, expected)
    # The offsets are fixed in their frames: the same at any pose.
    assert np.allclose(local_offsets(KIN.frames((30.0, -20.0, -70.0, 45.0, -60.0, 90.0))), expected)


def test_a_link_box_spans_its_offset_column_first():
    triangles = link_boxes((80.0, 0.0, 203.0), width=20.0)
    assert triangles.shape == (24, 3, 3)  # two boxes: the column and the shoulder
    corners = triangles.reshape(-1, 3)
    assert corners.min(axis=0) == pytest.approx((-10.0, -10.0, 0.0))  # no box below the joint's origin
    assert corners.max(axis=0) == pytest.approx((90.0, 10.0, 213.0))
    assert link_boxes((0.0, 0.0, 0.0), width=20.0).shape == (0, 3, 3)


def test_the_arm_shape_has_a_solid_per_frame_and_a_housing_per_joint():
    shape = arm_shape(KIN.frames((0.0,) * 6), GEOMETRY.reach)
    assert len(shape.links) == 7 and len(shape.housings) == 6 and len(shape.axes) == 6
    assert all(len(t) for t in shape.links)


@pytest.mark.parametrize(
    ("angle", "state"),
    [(0.0, LimitState.FREE), (80.99, LimitState.FREE), (81.01, LimitState.NEAR), (-81.01, LimitState.NEAR),
     (89.99, LimitState.NEAR), (90.0, LimitState.AT), (-90.0, LimitState.AT), (120.0, LimitState.AT)],
)  # fmt: skip
def test_limit_states_at_five_percent_of_the_span_and_at_the_limit(angle, state):
    assert limit_state(angle, JointLimit(-90.0, 90.0)) is state


def test_dashes_cover_half_the_line():
    pieces = dashes(np.array([[0.0, 0.0, 0.0], [100.0, 0.0, 0.0]]), dash=10.0)
    assert len(pieces) == 10  # five dashes as pairs
    lengths = np.linalg.norm(pieces[1::2] - pieces[0::2], axis=1)
    assert lengths == pytest.approx([10.0] * 5)
    assert pieces[0].tolist() == [0.0, 0.0, 0.0] and pieces[2].tolist() == [20.0, 0.0, 0.0]


def test_path_segments_are_sorted_into_styles_with_their_targets():
    a, b, c, d = np.array([[0, 0, 0], [100, 0, 0], [100, 100, 0], [0, 100, 0]], dtype=float)
    arc = np.array([b + 50 * np.array([np.sin(t), 1 - np.cos(t), 0]) for t in np.linspace(0, np.pi, 9)])
    geometry = path_geometry(
        [
            PathSegment(MoveKind.JOINT, np.array([a, b]), 3, True),
            (MoveKind.ARC, arc, 5, True),
            (MoveKind.LINE, np.array([c, d]), 6, True),
            (MoveKind.LINE, np.array([d, d + 50]), 9, False),
        ]
    )
    assert set(geometry.pieces) == {LineStyle.DASHED, LineStyle.ARC, LineStyle.SOLID, LineStyle.UNREACHABLE}
    assert len(geometry.pieces[LineStyle.ARC]) == 2 * 8  # every sampled step of the arc
    assert len(geometry.pieces[LineStyle.SOLID]) == 2
    assert geometry.lines == (3, 5, 6, 9)
    assert geometry.reachable == (True, True, True, False)
    assert np.allclose(geometry.targets, [b, arc[-1], d, d + 50])
    assert path_geometry([]).targets.shape == (0, 3)


def test_the_dashes_of_many_moves_start_afresh_at_each_move():
    first = np.array([[0.0, 0.0, 0.0], [30.0, 0.0, 0.0]])
    second = np.array([[100.0, 0.0, 0.0], [100.0, 15.0, 0.0], [100.0, 30.0, 0.0]])
    pieces = many_dashes([first, np.zeros((1, 3)), second], dash=10.0)
    expected = [
        [0, 0, 0], [10, 0, 0], [20, 0, 0], [30, 0, 0], [100, 0, 0], [100, 10, 0], [100, 20, 0], [100, 30, 0]
    ]  # fmt: skip
    assert np.allclose(pieces, expected)
    assert pairs([first, second]).tolist() == [
        [0, 0, 0], [30, 0, 0], [100, 0, 0], [100, 15, 0], [100, 15, 0], [100, 30, 0]
    ]  # fmt: skip


def test_the_geometry_holds_the_arrays_the_view_draws_as_they_are():
    a, b, c = np.array([[0, 0, 0], [100, 0, 0], [100, 100, 0]], dtype=float)
    geometry = path_geometry(
        [(MoveKind.LINE, np.array([a, b]), 1, True), (MoveKind.LINE, np.array([b, c]), 2, False)]
    )
    assert geometry.line_points.dtype == np.float32 and geometry.line_colours.dtype == np.float32
    assert geometry.line_points.tolist() == [[0, 0, 0], [100, 0, 0], [100, 0, 0], [100, 100, 0]]
    solid, unreachable = PATH_COLOURS[LineStyle.SOLID], PATH_COLOURS[LineStyle.UNREACHABLE]
    assert np.allclose(geometry.line_colours, [solid, solid, unreachable, unreachable])
    targets = [arm_colours.TARGET, arm_colours.PATH_UNREACHABLE]
    assert np.allclose(geometry.target_colours, targets)
