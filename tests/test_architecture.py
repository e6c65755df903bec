"""The house rules a test can see: which rooms may import Qt, and who imports `ui`."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.kinematics  # the rooms load without Pinocchio too: scripts/test.sh

ROOT = Path(__file__).resolve().parents[1]
PINOCCHIO_BACKEND = "app.robot.kinematics.pinocchio_chain"
QT_FREE = ("app/program", "app/robot", "app/device")
QT_MODULES = ("PySide6", "pyqtgraph", "OpenGL", "shiboken6")


def _imports(path: Path) -> list[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    names: list[str] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.append(node.module)
    return names


def test_qt_free_rooms_import_no_qt_in_source() -> None:
    offenders = []
    for room in QT_FREE:
        for path in (ROOT / room).rglob("*.py"):
            bad = [n for n in _imports(path) if n.split(".")[0] in QT_MODULES]
            offenders += [f"{path.relative_to(ROOT)}: {n}" for n in bad]
    assert offenders == []


def test_qt_free_rooms_load_no_qt_at_run_time() -> None:
    modules = [
        ".".join(p.relative_to(ROOT).with_suffix("").parts)
        for room in QT_FREE
        for p in (ROOT / room).rglob("*.py")
        if p.name != "__main__.py"
    ]
    # Only the Pinocchio backend may need `pinocchio` to load; without it (Windows) it is left out here.
    code = (
        "import importlib, sys\n"
        f"for m in {modules!r}:\n"
        "    try:\n"
        "        importlib.import_module(m.removesuffix('.__init__'))\n"
        "    except ModuleNotFoundError as exc:\n"
        f"        if exc.name != 'pinocchio' or m != {PINOCCHIO_BACKEND!r}:\n"
        "            raise\n"
        f"loaded = sorted(m for m in sys.modules if m.split('.')[0] in {QT_MODULES!r})\n"
        "print(','.join(loaded))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == ""


def test_only_the_pinocchio_backend_imports_pinocchio_when_loaded() -> None:
    # Elsewhere it is imported inside a function, where it is known to be there: Windows has no `pin`.
    offenders = []
    for path in (ROOT / "app").rglob("*.py"):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        module = ".".join(path.relative_to(ROOT).with_suffix("").parts)
        top = [n for n in tree.body if isinstance(n, ast.Import | ast.ImportFrom)]
        names = [a.name for n in top if isinstance(n, ast.Import) for a in n.names]
        names += [n.module for n in top if isinstance(n, ast.ImportFrom) and n.module]
        if module != PINOCCHIO_BACKEND and any(
            n.split(".")[0] == "pinocchio" or n == PINOCCHIO_BACKEND for n in names
        ):
            offenders.append(module)
    assert offenders == []


def test_nothing_but_main_imports_ui() -> None:
    offenders = []
    for path in (ROOT / "app").rglob("*.py"):
        rel = path.relative_to(ROOT)
        if rel.parts[1] == "ui" or rel.name == "__main__.py":
            continue
        if any(n == "app.ui" or n.startswith("app.ui.") for n in _imports(path)):
            offenders.append(str(rel))
    assert offenders == []


def test_every_module_opens_with_a_docstring() -> None:
    missing = [
        str(p.relative_to(ROOT))
        for p in (ROOT / "app").rglob("*.py")
        if not ast.get_docstring(ast.parse(p.read_text(encoding="utf-8")))
    ]
    assert missing == []
