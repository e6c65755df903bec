"""The application's icon and entry points: the window has an icon, the window starts as a gui-script."""

from __future__ import annotations

import importlib
import tomllib
from pathlib import Path

from PySide6.QtGui import QColor

from app.ui.app_icon import ICON_SVG, SIZES, application_icon
from app.ui.application import create_application

ROOT = Path(__file__).resolve().parents[2]


def test_the_application_has_an_icon_at_every_size(qapp) -> None:
    app = create_application([])
    icon = app.windowIcon()
    assert not icon.isNull()
    assert {s.width() for s in icon.availableSizes()} >= set(SIZES)
    image = icon.pixmap(32, 32).toImage()
    assert image.width() == 32
    # Drawn, not blank: the arm's orange is there, and the rounded corner stays transparent.
    colours = {QColor(image.pixel(x, y)).name() for x in range(32) for y in range(32)}
    assert "#f5a623" in colours
    assert image.pixelColor(0, 0).alpha() == 0


def test_a_missing_or_broken_svg_gives_an_empty_icon_not_a_crash(qapp, monkeypatch) -> None:
    from app.ui import app_icon

    class _Broken:
        def read_bytes(self) -> bytes:
            return b"<svg"

    monkeypatch.setattr(app_icon, "resource", lambda name: _Broken())
    assert application_icon().isNull()


def test_the_window_is_a_gui_script_and_the_cli_a_console_script() -> None:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    assert project["gui-scripts"] == {"robotanno-studio": "app.__main__:main"}
    assert project["scripts"] == {"robotanno": "app.__main__:main"}
    for target in (*project["gui-scripts"].values(), *project["scripts"].values()):
        module, _, function = target.partition(":")
        assert callable(getattr(importlib.import_module(module), function))
    data = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["setuptools"]
    assert "icons/*" in data["package-data"]["app.resources"]
    assert (ROOT / "app/resources" / ICON_SVG).is_file()
