"""The 3D arm view: the arm the kinematics describe, following the live joints, a ghost at a target, joints
near their limits tinted, the path preview with clickable targets, camera presets; a label where OpenGL is
missing."""

from __future__ import annotations

import math
import time
from collections.abc import Iterable, Sequence
from enum import Enum

import numpy as np
import pyqtgraph.opengl as gl
from OpenGL import GL
from pyqtgraph.opengl.GLViewWidget import GLViewMixin
from PySide6.QtCore import QPointF, Qt, QTimer, Signal, Slot
from PySide6.QtGui import (
    QColor,
    QImage,
    QMouseEvent,
    QOffscreenSurface,
    QOpenGLContext,
    QResizeEvent,
    QShowEvent,
    QSurfaceFormat,
    QVector3D,
    QWindow,
)
from PySide6.QtOpenGL import QOpenGLWindow
from PySide6.QtWidgets import QHBoxLayout, QLabel, QSizePolicy, QToolButton, QVBoxLayout, QWidget

from app.program.path_points import PathSegment
from app.robot.kinematics.base import Kinematics
from app.robot.kinematics.geometry import ArmGeometry
from app.robot.params.model import JOINTS, RobotParameters
from app.widgets import arm_colours as colours
from app.widgets.arm_figure import ArmFigure, GhostFigure
from app.widgets.arm_meshes import arm_shape, triad_lines
from app.widgets.arm_path import PathGeometry, path_geometry
from app.widgets.elided_label import ElidedLabel

FRAME_INTERVAL_MS = 33  # the follower's timer: ~30 Hz, as the tech notes advise for software rendering
PICK_RADIUS_PX = 8.0
CLICK_SLOP_PX = 4.0  # a press that moves further than this is a drag (orbit, pan), not a click
_MAX_GLIDE_S = 0.25  # a new position is reached within this, or within the time since the previous one
_MIN_GLIDE_S = 0.03
_FOV_DEG = 45.0
_PATH_WIDTH = 1.5  # every style in one line item (told apart by colour and dashes): one draw, not four


class CameraPreset(Enum):
    """Camera azimuth and elevation (°): front looks at the arm from +X, side from −Y, top from +Z."""

    FRONT = (0.0, 0.0)
    SIDE = (-90.0, 0.0)
    TOP = (-90.0, 90.0)
    ISO = (-55.0, 25.0)


def opengl_problem() -> str | None:
    """Why this display cannot run the view (no context, or older than OpenGL 2.1), None where it can.
    Untranslated: it names OpenGL facts."""
    context = QOpenGLContext()
    if not context.create():
        return "context could not be created"
    surface = QOffscreenSurface()
    surface.setFormat(context.format())
    surface.create()
    try:
        if not context.makeCurrent(surface):
            return "context could not be made current"
        fmt = context.format()
        if not context.isOpenGLES() and (fmt.majorVersion(), fmt.minorVersion()) < (2, 1):
            return f"{fmt.majorVersion()}.{fmt.minorVersion()} is older than 2.1"
        return None
    finally:
        context.doneCurrent()
        surface.destroy()


