"""Backend choice (Pinocchio where it imports, NumPy everywhere, the environment variable) and agreement."""

from __future__ import annotations

import sys
from collections.abc import Callable

import numpy as np
import pytest

from app.robot.kinematics import (
    BACKEND_VARIABLE,
    BackendUnavailable,
    CartesianAxis,
    available_backends,
    make_kinematics,
)
from app.robot.params.model import RobotParameters

pytestmark = pytest.mark.kinematics  # on the backend in use: scripts/test.sh runs it on NumPy too

Sampler = Callable[[int, int], np.ndarray]
POWER_ON = (0.0, 0.0, -90.0, 0.0, -90.0, 0.0)
needs_pinocchio = pytest.mark.skipif(
    "pinocchio" not in available_backends(), reason="the pinocchio backend does not import here"
)


def test_numpy_is_always_available() -> None:
    assert "numpy" in available_backends()


def test_default_is_the_first_available(params: RobotParameters, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv(BACKEND_VARIABLE, raising=False)
    assert make_kinematics(params).name == available_backends()[0]


@pytest.mark.parametrize("name", available_backends())
def test_environment_variable_forces_a_backend(
    params: RobotParameters, monkeypatch: pytest.MonkeyPatch, name: str
) -> None:
    monkeypatch.setenv(BACKEND_VARIABLE, f" {name.upper()} ")
    assert make_kinematics(params).name == name


def test_an_explicit_backend_wins_over_the_environment(
    params: RobotParameters, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv(BACKEND_VARIABLE, "no-such-backend")
    assert make_kinematics(params, "numpy").name == "numpy"


@pytest.mark.parametrize("where", ["argument", "environment"])
def test_unknown_backend_names_the_choices(
    params: RobotParameters, monkeypatch: pytest.MonkeyPatch, where: str
) -> None:
    if where == "environment":
        monkeypatch.setenv(BACKEND_VARIABLE, "eigen")
    with pytest.raises(ValueError, match="pinocchio, numpy"):
        make_kinematics(params, "eigen" if where == "argument" else None)


def test_numpy_in_the_environment_runs_everything_as_without_pinocchio(
    params: RobotParameters, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv(BACKEND_VARIABLE, "numpy")
    assert available_backends() == ["numpy"]
    assert make_kinematics(params).name == "numpy"
    with pytest.raises(BackendUnavailable, match="switched off here by ROBOTANNO_KINEMATICS=numpy"):
        make_kinematics(params, "pinocchio")
    monkeypatch.setenv(BACKEND_VARIABLE, "pinocchio")
    assert available_backends()[-1] == "numpy"  # insisting on Pinocchio does not switch NumPy off


def test_without_pinocchio_numpy_runs(params: RobotParameters, monkeypatch: pytest.MonkeyPatch) -> None:
    # As on Windows, where PyPI has no wheels of `pin`: importing it fails.
    monkeypatch.setitem(sys.modules, "pinocchio", None)
    monkeypatch.delenv(BACKEND_VARIABLE, raising=False)
    assert available_backends() == ["numpy"]
    assert make_kinematics(params).name == "numpy"
    with pytest.raises(BackendUnavailable, match="pin"):
        make_kinematics(params, "pinocchio")


@needs_pinocchio
def test_both_backends_agree_on_random_poses(params: RobotParameters, sample_joints: Sampler) -> None:
    fast, plain = make_kinematics(params, "pinocchio"), make_kinematics(params, "numpy")
    seeds = sample_joints(200, 32)
    for joints, seed in zip(sample_joints(200, 31), seeds, strict=True):
        q, s = tuple(joints.tolist()), tuple(seed.tolist())
        assert fast.fk(q).as_tuple() == pytest.approx(plain.fk(q).as_tuple(), abs=1e-9)
        for a, b in zip(fast.frames(q), plain.frames(q), strict=True):
            assert np.allclose(a, b, atol=1e-9)
        target = plain.fk(q)
        assert fast.ik(target, s).joints == pytest.approx(plain.ik(target, s).joints, abs=1e-7)
        step_fast = fast.cartesian_step(q, CartesianAxis.Z, 20.0, 0.05)
        step_plain = plain.cartesian_step(q, CartesianAxis.Z, 20.0, 0.05)
        assert (step_fast is None) == (step_plain is None)
        if step_fast is not None and step_plain is not None:
            assert step_fast == pytest.approx(step_plain, abs=1e-7)
