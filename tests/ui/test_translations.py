"""Every user-visible string has its Chinese translation, the shipped .qm is compiled from the .ts, and the
window speaks Chinese when asked to."""

from __future__ import annotations

import importlib.util
import shutil
from pathlib import Path

from PySide6.QtWidgets import QApplication

from app.ui.application import install_translator
from app.ui.connect_bar import ConnectBar

ROOT = Path(__file__).resolve().parents[2]


def _tool():
    path = ROOT / "scripts/update_translations.py"
    spec = importlib.util.spec_from_file_location("update_translations", path)
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_every_string_is_translated_and_the_ts_is_current(tmp_path) -> None:
    tool = _tool()
    ts = tmp_path / "current.ts"
    shutil.copy(tool.TS, ts)
    tool.lupdate(ts)
    text = ts.read_text(encoding="utf-8")
    assert 'type="unfinished"' not in text, "run scripts/update_translations.py and translate the new strings"
    assert text == tool.TS.read_text(encoding="utf-8"), "the .ts is stale: run scripts/update_translations.py"


def test_the_shipped_qm_is_compiled_from_the_ts(tmp_path) -> None:
    tool = _tool()
    qm = tmp_path / "fresh.qm"
    tool.lrelease(tool.TS, qm)
    assert qm.read_bytes() == tool.TS.with_suffix(".qm").read_bytes()


def test_the_window_speaks_chinese(qtbot) -> None:
    app = QApplication.instance()
    translator = install_translator(app, "zh_CN")
    assert translator is not None
    try:
        bar = ConnectBar("sim://")
        qtbot.addWidget(bar)
        assert bar.button.text() == "连接"
        assert bar.ports.itemText(0) == "模拟控制器"
    finally:
        app.removeTranslator(translator)
        install_translator(app, "en")  # back to English messages for the tests that follow