class GLArmScene(GLViewMixin, QOpenGLWindow):
    """pyqtgraph's view on a QOpenGLWindow (shown in a window container): it draws straight to its window,
    where a QOpenGLWidget draws into a texture that Qt then composes into the window, which with software
    OpenGL (Mesa here, opengl32sw.dll on Windows) took some 11 ms a frame at 800×600, more than the scene.
    Tells a click from a drag and reports a failed initialisation."""

    clicked = Signal(QPointF)
    failed = Signal(str)

    def __init__(self, parent: QWindow | None = None) -> None:
        super().__init__(QOpenGLWindow.UpdateBehavior.NoPartialUpdate, parent)
        # A depth buffer (the default format asks for none, and Xvfb's GLX gives none: solids drawn in the
        # order of their triangles), and no multisampling (costly in software rendering).
        surface = QSurfaceFormat.defaultFormat()
        surface.setDepthBufferSize(24)
        surface.setSamples(0)
        self.setFormat(surface)
        self._press: QPointF | None = None
        self.failure: str | None = None

    def devicePixelRatioF(self) -> float:  # what the mixin asks of a widget
        return self.devicePixelRatio()

    def initializeGL(self) -> None:
        try:
            super().initializeGL()
        except Exception as exc:  # an old driver: pyqtgraph raises for OpenGL < 2.1
            self.failure = str(exc)
            self.failed.emit(self.failure)

    def paintGL(self) -> None:
        if self.failure is None:
            super().paintGL()

    def mousePressEvent(self, ev: QMouseEvent) -> None:
        self._press = ev.position() if ev.button() == Qt.MouseButton.LeftButton else None
        super().mousePressEvent(ev)

    def mouseReleaseEvent(self, ev: QMouseEvent) -> None:
        press, self._press = self._press, None
        if press is not None and ev.button() == Qt.MouseButton.LeftButton:
            moved = ev.position() - press
            if math.hypot(moved.x(), moved.y()) <= CLICK_SLOP_PX:
                self.clicked.emit(ev.position())
        super().mouseReleaseEvent(ev)


def create_gl_view(holder: QWindow) -> GLArmScene:
    """The GL window (tests replace this to stand for a machine where it cannot be made)."""
    return GLArmScene(holder)


