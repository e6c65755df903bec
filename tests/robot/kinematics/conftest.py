"""Test material for the kinematics: the vendor's parameters, the backends to run on, random joint angles."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

from app.robot.kinematics import Kinematics, available_backends, forced_backend, make_kinematics
from app.robot.params.document import vendor_parameters
from app.robot.params.model import RobotParameters

JointSampler = Callable[[int, int], np.ndarray]


def backends_under_test() -> list[str]:
    """Every backend that works here, or only the one that ROBOTANNO_KINEMATICS forces (CI runs both)."""
    forced = forced_backend().lower()
    return [forced] if forced else available_backends()


@pytest.fixture(scope="session")
def params() -> RobotParameters:
    return vendor_parameters()


@pytest.fixture(params=backends_under_test())
def kin(request: pytest.FixtureRequest, params: RobotParameters) -> Kinematics:
    return make_kinematics(params, request.param)


@pytest.fixture(scope="session")
def sample_joints(params: RobotParameters) -> JointSampler:
    """`sample_joints(n, seed)`: n joint tuples (°) drawn uniformly within the soft limits, as rows."""
    lower = np.array([limit.negative for limit in params.limits])
    upper = np.array([limit.positive for limit in params.limits])

    def sample(n: int, seed: int) -> np.ndarray:
        return np.random.default_rng(seed).uniform(lower, upper, size=(n, 6))

    return sample
