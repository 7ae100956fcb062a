#!/usr/bin/env bash
# Makes a private MeshLab in DIR that loads the system plugins plus PLUGIN.so,
# without touching the installed MeshLab:
#   bash plugin/meshlab/private_meshlab.sh DIR build/plugin/meshlab/libfilter_lastresort.so
#   xvfb-run -a DIR/bin/meshlabserver -i in.ply -s script.mlx -o out.ply -m vf ff fq fc
#   DIR/bin/meshlab in.ply
# MeshLab 2020.09 finds its plugins from the binary's real path (/proc/self/exe):
# a copy of the binary in DIR/bin reads DIR/lib/x86_64-linux-gnu/meshlab/plugins
# (a symlinked binary would read the system folder).
set -euo pipefail
dir="$1"; plugin="$2"
system_lib="${MESHLAB_LIB_DIR:-/usr/lib/x86_64-linux-gnu/meshlab}"
lib="$dir/lib/x86_64-linux-gnu/meshlab"
mkdir -p "$dir/bin" "$lib/plugins"
for exe in meshlabserver meshlab; do
  cp -f "$(command -v "$exe")" "$dir/bin/$exe"
done
ln -sf "$system_lib/libmeshlab-common.so" "$lib/libmeshlab-common.so"
for p in "$system_lib"/plugins/*.so; do
  [[ "$(basename "$p")" == "$(basename "$plugin")" ]] || ln -sf "$p" "$lib/plugins/"
done
cp -f "$plugin" "$lib/plugins/"
echo "$dir"
