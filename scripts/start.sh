#!/usr/bin/env bash
# Quick start, command one: install, then start RobotAnno Studio connected to the simulated controller.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec .venv/bin/python -m app --connect sim:// "$@"
