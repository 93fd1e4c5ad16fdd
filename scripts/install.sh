#!/usr/bin/env bash
# Install navrl into ./.venv: the Debian libraries headless rendering needs (Mesa's
# software EGL), then the package with its test extras. Safe to rerun.
set -euo pipefail
cd "$(dirname "$0")/.."

gl_packages=(libegl1 libegl-mesa0 libgl1-mesa-dri libglvnd0 libopengl0 libgles2)
if command -v apt-get >/dev/null 2>&1; then
  missing=()
  for p in "${gl_packages[@]}"; do
    dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
  done
  if ((${#missing[@]})); then
    if [ "$(id -u)" -eq 0 ]; then
      apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
    else
      echo "navrl renders with EGL; install: sudo apt-get install ${missing[*]}" >&2
    fi
  fi
fi

python=${PYTHON:-python3.11}
command -v "$python" >/dev/null 2>&1 || python=python3
[ -d .venv ] || "$python" -m venv .venv
. .venv/bin/activate
pip install -q --upgrade pip
# torch is pinned in pyproject.toml to the CPU build these machines carry; on a GPU
# machine install the CUDA build of the same version first (see README).
pip install -q -e ".[test]"
