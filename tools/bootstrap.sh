#!/usr/bin/env bash
# One command that does everything on a fresh Debian 12 machine: installs the packages that are
# missing, configures and builds yuz in build/, then renders the default clip (`render`, the
# default) or runs the test suite (`test`).
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-render}

packages=$(grep -v '^#' tools/debian-packages.txt | tr '\n' ' ')
missing=()
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "Installing: ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$jobs"

case "$what" in
  render)
    # The Chapter 8 clip at preview quality (the scene's own 64 spp is the overnight setting):
    # EXRs, PNG previews and renders/merhaba/merhaba.mp4.
    build/yuz render scenes/merhaba.toml --spp 16
    ;;
  test)
    ctest --test-dir build --output-on-failure -j "$jobs" --timeout 600
    ;;
  *)
    echo "usage: tools/bootstrap.sh [render|test]" >&2
    exit 2
    ;;
esac
