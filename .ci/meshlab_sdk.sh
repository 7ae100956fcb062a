#!/usr/bin/env bash
# Prepares the MeshLab 2020.09 SDK for building plugin/meshlab on Debian bookworm (run as root).
#
# MeshLab ships no development package, so the SDK is: the installed meshlab
# (libmeshlab-common.so, meshlabserver, the system plugins) + the headers of
# Debian's own source package of the same version (src/common, bundled vcglib)
# + Qt5/GLEW/Eigen development packages. Idempotent: every step is skipped when
# its result is already there. Prints the SDK folder on the last line, so
#   MESHLAB_SDK_DIR=$(bash .ci/meshlab_sdk.sh | tail -n1)
set -euo pipefail

sdk_root="${LASTRESORT_SDK_DIR:-$HOME/.cache/lastresort/meshlab-sdk}"
export DEBIAN_FRONTEND=noninteractive

log() { echo "meshlab_sdk: $*" >&2; }

packages=(meshlab qtbase5-dev libqt5opengl5-dev libqt5xmlpatterns5-dev libglew-dev libeigen3-dev
          xvfb xauth dpkg-dev cmake ninja-build g++ xdotool imagemagick x11-utils)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
apt_updated=0
if ((${#missing[@]})); then
  log "installing ${missing[*]}"
  apt-get update -qq >&2
  apt_updated=1
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

# Debian's source package of the installed version: the only reachable copy of MeshLab's headers.
version="$(dpkg-query -W -f='${Version}' meshlab)"
upstream="${version#*:}"; upstream="${upstream%-*}"; upstream="${upstream%+*}"
src_dir="$(ls -d "$sdk_root"/meshlab-"$upstream"* 2>/dev/null | head -n1 || true)"
if [[ -z "$src_dir" || ! -f "$src_dir/src/common/interfaces.h" ]]; then
  if ! grep -rqs "^deb-src .* bookworm main\|^Types:.*deb-src" /etc/apt/sources.list /etc/apt/sources.list.d/; then
    log "adding deb-src for bookworm main"
    # deb822 with the same Signed-By as Debian's own entry: apt refuses one source with two keyrings.
    cat > /etc/apt/sources.list.d/lastresort-deb-src.sources <<'SRC'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
    apt_updated=0
  fi
  ((apt_updated)) || apt-get update -qq >&2
  mkdir -p "$sdk_root"
  log "fetching the meshlab $version source package into $sdk_root"
  (cd "$sdk_root" && apt-get source -qq "meshlab=$version" >&2)
  src_dir="$(ls -d "$sdk_root"/meshlab-"$upstream"* | head -n1)"
fi
[[ -f "$src_dir/src/common/interfaces.h" ]] || { log "no src/common/interfaces.h in $src_dir"; exit 1; }

lib="$(dpkg -L meshlab | grep '/libmeshlab-common\.so$' | head -n1)"
[[ -n "$lib" ]] || { log "libmeshlab-common.so not found in the meshlab package"; exit 1; }
log "headers: $src_dir/src/common, vcglib: $src_dir/vcglib, library: $lib"
export MESHLAB_SDK_DIR="$src_dir"
echo "$src_dir"
