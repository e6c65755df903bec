"""One arm drawn in a GLViewWidget (the live arm or its ghost): its items built once, moved by transforms."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pyqtgraph.opengl as gl
from pyqtgraph.opengl import shaders
from PySide6.QtGui import QMatrix4x4

from app.widgets import arm_colours as colours
from app.widgets.arm_meshes import ArmShape, triad_lines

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


def _mesh(triangles: np.ndarray, colour: colours.Rgba, ghost: bool) -> gl.GLMeshItem:
    item = gl.GLMeshItem(
        vertexes=triangles,
        color=colour,
        smooth=False,
        shader=headlight_shader(),
        glOptions="translucent" if ghost else "opaque",
    )
    if ghost:
        item.setDepthValue(10)  # after the opaque items, so they show through it
    return item


class ArmFigure:
    """`frames` places it (the eight 4×4 frames of `Kinematics.frames`); `set_joint_colour` tints a joint's
    housing. A ghost figure is translucent and has no axis lines or triad."""

    def __init__(self, view: gl.GLViewWidget, shape: ArmShape, ghost: bool = False) -> None:
        self._view = view
        self._ghost = ghost
        self.items: list[gl.GLGraphicsItem.GLGraphicsItem] = []
        link_colour = colours.GHOST if ghost else colours.LINK
        self._links = []
        for k, triangles in enumerate(shape.links):
            colour = link_colour if (ghost or k > 0) else colours.PEDESTAL
            self._links.append(_mesh(triangles, colour, ghost))
        self._housings = []
        for triangles in shape.housings:
            colour = colours.GHOST if ghost else colours.JOINT_COLOURS[colours.LimitState.FREE]
            self._housings.append(_mesh(triangles, colour, ghost))
        self._axes = []
        self._triad = None
        if not ghost:
            for ends in shape.axes:
                self._axes.append(
                    gl.GLLinePlotItem(pos=ends, color=colours.AXIS_LINE, width=1.0, mode="lines")
                )
            points, rgba = triad_lines(shape.triad)
            self._triad = gl.GLLinePlotItem(pos=points, color=rgba, width=2.0, mode="lines")
        self.items = [*self._links, *self._housings, *self._axes]
        if self._triad is not None:
            self.items.append(self._triad)
        for item in self.items:
            view.addItem(item)

    def place(self, frames: Sequence[np.ndarray]) -> None:
        """Base, J1…J6, TCP frames: link k and joint k's housing and axis ride on frame k."""
        for k, item in enumerate(self._links):
            item.setTransform(matrix(frames[k]))
        for j, item in enumerate(self._housings):
            m = matrix(frames[j + 1])
            item.setTransform(m)
            if self._axes:
                self._axes[j].setTransform(m)
        if self._triad is not None:
            self._triad.setTransform(matrix(frames[7]))

    def set_joint_colour(self, joint_index: int, colour: colours.Rgba) -> None:
        self._housings[joint_index].setColor(colour)

    def set_visible(self, visible: bool) -> None:
        for item in self.items:
            item.setVisible(visible)

    def remove(self) -> None:
        for item in self.items:
            self._view.removeItem(item)
        self.items = []
