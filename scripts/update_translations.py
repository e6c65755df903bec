"""Refresh the Chinese translation: tr() strings into the .ts (keeping what is translated), then the .qm.

Run after changing user-visible strings: `.venv/bin/python scripts/update_translations.py`. Translate the
new entries in `app/resources/translations/robotanno_zh_CN.ts` (Qt Linguist, or by hand), then run it
again. `tests/ui/test_translations.py` fails while a string lacks its translation or the .qm is stale.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TS = ROOT / "app/resources/translations/robotanno_zh_CN.ts"
QT_ROOMS = ("app/ui", "app/widgets", "app/editor")


def sources() -> list[str]:
    return sorted(str(p.relative_to(ROOT)) for room in QT_ROOMS for p in (ROOT / room).rglob("*.py"))


def lupdate(ts: Path) -> None:
    tool = Path(sys.executable).with_name("pyside6-lupdate")
    cmd = [str(tool), *sources(), "-ts", str(ts), "-source-language", "en", "-target-language", "zh_CN",
           "-no-obsolete", "-locations", "none"]  # fmt: skip
    subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True)


def lrelease(ts: Path, qm: Path) -> None:
    tool = Path(sys.executable).with_name("pyside6-lrelease")
    subprocess.run([str(tool), str(ts), "-qm", str(qm)], cwd=ROOT, check=True, capture_output=True)


def main() -> int:
    lupdate(TS)
    lrelease(TS, TS.with_suffix(".qm"))
    unfinished = TS.read_text(encoding="utf-8").count('type="unfinished"')
    print(f"{TS.relative_to(ROOT)}: {unfinished} string(s) still to translate")
    return 0


if __name__ == "__main__":
    sys.exit(main())
