"""Benchmarks of the 3D arm view at 800×600 on the display (Xvfb: Mesa's software OpenGL): frames per second
with a new position every frame, the share of one core while it follows an arm moving at 30 Hz, and the path
preview of a program that loops forever: the GUI thread's work per plan, a plan's time from start to drawn."""

from __future__ import annotations

import functools
import itertools
import math
import statistics
import time

import numpy as np
from harness import benchmark
from PySide6.QtCore import QCoreApplication, QEventLoop, Qt, QTimer
from PySide6.QtWidgets import QApplication

from app.editor.path_preview import PathPreview
from app.editor.program_editor import ProgramEditor
from app.program.dry_run import MoveKind
from app.robot.kinematics import make_kinematics
from app.robot.params.document import vendor_parameters
from app.widgets.arm_view import ArmView, CameraPreset

FPS_SECONDS = 3.0
FOLLOW_SECONDS = 5.0
FOLLOW_HZ = 30.0
PLANS = 7
# Never twice in the same place (J2 creeps on): the preview stops at PREVIEW_MOVES moves, each one drawn (some
# 7,000 points). Before the cap it planned 20,000 steps: 10,000 moves, seconds of geometry on the GUI thread.
FOREVER = "G08 A:\nG00 J1'37 J4'31\nG00 J1'-30 J2'0.1\nG08 AJMP A\n"


def _application() -> QApplication:
    app = QApplication.instance()
    if isinstance(app, QApplication):
        return app
    QCoreApplication.setAttribute(Qt.ApplicationAttribute.AA_ShareOpenGLContexts)
    return QApplication([])


def _joints(t: float) -> tuple[float, ...]:
    """A pose that keeps every joint moving."""
    return (
        60 * math.sin(0.7 * t),
        30 * math.sin(0.9 * t),
        -90 + 40 * math.sin(1.1 * t),
        90 * math.sin(0.5 * t),
        -90 + 45 * math.sin(1.3 * t),
        180 * math.sin(0.3 * t),
    )


def _path(view: ArmView) -> list[tuple]:
    tcp = [view.frames(_joints(t))[7][:3, 3] for t in np.linspace(0.0, 6.0, 13)]
    kinds = (MoveKind.POINT_TO_POINT, MoveKind.LINE)
    return [(kinds[i % 2], np.array([a, b]), i + 1, True) for i, (a, b) in enumerate(itertools.pairwise(tcp))]


def _view() -> ArmView:
    app = _application()
    params = vendor_parameters()
    view = ArmView()
    if not view.gl_available:
        raise RuntimeError(f"no OpenGL here (run under xvfb-run): {view.unavailable_text}")
    view.set_kinematics(make_kinematics(params), params)
    view.resize(800, 600)
    view.show()
    deadline = time.monotonic() + 5
    while not view.gl_widget.isValid() and time.monotonic() < deadline:
        app.processEvents()
    view.resize(800, 600 + view.height() - view.gl_widget.height())  # the GL window itself 800×600
    for _ in range(10):
        app.processEvents()
    if (view.gl_widget.width(), view.gl_widget.height()) != (800, 600):
        raise RuntimeError(
            f"the GL window is {view.gl_widget.width()}×{view.gl_widget.height()}, not 800×600"
        )
    view.set_path(
        _path(view)
    )  # a program's path on screen; no ghost (translucent: ~8 ms more a frame in Mesa)
    view.set_camera(CameraPreset.ISO)
    for _ in range(10):
        app.processEvents()
    return view


@benchmark("arm_view_fps", "frames/s", ">= 60")
def arm_view_fps() -> float:
    app = _application()
    view = _view()
    gl_widget = view.gl_widget
    swapped = [0]

    def count() -> None:
        swapped[0] += 1

    gl_widget.frameSwapped.connect(count)
    frames = 0
    start = time.perf_counter()
    try:
        while (elapsed := time.perf_counter() - start) < FPS_SECONDS:
            view.set_joints(_joints(elapsed), animate=False)
            seen = swapped[0]
            while swapped[0] == seen:  # the frame of this position has been drawn and swapped
                app.processEvents(QEventLoop.ProcessEventsFlag.AllEvents, 5)
            frames += 1
        return frames / (time.perf_counter() - start)
    finally:
        view.close()
        view.deleteLater()
        app.processEvents()


