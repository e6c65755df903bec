"""The section 8 chain as a Pinocchio model: the fast backend where the `pin` package installs."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pinocchio

from app.robot.kinematics.geometry import JOINT_AXES, ArmGeometry


class PinocchioChain:
    """One revolute joint per row of section 8's table, placed at its offset and turning about its axis
    (lengths stay in mm: Pinocchio is unit-agnostic), plus an operational frame at the TCP."""

    name = "pinocchio"

    def __init__(self, geometry: ArmGeometry) -> None:
        model = pinocchio.Model()
        parent = 0
        for index, (axis, offset) in enumerate(zip(JOINT_AXES, geometry.joint_offsets, strict=True), start=1):
            parent = model.addJoint(
                parent,
                pinocchio.JointModelRevoluteUnaligned(*axis),
                pinocchio.SE3(np.eye(3), np.array(offset, dtype=float)),
                f"J{index}",
            )
        tcp = pinocchio.Frame(
            "TCP",
            parent,
            pinocchio.SE3(np.eye(3), np.array(geometry.tcp_offset, dtype=float)),
            pinocchio.FrameType.OP_FRAME,
        )
        self._tcp_id = model.addFrame(tcp)
        self._model = model
        self._data = model.createData()

    def tcp(self, q: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
        model, data = self._model, self._data
        pinocchio.forwardKinematics(model, data, np.array(q, dtype=float))
        placement = pinocchio.updateFramePlacement(model, data, self._tcp_id)
        return placement.rotation, placement.translation

    def tcp_rows(self, q: Sequence[float]) -> list[list[float]]:
        model, data = self._model, self._data
        pinocchio.forwardKinematics(model, data, np.array(q, dtype=float))
        return pinocchio.updateFramePlacement(model, data, self._tcp_id).homogeneous.tolist()

    def tcp_jacobian(self, q: Sequence[float]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        model, data = self._model, self._data
        pinocchio.computeJointJacobians(model, data, np.array(q, dtype=float))
        placement = pinocchio.updateFramePlacement(model, data, self._tcp_id)
        jacobian = pinocchio.getFrameJacobian(model, data, self._tcp_id, pinocchio.LOCAL_WORLD_ALIGNED)
        return placement.rotation, placement.translation, jacobian

    def frames(self, q: Sequence[float]) -> list[np.ndarray]:
        model, data = self._model, self._data
        pinocchio.forwardKinematics(model, data, np.array(q, dtype=float))
        tcp = pinocchio.updateFramePlacement(model, data, self._tcp_id)
        return [placement.homogeneous for placement in data.oMi.tolist()] + [tcp.homogeneous]
