#!/usr/bin/env bash
# Create .venv and install floorbot with its development tools (Python 3.11 + pip).
set -euo pipefail
cd "$(dirname "$0")"
PY="${PYTHON:-python3.11}"
command -v "$PY" >/dev/null 2>&1 || PY=python3
"$PY" -m venv .venv
.venv/bin/python -m pip install --quiet --upgrade pip
.venv/bin/python -m pip install --quiet -e ".[dev]"
.venv/bin/python -c "import floorbot, cv2, embreex, poselib, numba; print('floorbot set up, OpenCV', cv2.__version__)"
