#!/usr/bin/env bash
# gestalt's set-up, build, main job and tests in one script (the README's two commands).
#   scripts/dev.sh run    install missing Debian packages, configure, build, run the main job
#   scripts/dev.sh test   the same set-up, then the whole test suite (ctest: GoogleTest, pytest)
# Idempotent and incremental: a second run installs nothing and rebuilds only what changed
# (ninja + ccache). Environment: BUILD_DIR (default build), JOBS (default 2).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT=$PWD
BUILD_DIR=${BUILD_DIR:-$ROOT/build}
JOBS=${JOBS:-2}
PYTHON=/usr/bin/python3   # Debian's Python: it has numpy and pytest from apt
# ccache keys on paths relative to the checkout, so clones in other folders (CI) hit the cache.
export CCACHE_BASEDIR=$ROOT

install_packages() {
  local wanted missing=()
  wanted=$(grep -v '^\s*#' .ci/debian-packages.txt | tr -s ' \n' '\n' | grep -v '^$')
  for p in $wanted; do
    dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q '^install ok installed$' || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "installing: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo=sudo
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq "${missing[@]}"
}

build() {
  if [ ! -f "$BUILD_DIR/build.ninja" ]; then
    cmake -G Ninja -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DPython_EXECUTABLE="$PYTHON"
  fi
  cmake --build "$BUILD_DIR" -j "$JOBS"
}

run_main_job() {
  mkdir -p "$ROOT/out"
  "$BUILD_DIR/examples/example_wheel" --out "$ROOT/out"
  PYTHONPATH="$BUILD_DIR/python" "$PYTHON" "$ROOT/examples/wheel.py" --out "$ROOT/out/py"
  "$BUILD_DIR/tools/gestalt" check "$ROOT/out/wheel.stl"
  "$BUILD_DIR/tools/gestalt" compare "$ROOT/out/wheel.ply" "$ROOT/out/py/wheel.ply"
}

case "${1:-}" in
  run)  install_packages; build; run_main_job ;;
  test) install_packages; build; cd "$BUILD_DIR" && ctest --output-on-failure -j "$JOBS" ;;
  *)    echo "usage: scripts/dev.sh run|test" >&2; exit 2 ;;
esac
