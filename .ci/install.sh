#!/usr/bin/env bash
# Sets up everything on a fresh Debian/Ubuntu machine (run as root, or with sudo
# available): system packages, the MeshLab SDK, a virtual environment .venv with
# lastresort and its test dependencies. Idempotent; safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."
export DEBIAN_FRONTEND=noninteractive
SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"

packages=(g++ cmake ninja-build libgtest-dev libgmp-dev clang libclang-rt-14-dev python3-venv python3-dev python3-pip
          xvfb xauth)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# A Python that already has venv (e.g. pyenv's) needs no python3-* packages from apt.
if python3 -c "import venv, ensurepip" 2>/dev/null; then
  filtered=(); for p in "${missing[@]}"; do [[ "$p" == python3-* ]] || filtered+=("$p"); done
  missing=("${filtered[@]}")
fi
if ((${#missing[@]})); then
  echo "install: apt packages ${missing[*]}"
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The MeshLab 2020.09 SDK (Debian's meshlab + its source package headers) for plugin/meshlab.
$SUDO bash .ci/meshlab_sdk.sh >/dev/null

if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install -q --upgrade pip
.venv/bin/python -m pip install -q ".[test]"
echo "install: done (.venv/bin/lastresort is the command line)"
