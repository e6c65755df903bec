"""The 3D arm view draws only what changed: a repeated position (a standing arm's polls) starts no glide; the
solids' flat normals face outwards."""

from __future__ import annotations

import numpy as np
import pytest

from app.robot.kinematics import make_kinematics
from app.robot.params.document import vendor_parameters
from app.widgets.arm_meshes import box
from app.widgets.arm_solids import face_normals
from app.widgets.arm_view import ArmView, opengl_problem

PARAMS = vendor_parameters()
POWER_ON = tuple(PARAMS.power_on_angles)


@pytest.fixture
def view(qtbot, qapp) -> ArmView:
    problem = opengl_problem()
    if problem is not None:
        pytest.skip(f"needs OpenGL (run under xvfb-run): {problem}")
    widget = ArmView()
    qtbot.addWidget(widget)
    widget.resize(320, 240)
    widget.show()
    qtbot.waitExposed(widget)
    widget.set_kinematics(make_kinematics(PARAMS), PARAMS)
    return widget


def test_a_repeated_position_starts_no_glide(view, qtbot):
    moved = (10.0, *POWER_ON[1:])
    view.set_joints(moved)
    assert view.gliding
    qtbot.waitUntil(lambda: not view.gliding, timeout=2000)
    view.set_joints(moved)
    assert not view.gliding
    assert view.displayed_joints == moved
    view.set_joints(POWER_ON)  # a new one still glides
    assert view.gliding


def test_flat_normals_point_out_of_a_box():
    triangles = box((0.0, 0.0, 0.0), (2.0, 2.0, 2.0))
    normals = face_normals(triangles)
    centres = triangles.mean(axis=1)
    assert normals.shape == triangles.shape
    assert np.allclose(np.linalg.norm(normals, axis=2), 1.0)
    assert (np.einsum("ij,ij->i", normals[:, 0], centres) > 0).all()
