"""Take the README's screenshots: the real window, connected to the simulated controller, rendered on the
display Qt is given (run under `xvfb-run -a -s "-screen 0 1280x1024x24"`). Writes docs/screenshots/*.png."""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

from PySide6.QtWidgets import QApplication

from app.device.messages import Mode
from app.ui.application import build_window, create_application, install_translator, simulator_url

OUT = Path(__file__).resolve().parents[1] / "docs" / "screenshots"


def settle(app: QApplication, seconds: float) -> None:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        app.processEvents()
        time.sleep(0.01)


def shoot(lang: str, name: str) -> None:
    app = create_application(sys.argv)
    translator = install_translator(app, lang)
    with tempfile.TemporaryDirectory() as state:
        window, session = build_window(simulator_url(Path(state)))
        window.show()
        settle(app, 1.0)
        session.set_mode(Mode.DEBUG).result(5)
        settle(app, 0.5)
        OUT.mkdir(parents=True, exist_ok=True)
        window.grab().save(str(OUT / name))
        session.close()
        window.close()
    if translator is not None:
        app.removeTranslator(translator)
    print(OUT / name)


if __name__ == "__main__":
    shoot("en", "main-window.png")
    shoot("zh_CN", "main-window-zh.png")
