"""Benchmarks of the kinematics on each backend here: forward, inverse (near and far), success, jog steps."""

from __future__ import annotations

import math
import statistics
import time
from collections.abc import Callable

import numpy as np
from harness import Benchmark, benchmark, median_seconds

from app.robot.kinematics import CartesianAxis, Pose, available_backends, make_kinematics
from app.robot.kinematics.backends import make_chain, parse_backend
from app.robot.kinematics.dls import DlsSettings, solve_dls
from app.robot.kinematics.geometry import ArmGeometry
from app.robot.kinematics.orientation import matrix_from_abc
from app.robot.params.document import vendor_parameters

_PARAMS = vendor_parameters()
_LOWER = np.array([limit.negative for limit in _PARAMS.limits])
_UPPER = np.array([limit.positive for limit in _PARAMS.limits])
_POWER_ON = tuple(_PARAMS.power_on_angles)
_SOME_JOINTS = (10.0, 20.0, -80.0, 30.0, -60.0, 40.0)


def _joints(n: int, seed: int) -> list[tuple[float, ...]]:
    return [tuple(row) for row in np.random.default_rng(seed).uniform(_LOWER, _UPPER, (n, 6)).tolist()]


def _median_per_call(calls: list[Callable[[], object]]) -> float:
    """Median wall time (µs) of calls that each run once."""
    samples = []
    for call in calls:
        start = time.perf_counter()
        call()
        samples.append(time.perf_counter() - start)
    return 1e6 * statistics.median(samples)


def _suite(backend: str) -> list[Benchmark]:
    kin = make_kinematics(_PARAMS, backend)

    @benchmark(f"fk_us_{backend}", "µs", "< 15" if backend == "pinocchio" else "< 60")
    def fk_us() -> float:
        """TCP pose (X Y Z A B C) of one joint vector, median of 5,000 calls."""
        return 1e6 * median_seconds(lambda: kin.fk(_SOME_JOINTS), repeat=5000)

    @benchmark(f"frames_us_{backend}", "µs", "< 30" if backend == "pinocchio" else "< 60")
    def frames_us() -> float:
        """All eight placements (base, J1…J6, TCP), median of 5,000 calls."""
        return 1e6 * median_seconds(lambda: kin.frames(_SOME_JOINTS), repeat=5000)

    @benchmark(f"ik_us_{backend}", "µs", "< 300")
    def ik_us() -> float:
        """From the current joints to a target a few degrees of joint motion away, median of 1,000."""
        rng = np.random.default_rng(41)
        calls = []
        for q in _joints(1000, 42):
            near = np.clip(np.add(q, rng.normal(0.0, 2.0, 6)), _LOWER, _UPPER).tolist()
            target = kin.fk(near)
            calls.append(lambda target=target, q=q: kin.ik(target, q))
        return _median_per_call(calls)

    @benchmark(f"ik_far_us_{backend}", "µs", "< 2000")
    def ik_far_us() -> float:
        """From the power-on pose to a random reachable target, median of 1,000."""
        targets = [kin.fk(q) for q in _joints(1000, 43)]
        return _median_per_call([lambda target=target: kin.ik(target, _POWER_ON) for target in targets])

    @benchmark(f"ik_success_rate_{backend}", "", ">= 0.99")
    def ik_success_rate() -> float:
        """Share of 2,000 random reachable targets solved from the power-on pose to 0.01 mm and 0.01°."""
        solved = 0
        for q in _joints(2000, 44):
            target = kin.fk(q)
            result = kin.ik(target, _POWER_ON)
            if result.joints is None:
                continue
            reached = kin.fk(result.joints)
            relative = matrix_from_abc(reached.a, reached.b, reached.c).T @ matrix_from_abc(
                target.a, target.b, target.c
            )
            angle = math.degrees(math.acos(min(1.0, (float(np.trace(relative)) - 1.0) / 2.0)))
            solved += math.dist(reached.as_tuple()[:3], target.as_tuple()[:3]) < 0.01 and angle < 0.01
        return solved / 2000

    chain = make_chain(ArmGeometry.from_dh(_PARAMS.dh), parse_backend(backend))
    settings = DlsSettings(length_scale_mm=ArmGeometry.from_dh(_PARAMS.dh).reach)

    def dls(target: Pose, index: int) -> bool:
        restarts = np.random.default_rng(index).uniform(np.radians(_LOWER), np.radians(_UPPER), (10, 6))
        outcome = solve_dls(
            chain, matrix_from_abc(target.a, target.b, target.c), np.array(target.as_tuple()[:3]),
            [np.radians(_POWER_ON), *restarts], np.radians(_LOWER), np.radians(_UPPER), settings,
        )  # fmt: skip
        return outcome.converged

    @benchmark(f"dls_far_us_{backend}", "µs")
    def dls_far_us() -> float:
        """The numeric fallback alone (no closed form), power-on pose to a random target, median of 300."""
        targets = [kin.fk(q) for q in _joints(300, 45)]
        return _median_per_call([lambda t=t, i=i: dls(t, i) for i, t in enumerate(targets)])

    @benchmark(f"dls_success_rate_{backend}", "")
    def dls_success_rate() -> float:
        """Share of 300 random reachable targets the numeric fallback alone solves (10 restarts at most)."""
        return sum(dls(kin.fk(q), i) for i, q in enumerate(_joints(300, 45))) / 300

    @benchmark(f"jog_step_us_{backend}", "µs", "< 1000")
    def jog_step_us() -> float:
        """One Cartesian jog step (TX, 2 mm), median of 2,000."""
        return 1e6 * median_seconds(
            lambda: kin.cartesian_step(_SOME_JOINTS, CartesianAxis.X, 100.0, 0.02), repeat=2000
        )

    return [fk_us, frames_us, ik_us, ik_far_us, ik_success_rate, dls_far_us, dls_success_rate, jog_step_us]


# The runner collects Benchmark objects from the module's names: one set per backend that imports here.
globals().update({bench.name: bench for backend in available_backends() for bench in _suite(backend)})