class ArmView(QWidget):
    """`set_kinematics(kin, params)` builds the arm; `set_joints(degrees)` moves it (gliding there on a ~30 Hz
    timer); `set_ghost(degrees | None)`; `set_path(path, note)` (a `PathGeometry`, or `PathSegment`s to
    make one of); `set_camera(preset)` and
    `fit()`. `point_clicked(line)` when a path target is clicked. Without OpenGL the view is a label that
    says why (`gl_available` False) and every method still accepts its calls."""

    point_clicked = Signal(int)
    software_renderer_wanted = Signal()  # where OpenGL failed: the technician asks for Qt's software one

    def __init__(self, parent: QWidget | None = None, frame_interval_ms: int = FRAME_INTERVAL_MS) -> None:
        super().__init__(parent)
        self.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Expanding)
        self._layout = QVBoxLayout(self)
        self._layout.setContentsMargins(0, 0, 0, 0)
        self._kin: Kinematics | None = None
        self._params: RobotParameters | None = None
        self._target: tuple[float, ...] = (0.0,) * JOINTS
        self._displayed = np.zeros(JOINTS)
        self._glide_from = np.zeros(JOINTS)
        self._glide_start = 0.0
        self._glide_seconds = _MIN_GLIDE_S
        self._last_set = 0.0
        self._fit_at_show = False  # the first camera was fitted to a view not seen yet (no size of its own)
        self._ghost_joints: tuple[float, ...] | None = None
        self._path = PathGeometry()
        self._arm: ArmFigure | None = None
        self._ghost: GhostFigure | None = None
        self._path_lines: gl.GLLinePlotItem | None = None
        self._targets: gl.GLScatterPlotItem | None = None
        self._timer = QTimer(self)
        self._timer.setInterval(frame_interval_ms)
        self._timer.timeout.connect(self._glide)
        self._label: QLabel | None = None
        self.path_note = ElidedLabel(min_chars=4)  # in the camera bar, where there is one
        self.path_note.setObjectName("arm_path_note")
        self._gl: GLArmScene | None = None
        self._container: QWidget | None = None
        problem = opengl_problem()
        if problem is None:
            # The window's first parent, never shown: the container takes the window over and deletes it, but
            # PySide counts a window made without a parent as Python's and deleted it before its container at
            # exit, which crashed when the container's top-level window was destroyed after it.
            self._holder = QWindow()
            try:
                self._gl = create_gl_view(self._holder)
            except Exception as exc:  # a driver that fails only when the widget is made
                problem = str(exc) or type(exc).__name__
        if self._gl is None:
            self._show_unavailable(problem or "")
        else:
            self._setup_scene(self._gl)

    # --- what the window and the tests read ---------------------------------------------------------
    @property
    def gl_available(self) -> bool:
        return self._gl is not None

    @property
    def gl_widget(self) -> GLArmScene | None:
        """The GL window (a QWindow in a container widget), None without OpenGL."""
        return self._gl

    def render_image(self) -> QImage:
        """The scene drawn now, as the window shows it (a null image without OpenGL)."""
        if self._gl is None or not self._gl.isValid():
            return QImage()
        view = self._gl
        view.makeCurrent()
        GL.glViewport(0, 0, view.deviceWidth(), view.deviceHeight())
        view.paintGL()  # into the back buffer, which grabFramebuffer reads
        image = view.grabFramebuffer()
        view.doneCurrent()
        return image

    @property
    def unavailable_text(self) -> str:
        return self._label.text() if self._label is not None else ""

    @property
    def displayed_joints(self) -> tuple[float, ...]:
        """The joints (°) drawn now: on the way to the last `set_joints` while gliding."""
        return tuple(float(v) for v in self._displayed)

    @property
    def gliding(self) -> bool:
        return self._timer.isActive()

    def joint_colour(self, joint: int) -> QColor:
        """The housing colour of joint 1…6 at the last `set_joints`: amber within 5 % of the span from a soft
        limit, red at or past it."""
        return QColor.fromRgbF(*colours.JOINT_COLOURS[self._limit_state(joint - 1)])

    def project(self, point: Sequence[float]) -> QPointF | None:
        """Where a point (mm, base frame) appears in the GL widget (logical px); None behind the camera or
        without OpenGL."""
        if self._gl is None:
            return None
        projected = self._project(np.asarray([point], dtype=float))
        if projected is None or not np.isfinite(projected[0]).all():
            return None
        return QPointF(float(projected[0, 0]), float(projected[0, 1]))

    def frames(self, joints: Sequence[float] | None = None) -> list[np.ndarray]:
        """Base, J1…J6 and TCP frames at `joints` (default: as drawn now); empty without kinematics."""
        if self._kin is None:
            return []
        return self._kin.frames(self.displayed_joints if joints is None else joints)

    # --- what the window calls -----------------------------------------------------------------------
    def set_kinematics(self, kin: Kinematics, params: RobotParameters) -> None:
        """Build the arm anew for these parameters (they changed, or the first time)."""
        first = self._kin is None
        self._kin, self._params = kin, params
        if first and not self._last_set:  # no position yet: the power-on pose
            self._target = tuple(float(v) for v in params.power_on_angles)
            self._displayed = np.array(self._target)
        if self._gl is None:
            return
        for figure in (self._arm, self._ghost):
            if figure is not None:
                figure.remove()
        reach = ArmGeometry.from_dh(params.dh).reach
        shape = arm_shape(kin.frames((0.0,) * JOINTS), reach)
        self._arm = ArmFigure(self._gl, shape, base_triad=0.3 * reach)  # with the base triad: one item less
        self._base_triad.setVisible(False)
        self._ghost = GhostFigure(self._gl, shape)
        self._grid.setSize(4 * reach, 4 * reach)
        spacing = _round_spacing(reach / 5)
        self._grid.setSpacing(spacing, spacing)
        self._place_arm()
        self._place_ghost()
        self._tint_joints()
        if first:
            self.set_camera(CameraPreset.ISO)
            self._fit_at_show = not self.isVisible()

    def showEvent(self, event: QShowEvent) -> None:
        super().showEvent(event)
        self._fit_until_seen()

    def resizeEvent(self, event: QResizeEvent) -> None:
        super().resizeEvent(event)
        self._fit_until_seen()

    def _fit_until_seen(self) -> None:
        # Fitted again at each size the view gets until it is first seen: behind a dock's tab it is laid out
        # at another size than in front, and the first fit (no size yet) cut the arm off.
        if self._fit_at_show and self.isVisible():
            self.fit()
            self._fit_at_show = self.visibleRegion().isEmpty()

    def set_joints(self, degrees: Sequence[float], animate: bool = True) -> None:
        """The live position (°, J1…J6). With `animate` the arm glides there; otherwise it jumps."""
        target = tuple(float(v) for v in degrees)
        if len(target) != JOINTS:
            raise ValueError(f"{JOINTS} joint angles, not {len(target)}")
        now = time.monotonic()
        if target == self._target and not self._timer.isActive() and tuple(self._displayed) == target:
            self._last_set = now  # the arm stands still (a poll's repeat): nothing to redraw
            return
        self._target = target
        if animate and self._gl is not None and self._kin is not None:
            self._glide_from = self._displayed.copy()
            self._glide_start = now
            since = now - self._last_set if self._last_set else _MAX_GLIDE_S
            self._glide_seconds = min(max(since, _MIN_GLIDE_S), _MAX_GLIDE_S)
            if not self._timer.isActive():
                self._timer.start()
        else:
            self._timer.stop()
            self._displayed = np.array(target)
            self._place_arm()
        self._last_set = now
        self._tint_joints()

    def set_ghost(self, degrees: Sequence[float] | None) -> None:
        """A translucent arm at these joints (°), or none."""
        self._ghost_joints = None if degrees is None else tuple(float(v) for v in degrees)
        self._place_ghost()

    @property
    def ghost_joints(self) -> tuple[float, ...] | None:
        return self._ghost_joints

    def set_path(self, path: PathGeometry | Iterable[PathSegment | tuple], note: str = "") -> None:
        """The path preview: its geometry as made on the preview's worker (nothing left to compute here), or
        its moves as (kind, N×3 points in mm, program line, reachable); [] clears it. `note` is shown beside
        the camera buttons (where the preview stops short of the program's end, say)."""
        self._path = path if isinstance(path, PathGeometry) else path_geometry(path)
        self.path_note.setText(note)
        if self._path_lines is not None:
            if len(self._path.line_points):
                self._path_lines.setData(pos=self._path.line_points, color=self._path.line_colours)
                self._path_lines.setVisible(True)
            else:
                self._path_lines.setVisible(False)
        if self._targets is not None:
            if len(self._path.targets):
                targets = self._path.targets.astype(np.float32)
                self._targets.setData(pos=targets, color=self._path.target_colours)
                self._targets.setVisible(True)
            else:
                self._targets.setVisible(False)

    @property
    def path_targets(self) -> tuple[np.ndarray, tuple[int, ...]]:
        """The path's target points (n×3 mm) and their program lines."""
        return self._path.targets, self._path.lines

    def set_camera(self, preset: CameraPreset) -> None:
        if self._gl is None:
            return
        azimuth, elevation = preset.value
        self._gl.setCameraPosition(azimuth=azimuth, elevation=elevation)
        self.fit()

    def fit(self) -> None:
        """Centre the arm (and the path, where there is one) and bring it all into view."""
        if self._gl is None:
            return
        parts = [np.array([f[:3, 3] for f in self.frames()]).reshape(-1, 3)]
        if self._ghost_joints is not None and self._kin is not None:
            parts.append(np.array([f[:3, 3] for f in self._kin.frames(self._ghost_joints)]))
        parts.append(self._path.all_points)
        points = np.concatenate([p for p in parts if len(p)] or [np.zeros((1, 3))])
        low, high = points.min(axis=0), points.max(axis=0)
        centre = (low + high) / 2
        reach = ArmGeometry.from_dh(self._params.dh).reach if self._params is not None else 500.0
        radius = float(np.linalg.norm(high - low)) / 2 + 0.15 * reach
        width, height = max(self._gl.width(), 1), max(self._gl.height(), 1)
        half_h = math.radians(_FOV_DEG) / 2
        half_v = math.atan(math.tan(half_h) * height / width)
        distance = radius / math.sin(min(half_h, half_v)) * 1.05
        self._gl.setCameraPosition(pos=QVector3D(*centre.tolist()), distance=distance)

    # --- inside ----------------------------------------------------------------------------------------
    def _setup_scene(self, view: GLArmScene) -> None:
        view.setBackgroundColor(QColor.fromRgbF(*colours.BACKGROUND))
        view.opts["fov"] = _FOV_DEG
        self._toolbar = self._camera_toolbar()
        self._layout.addWidget(self._toolbar)
        container = QWidget.createWindowContainer(view, self)
        container.setMinimumSize(160, 120)
        container.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Expanding)
        container.setFocusPolicy(Qt.FocusPolicy.ClickFocus)
        self._layout.addWidget(container, 1)
        self._container = container
        view.clicked.connect(self._on_click)
        view.failed.connect(self._on_failed)
        # Opaque, in the colour the translucent grid has over the background: no blending (cheaper in Mesa);
        # no smooth lines (slow there).
        grid_colour = QColor.fromRgbF(*_opaque(colours.GRID))
        self._grid = gl.GLGridItem(color=grid_colour, antialias=False, glOptions="opaque")
        view.addItem(self._grid)
        points, rgba = triad_lines(100.0)
        self._base_triad = gl.GLLinePlotItem(pos=points, color=rgba, width=1.5, mode="lines")  # till an arm
        view.addItem(self._base_triad)
        self._path_lines = gl.GLLinePlotItem(
            pos=np.zeros((2, 3), dtype=np.float32), color=colours.PATH_SOLID, width=_PATH_WIDTH, mode="lines"
        )
        self._path_lines.setVisible(False)
        view.addItem(self._path_lines)
        self._targets = gl.GLScatterPlotItem(pos=np.zeros((1, 3), dtype=np.float32), size=9.0, pxMode=True)
        self._targets.setGLOptions("translucent")
        self._targets.setDepthValue(20)  # over the arm's ghost
        self._targets.setVisible(False)
        view.addItem(self._targets)

    def _camera_toolbar(self) -> QWidget:
        # Above the view, not over it: nothing can be drawn over a native window's container.
        bar = QWidget(self)
        row = QHBoxLayout(bar)
        row.setContentsMargins(2, 2, 2, 2)
        row.setSpacing(2)
        presets = (
            (CameraPreset.FRONT, self.tr("Front"), self.tr("View the arm from the front (+X)")),
            (CameraPreset.SIDE, self.tr("Side"), self.tr("View the arm from its side (−Y)")),
            (CameraPreset.TOP, self.tr("Top"), self.tr("View the arm from above")),
            (CameraPreset.ISO, self.tr("Iso"), self.tr("View the arm from the front, side and above")),
        )
        self.camera_buttons: dict[CameraPreset | None, QToolButton] = {}
        for preset, text, tip in presets:
            button = QToolButton(bar)
            button.setText(text)
            button.setToolTip(tip)
            button.clicked.connect(lambda _=False, p=preset: self.set_camera(p))
            row.addWidget(button)
            self.camera_buttons[preset] = button
        fit = QToolButton(bar)
        fit.setText(self.tr("Fit"))
        fit.setToolTip(self.tr("Bring the arm and the path into view"))
        fit.clicked.connect(self.fit)
        row.addWidget(fit)
        self.camera_buttons[None] = fit
        row.addSpacing(6)
        row.addWidget(self.path_note, 1)  # beside the buttons: no line taller for it
        return bar

    def _show_unavailable(self, problem: str) -> None:
        text = self.tr("3D view unavailable: OpenGL {problem}")
        label = QLabel(text.format(problem=problem), self)
        label.setWordWrap(True)
        label.setAlignment(Qt.AlignmentFlag.AlignCenter)
        label.setSizePolicy(QSizePolicy.Policy.Ignored, QSizePolicy.Policy.Expanding)
        label.setMinimumSize(160, 60)
        self._layout.addWidget(label)
        self._label = label
        # Qt's own software renderer is the fallback to try first; it can be chosen only for the next start.
        self.software_button = QToolButton(self)
        self.software_button.setText(self.tr("Use the software renderer from the next start"))
        self.software_button.clicked.connect(self.software_renderer_wanted)
        self._layout.addWidget(self.software_button, 0, Qt.AlignmentFlag.AlignHCenter)

    @Slot(str)
    def _on_failed(self, problem: str) -> None:
        # Not from inside the GL widget's own initialisation: it goes once that call has returned.
        QTimer.singleShot(0, self, lambda: self._drop_gl(problem))

    def _drop_gl(self, problem: str) -> None:
        container, self._container, self._gl = self._container, None, None
        if container is None:
            return
        self._timer.stop()
        self._arm = self._ghost = self._targets = None
        self._path_lines = None
        for widget in (container, self._toolbar):
            # Hidden, not deleted: the container goes with the view, as it does where OpenGL works.
            self._layout.removeWidget(widget)
            widget.hide()
        self._show_unavailable(problem)

    @Slot()
    def _glide(self) -> None:
        share = (time.monotonic() - self._glide_start) / self._glide_seconds
        target = np.array(self._target)
        if share >= 1.0:
            self._displayed = target
            self._timer.stop()
        else:
            self._displayed = self._glide_from + (target - self._glide_from) * share
        self._place_arm()

    def _place_arm(self) -> None:
        if self._arm is not None and self._kin is not None:
            self._arm.place(self._kin.frames(self.displayed_joints))

    def _place_ghost(self) -> None:
        if self._ghost is None or self._kin is None:
            return
        self._ghost.place(None if self._ghost_joints is None else self._kin.frames(self._ghost_joints))

    def _limit_state(self, index: int) -> colours.LimitState:
        if self._params is None:
            return colours.LimitState.FREE
        return colours.limit_state(self._target[index], self._params.limits[index])

    def _tint_joints(self) -> None:
        if self._arm is None:
            return
        for index in range(JOINTS):
            self._arm.set_joint_colour(index, colours.JOINT_COLOURS[self._limit_state(index)])

    def _project(self, points: np.ndarray) -> np.ndarray | None:
        """Points (n×3 mm) to widget pixels (n×2); NaN for points behind the camera."""
        view = self._gl
        if view is None:
            return None
        width, height = max(view.width(), 1), max(view.height(), 1)
        viewport = (0, 0, width, height)
        mvp = view.projectionMatrix(viewport, viewport) * view.viewMatrix()
        m = np.array(mvp.data(), dtype=float).reshape(4, 4).T  # data() is column-major
        homogeneous = np.hstack([points, np.ones((len(points), 1))]) @ m.T
        w = homogeneous[:, 3:4]
        with np.errstate(divide="ignore", invalid="ignore"):
            ndc = np.where(w > 0, homogeneous[:, :3] / w, np.nan)
        x = (ndc[:, 0] + 1) / 2 * width
        y = (1 - ndc[:, 1]) / 2 * height
        return np.stack([x, y], axis=1)

    @Slot(QPointF)
    def _on_click(self, position: QPointF) -> None:
        targets, lines = self._path.targets, self._path.lines
        if not len(targets):
            return
        projected = self._project(targets)
        if projected is None:
            return
        distances = np.hypot(projected[:, 0] - position.x(), projected[:, 1] - position.y())
        distances = np.where(np.isfinite(distances), distances, np.inf)
        nearest = int(np.argmin(distances))
        if distances[nearest] <= PICK_RADIUS_PX:
            self.point_clicked.emit(lines[nearest])


def _opaque(colour: colours.Rgba) -> colours.Rgba:
    """A translucent colour as it shows over the background."""
    alpha = colour[3]
    r, g, b = (alpha * c + (1 - alpha) * bg for c, bg in zip(colour[:3], colours.BACKGROUND[:3], strict=True))
    return (r, g, b, 1.0)


def _round_spacing(value: float) -> float:
    """A grid spacing of 1, 2 or 5 times a power of ten near `value` (mm)."""
    if value <= 0:
        return 10.0
    power = 10 ** math.floor(math.log10(value))
    for step in (1, 2, 5, 10):
        if value <= step * power * 1.5:
            return float(step * power)
    return float(10 * power)
