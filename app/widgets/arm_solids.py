"""One GL item for an arm's solids: static vertex buffers, one shader pass, one draw per moving part."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from OpenGL import GL
from pyqtgraph.opengl import shaders
from pyqtgraph.opengl.GLGraphicsItem import GLGraphicsItem
from PySide6.QtOpenGL import QOpenGLBuffer


def face_normals(triangles: np.ndarray) -> np.ndarray:
    """Unit normals (n, 3, 3) of flat triangles (n, 3, 3), one per corner."""
    a, b, c = triangles[:, 0], triangles[:, 1], triangles[:, 2]
    normal = np.cross(b - a, c - a)
    length = np.linalg.norm(normal, axis=1, keepdims=True)
    normal = normal / np.where(length > 0, length, 1.0)
    return np.repeat(normal[:, None, :], 3, axis=1).astype(np.float32)


def _matrix(qmatrix: object) -> np.ndarray:
    """A QMatrix4x4 as a row-major numpy 4×4 (its data() is column-major)."""
    return np.array(qmatrix.data(), dtype=np.float64).reshape(4, 4).T  # type: ignore[attr-defined]


class SolidsItem(GLGraphicsItem):
    """Parts (triangles (n, 3, 3) in their own frames, colours (n, 3, 4) per corner) uploaded once; each part
    drawn in its frame (`set_frames`, 4×4 part → base) with the same program, so a new pose costs a few
    uniforms and no upload. `set_colours(k, rgba)` re-uploads the colours (rare: a limit tint)."""

    def __init__(self, parts: Sequence[tuple[np.ndarray, np.ndarray]], shader: shaders.ShaderProgram,
                 gl_options: str = "opaque") -> None:  # fmt: skip
        super().__init__()
        self.setGLOptions(gl_options)
        self._shader = shader
        triangles = [np.asarray(t, dtype=np.float32).reshape(-1, 3, 3) for t, _ in parts]
        counts = [3 * len(t) for t in triangles]
        self._firsts = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(int).tolist()
        self._counts = counts
        self._positions = np.ascontiguousarray(np.concatenate(triangles).reshape(-1, 3))
        self._normals = np.ascontiguousarray(
            np.concatenate([face_normals(t) for t in triangles]).reshape(-1, 3)
        )
        self._colours = np.ascontiguousarray(
            np.concatenate([np.asarray(c, dtype=np.float32).reshape(-1, 4) for _, c in parts])
        )
        self._frames = np.tile(np.eye(4), (len(parts), 1, 1))
        self._buffers: list[QOpenGLBuffer] = []
        self._dirty = {"position", "normal", "colour"}

    def set_frames(self, frames: Sequence[np.ndarray]) -> None:
        self._frames = np.asarray(frames, dtype=np.float64)[: len(self._counts)]
        self.update()

    def set_colours(self, part: int, rgba: np.ndarray) -> None:
        first, count = self._firsts[part], self._counts[part]
        self._colours[first : first + count] = np.asarray(rgba, dtype=np.float32).reshape(-1, 4)
        self._dirty.add("colour")
        self.update()

    def _upload(self) -> None:
        if not self._buffers:
            self._buffers = [QOpenGLBuffer(QOpenGLBuffer.Type.VertexBuffer) for _ in range(3)]
        for name, buffer, data in zip(
            ("position", "normal", "colour"),
            self._buffers,
            (self._positions, self._normals, self._colours),
            strict=True,
        ):
            if name not in self._dirty:
                continue
            if not buffer.isCreated():
                buffer.create()
            buffer.bind()
            if buffer.size() != data.nbytes:
                buffer.allocate(data, data.nbytes)
            else:
                buffer.write(0, data, data.nbytes)
            buffer.release()
        self._dirty.clear()

    def paint(self) -> None:
        if not self._counts or not self._positions.size:
            return
        self.setupGLState()
        if self._dirty:
            self._upload()
        mvp = _matrix(self.mvpMatrix()) @ self._frames  # (parts, 4, 4)
        model_view = _matrix(self.modelViewMatrix())
        normal = np.linalg.inv(model_view[:3, :3]).T @ self._frames[:, :3, :3]
        # Column-major for GL: each matrix transposed.
        mvp_gl = np.ascontiguousarray(mvp.transpose(0, 2, 1), dtype=np.float32)
        normal_gl = np.ascontiguousarray(normal.transpose(0, 2, 1), dtype=np.float32)
        program = self._shader.program()
        enabled = []
        for name, buffer, size in zip(
            ("a_position", "a_normal", "a_color"), self._buffers, (3, 3, 4), strict=True
        ):
            loc = GL.glGetAttribLocation(program, name)
            if loc == -1:
                continue
            buffer.bind()
            GL.glVertexAttribPointer(loc, size, GL.GL_FLOAT, False, 0, None)
            buffer.release()
            GL.glEnableVertexAttribArray(loc)
            enabled.append(loc)
        try:
            with self._shader:
                mvp_loc = GL.glGetUniformLocation(program, "u_mvp")
                normal_loc = GL.glGetUniformLocation(program, "u_normal")
                for k, (first, count) in enumerate(zip(self._firsts, self._counts, strict=True)):
                    if not count:
                        continue
                    GL.glUniformMatrix4fv(mvp_loc, 1, False, mvp_gl[k])
                    if normal_loc != -1:
                        GL.glUniformMatrix3fv(normal_loc, 1, False, normal_gl[k])
                    GL.glDrawArrays(GL.GL_TRIANGLES, first, count)
        finally:
            for loc in enabled:
                GL.glDisableVertexAttribArray(loc)
