"""Test-wide setup: a display for Qt, and user folders (settings, logs, simulator state) in a temp dir."""

from __future__ import annotations

import os
import tempfile

# Before anything imports Qt: without an X display (a plain `pytest` outside xvfb-run), widgets still
# render offscreen; the OpenGL views need Xvfb and skip otherwise.
if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

_home = tempfile.mkdtemp(prefix="robotanno-test-home-")
for var in ("XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_STATE_HOME", "XDG_CACHE_HOME"):
    os.environ[var] = os.path.join(_home, var.lower())
os.environ.setdefault("XDG_RUNTIME_DIR", os.path.join(_home, "runtime"))
os.makedirs(os.environ["XDG_RUNTIME_DIR"], mode=0o700, exist_ok=True)


def pytest_configure(config) -> None:
    # Before the QApplication exists: the GL views of successive tests share pyqtgraph's compiled shaders,
    # which needs shared contexts (as `create_application` sets for the window).
    from PySide6.QtCore import QCoreApplication, Qt

    QCoreApplication.setAttribute(Qt.ApplicationAttribute.AA_ShareOpenGLContexts)
