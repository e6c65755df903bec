#!/usr/bin/env bash
# Quick start, command two: install everything the tests need (Python packages, Xvfb, Qt's xcb
# libraries), then lint and run the whole test suite on a virtual display. Extra arguments go to pytest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --test
.venv/bin/ruff check .
xvfb-run -a -s "-screen 0 1280x1024x24" .venv/bin/python -m pytest "$@"
