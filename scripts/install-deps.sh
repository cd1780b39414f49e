#!/usr/bin/env bash
# Installs what the project needs on Debian 12, only what is missing (fast when all is there).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

packages=(cmake ninja-build g++ ccache pkg-config
  libeigen3-dev nlohmann-json3-dev libassimp-dev libsuitesparse-dev libopenblas-dev
  zlib1g-dev  # planner/io/png_image.h (compare's map.png; also pulled in by libassimp-dev)
  qtbase5-dev qtwebengine5-dev libqt5webchannel5-dev libqt5websockets5-dev libqt5opengl5-dev
  libvtk9-dev libvtk9-qt-dev
  libbenchmark-dev libgtest-dev
  xvfb xauth libgl1-mesa-dri xdotool imagemagick
  poppler-utils  # pdftotext: the window test reads the report PDF back
  chromium
  clang  # scripts/fuzz.sh: libFuzzer harnesses (tests/fuzz)
  dpkg-dev  # scripts/package.sh, tests/install: dpkg-shlibdeps computes the package's Depends
  python3-numpy  # scripts/graft-shape-metrics.py
  pybind11-dev python3-dev python3-pytest)  # the Python binding (python/) and its tests (tests/python)

sudo_cmd=""
[ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js may come from elsewhere than Debian (with its own npm): ask for the command.
command -v npm >/dev/null 2>&1 || missing+=(nodejs npm)
if ((${#missing[@]})); then
  echo "== installing: ${missing[*]}"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# The broad test sets (tests/broad) measure the CLI's results in Python, independently of the C++.
if ! python3 -c "import numpy, scipy, trimesh, rtree, matplotlib" 2>/dev/null; then
  echo "== pip install (broad test sets)"
  python3 -m pip --version >/dev/null 2>&1 || { $sudo_cmd apt-get update -qq; DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq python3-pip >/dev/null; }
  python3 -m pip install --quiet --break-system-packages numpy scipy trimesh rtree matplotlib
fi

# pytest for the python3 on PATH too, when that is not Debian's (pyenv, a virtual environment).
python3 -c "import pytest" 2>/dev/null || python3 -m pip install --quiet --break-system-packages pytest

# The panel tests drive headless Chromium with playwright-core (no browser download).
panel="$here/tests/host/panel"
if [ -f "$panel/package.json" ] && [ ! -d "$panel/node_modules/playwright-core" ]; then
  echo "== npm install (panel tests)"
  (cd "$panel" && npm install --no-audit --no-fund --silent)
fi

# The accuracy oracle (tests/benchmarks/fem_oracle, Python): numpy and scipy; scikit-sparse
# (CHOLMOD) makes its solves several times faster. 0.4.16 is the last release that builds against
# Debian 12's SuiteSparse 5 (0.5 needs SuiteSparse 7).
if ! python3 -c "import numpy, scipy, sksparse" >/dev/null 2>&1; then
  echo "== pip install (fem oracle)"
  if ! python3 -m pip --version >/dev/null 2>&1; then
    DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq python3-pip python3-dev >/dev/null
  fi
  python3 -m pip install -q --break-system-packages numpy scipy "scikit-sparse==0.4.16" ||
    python3 -m pip install -q --break-system-packages numpy scipy
fi
