"""Choosing the kinematics backend: Pinocchio where it imports, NumPy everywhere, or as forced by name."""

from __future__ import annotations

import os
from enum import Enum

from app.robot.kinematics.arm import ArmKinematics
from app.robot.kinematics.base import Kinematics
from app.robot.kinematics.chain import Chain
from app.robot.kinematics.geometry import ArmGeometry
from app.robot.kinematics.numpy_chain import NumpyChain
from app.robot.params.model import RobotParameters

# ROBOTANNO_KINEMATICS=numpy runs everything as where Pinocchio does not install (Windows): CI's second run.
# ROBOTANNO_KINEMATICS=pinocchio insists on Pinocchio. Read by `forced_backend` only.
BACKEND_VARIABLE = "ROBOTANNO_KINEMATICS"


class Backend(Enum):
    PINOCCHIO = "pinocchio"
    NUMPY = "numpy"


class BackendUnavailable(RuntimeError):
    """The backend asked for does not import on this machine (PyPI has no Windows wheels of `pin`)."""


def forced_backend() -> str:
    """The backend ROBOTANNO_KINEMATICS names, as written ("" where it is unset): the one place it is read."""
    return os.environ.get(BACKEND_VARIABLE, "").strip()


def _pinocchio_switched_off() -> bool:
    return forced_backend().lower() == Backend.NUMPY.value


def _pinocchio_imports() -> bool:
    if _pinocchio_switched_off():
        return False  # as if `pin` were not installed: the whole application then runs on NumPy
    try:
        import pinocchio  # noqa: F401
    except ImportError:
        return False
    return True


def available_backends() -> list[str]:
    """Names of the backends that work here, the preferred first."""
    names = [Backend.NUMPY.value]
    if _pinocchio_imports():
        names.insert(0, Backend.PINOCCHIO.value)
    return names


def parse_backend(name: str) -> Backend:
    """A backend by its name (case and surrounding spaces ignored); ValueError naming the choices."""
    try:
        return Backend(name.strip().lower())
    except ValueError:
        choices = ", ".join(b.value for b in Backend)
        raise ValueError(f"unknown kinematics backend {name!r}: choose one of {choices}") from None


def make_kinematics(params: RobotParameters, backend: str | None = None) -> Kinematics:
    """The arm's kinematics for these parameters on `backend`, else on the one the environment variable
    ROBOTANNO_KINEMATICS names, else on Pinocchio where it imports, else on NumPy. ValueError for an
    unknown name, BackendUnavailable for Pinocchio where it does not import."""
    name = backend or forced_backend() or available_backends()[0]
    return ArmKinematics(params, make_chain(ArmGeometry.from_dh(params.dh), parse_backend(name)))


def make_chain(geometry: ArmGeometry, backend: Backend) -> Chain:
    """The bare chain of one backend (what `ArmKinematics` and the numeric solver run on)."""
    if backend is Backend.NUMPY:
        return NumpyChain(geometry)
    if _pinocchio_switched_off():
        raise BackendUnavailable(f"the pinocchio backend is switched off here by {BACKEND_VARIABLE}=numpy")
    if not _pinocchio_imports():
        raise BackendUnavailable("the pinocchio backend needs the `pin` package, which is not installed here")
    # Imported only here: importing it costs time, and it is absent on Windows.
    from app.robot.kinematics.pinocchio_chain import PinocchioChain

    return PinocchioChain(geometry)
