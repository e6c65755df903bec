#!/usr/bin/env bash
# Quick start, command two: install everything the tests need (Python packages, Xvfb, Qt's xcb
# libraries), then lint and run the whole test suite on a virtual display; then once more the tests marked
# `kinematics` on the NumPy backend that Windows users get. Extra arguments go to both pytest runs.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --test
.venv/bin/ruff check .
xvfb-run -a -s "-screen 0 1280x1024x24" .venv/bin/python -m pytest "$@"
echo "== the tests that depend on the kinematics backend, again with Pinocchio switched off (NumPy) =="
status=0
ROBOTANNO_KINEMATICS=numpy xvfb-run -a -s "-screen 0 1280x1024x24" .venv/bin/python -m pytest -m kinematics "$@" \
    || status=$?
if [ "$status" -ne 0 ] && [ "$status" -ne 5 ]; then  # 5: the arguments given selected none of them
    exit "$status"
fi
