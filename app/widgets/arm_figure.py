"""One arm drawn in a GLViewWidget (the live arm or its ghost): its items built once, moved by transforms."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pyqtgraph.opengl as gl
from pyqtgraph.opengl import shaders
from PySide6.QtGui import QMatrix4x4

from app.widgets import arm_colours as colours
from app.widgets.arm_meshes import ArmShape, triad_lines
from app.widgets.arm_solids import SolidsItem

_SHADER_NAME = "robotanno_headlight"


def headlight_shader() -> shaders.ShaderProgram:
    """Two-sided lighting from the camera with some ambient light: pyqtgraph's `shaded` lights from behind
    the view, leaving the faces turned to the camera nearly black."""
    known = shaders.ShaderProgram.names.get(_SHADER_NAME)
    if known is not None:
        return known
    return shaders.ShaderProgram(
        _SHADER_NAME,
        [
            shaders.VertexShader("""
                uniform mat4 u_mvp;
                uniform mat3 u_normal;
                attribute vec4 a_position;
                attribute vec3 a_normal;
                attribute vec4 a_color;
                varying vec4 v_color;
                varying vec3 v_normal;
                void main() {
                    v_normal = normalize(u_normal * a_normal);
                    v_color = a_color;
                    gl_Position = u_mvp * a_position;
                }
            """),
            shaders.FragmentShader("""
                #ifdef GL_ES
                precision mediump float;
                #endif
                varying vec4 v_color;
                varying vec3 v_normal;
                void main() {
                    float p = abs(dot(normalize(v_normal), normalize(vec3(0.35, 0.55, 1.0))));
                    gl_FragColor = vec4(v_color.rgb * (0.45 + 0.55 * p), v_color.a);
                }
            """),
        ],
    )


def matrix(frame: np.ndarray) -> QMatrix4x4:
    return QMatrix4x4(*frame.ravel().tolist())


def _corners(count: int, colour: colours.Rgba) -> np.ndarray:
    return np.broadcast_to(np.asarray(colour, dtype=np.float32), (count, 3, 4))


class ArmFigure:
    """The live arm: one solids item whose part k is the link hanging in frame k with the housing of the joint
    that turns it, each part drawn in its frame on every `place` (one upload at build, none per pose); the
    joint axes, the TCP triad and the base triad (`base_triad` mm long, 0 for none) as one line item.
    `set_joint_colour` tints a joint's housing."""

    def __init__(self, view: gl.GLViewWidget, shape: ArmShape, base_triad: float = 0.0) -> None:
        self._view = view
        self._shape = shape
        self._joint_colours: list[colours.Rgba] = [colours.JOINT_COLOURS[colours.LimitState.FREE]] * len(
            shape.housings
        )
        self._solids = SolidsItem([self._piece(k) for k in range(len(shape.links))], headlight_shader())
        axis_points = np.concatenate(shape.axes)
        triad_points, triad_rgba = triad_lines(shape.triad)
        base_points, base_rgba = (
            triad_lines(base_triad) if base_triad > 0 else (np.zeros((0, 3)), np.zeros((0, 4)))
        )
        self._line_points = (axis_points, triad_points, base_points.astype(np.float32))
        rgba = np.concatenate(
            [np.tile(np.asarray(colours.AXIS_LINE, np.float32), (len(axis_points), 1)), triad_rgba, base_rgba]
        )
        self._lines = gl.GLLinePlotItem(pos=np.zeros((len(rgba), 3)), color=rgba, width=1.5, mode="lines")
        self.items: list[gl.GLGraphicsItem.GLGraphicsItem] = [self._solids, self._lines]
        for item in self.items:
            view.addItem(item)

    def _piece(self, k: int) -> tuple[np.ndarray, np.ndarray]:
        link = self._shape.links[k]
        link_colour = colours.PEDESTAL if k == 0 else colours.LINK
        if k == 0:
            return link, _corners(len(link), link_colour)
        housing = self._shape.housings[k - 1]
        triangles = np.concatenate([link, housing])
        rgba = np.concatenate(
            [_corners(len(link), link_colour), _corners(len(housing), self._joint_colours[k - 1])]
        )
        return triangles, rgba

    def place(self, frames: Sequence[np.ndarray]) -> None:
        """Base, J1…J6, TCP frames: part k rides on frame k."""
        self._solids.set_frames(frames)
        axis_points, triad_points, base_points = self._line_points
        placed = [
            _transformed(axis_points[2 * j : 2 * j + 2], frames[j + 1]) for j in range(len(axis_points) // 2)
        ]
        placed += [_transformed(triad_points, frames[7]), base_points]
        self._lines.setData(pos=np.concatenate(placed).astype(np.float32))

    def set_joint_colour(self, joint_index: int, colour: colours.Rgba) -> None:
        if self._joint_colours[joint_index] == colour:
            return
        self._joint_colours[joint_index] = colour
        self._solids.set_colours(joint_index + 1, self._piece(joint_index + 1)[1])

    def remove(self) -> None:
        for item in self.items:
            self._view.removeItem(item)
        self.items = []


class GhostFigure:
    """The translucent arm at a target: the live arm's parts in one colour, in one solids item placed
    when the target changes."""

    def __init__(self, view: gl.GLViewWidget, shape: ArmShape) -> None:
        self._view = view
        parts = [
            np.concatenate([link, shape.housings[k - 1]]) if k else link for k, link in enumerate(shape.links)
        ]
        self._mesh = SolidsItem(
            [(part, _corners(len(part), colours.GHOST)) for part in parts], headlight_shader(), "translucent"
        )
        self._mesh.setDepthValue(10)  # after the opaque items, so they show through it
        self._mesh.setVisible(False)
        self.items = [self._mesh]
        view.addItem(self._mesh)

    def place(self, frames: Sequence[np.ndarray] | None) -> None:
        if frames is None:
            self._mesh.setVisible(False)
            return
        self._mesh.set_frames(frames)
        self._mesh.setVisible(True)

    def remove(self) -> None:
        self._view.removeItem(self._mesh)
        self.items = []


def _transformed(points: np.ndarray, frame: np.ndarray) -> np.ndarray:
    """Points (…, 3) in a frame's coordinates to the base frame's."""
    return points @ frame[:3, :3].T + frame[:3, 3]