@benchmark("arm_view_cpu_30hz", "% of one core", "< 50")
def arm_view_cpu_30hz() -> float:
    app = _application()
    view = _view()
    t0 = time.monotonic()

    def feed() -> None:
        view.set_joints(_joints(time.monotonic() - t0))

    feeder = QTimer()
    feeder.setTimerType(Qt.TimerType.PreciseTimer)
    feeder.setInterval(round(1000 / FOLLOW_HZ))
    feeder.timeout.connect(feed)
    loop = QEventLoop()
    try:
        feeder.start()
        QTimer.singleShot(500, loop.quit)  # settle
        loop.exec()
        cpu0, wall0 = time.process_time(), time.perf_counter()
        QTimer.singleShot(round(FOLLOW_SECONDS * 1000), loop.quit)
        loop.exec()
        # Process CPU time: the GUI thread and Mesa's rendering threads alike.
        return 100 * (time.process_time() - cpu0) / (time.perf_counter() - wall0)
    finally:
        feeder.stop()
        view.close()
        view.deleteLater()
        app.processEvents()


@functools.cache
def _plan_figures() -> tuple[float, float]:
    """The GUI thread's CPU time (ms) a plan of FOREVER costs, from `plan_now` to the plan handed to the view,
    beyond what the event loop costs waiting as long with nothing to do (Qt's and X's own wake-ups: ~1 % of
    a core here); and the plan's wall time (ms). Medians. CPU time leaves out the worker and the GUI thread's
    waits for the GIL; the frame that draws the new path is not counted (a frame costs as much at any
    change of the view, plan or not)."""
    app = _application()
    view = _view()
    params = vendor_parameters()
    editor = ProgramEditor()
    editor.set_parameters(params)
    editor.set_text(FOREVER)
    preview = PathPreview(view, params)
    loop = QEventLoop()
    preview.planned.connect(loop.quit)
    preview.set_editor(editor)  # the first plan, at once
    loop.exec()
    if len(preview.plan.segments) < 400 or not len(preview.geometry.line_points):
        raise RuntimeError(f"the plan has {len(preview.plan.segments)} moves, not the move limit")
    swapped = [0]

    def count() -> None:
        swapped[0] += 1

    view.gl_widget.frameSwapped.connect(count)
    cpu, idle, wall = [], [], []
    try:
        for _ in range(PLANS):
            seen = swapped[0]
            t_cpu, t_wall = time.thread_time(), time.perf_counter()
            preview.plan_now()
            loop.exec()
            cpu.append(time.thread_time() - t_cpu)
            wall.append(time.perf_counter() - t_wall)
            while swapped[0] == seen:  # the frame of the new path, outside the measure
                app.processEvents(QEventLoop.ProcessEventsFlag.AllEvents, 5)
            t_cpu = time.thread_time()
            QTimer.singleShot(round(1000 * wall[-1]), loop.quit)
            loop.exec()
            idle.append(time.thread_time() - t_cpu)
        gui = statistics.median(cpu) - statistics.median(idle)
        return 1000 * gui, 1000 * statistics.median(wall)
    finally:
        preview.set_editor(None)
        view.close()
        view.deleteLater()
        editor.deleteLater()
        app.processEvents()


@benchmark("path_preview_gui_ms", "ms of GUI-thread CPU per plan", "< 10")
def path_preview_gui_ms() -> float:
    return _plan_figures()[0]


@benchmark("path_preview_plan_ms", "ms from edit pause to path drawn", "< 1500")
def path_preview_plan_ms() -> float:
    return _plan_figures()[1]
