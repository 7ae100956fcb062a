#!/usr/bin/env bash
# Screenshot of the MeshLab GUI running "Select Missing Boundary Faces" on the
# bumpy-sphere sample (tests/meshlab/sample_inputs.py), under Xvfb:
#   bash plugin/meshlab/screenshot.sh [PLUGIN.so] [OUT.png]
# The GUI is driven with xdotool at fixed positions of a 1280x800 screen (menus
# Filters > Selection > Select Missing Boundary Faces, then Apply); the filter's
# tet mesh defaults to surface.mesh beside surface.ply. Needs xvfb-run, xdotool
# and ImageMagick's import (.ci/meshlab_sdk.sh installs them).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
plugin="${1:-}"
if [[ -z "$plugin" ]]; then  # the newest build
  plugin="$(find "$root" -maxdepth 4 -path "$root/build*/plugin/meshlab/libfilter_lastresort.so" -printf '%T@ %p\n' \
            | sort -rn | head -n1 | cut -d' ' -f2-)"
fi
out="$(realpath -m "${2:-$here/screenshot.png}")"
[[ -f "$plugin" ]] || { echo "screenshot: plugin not built (pass its path)" >&2; exit 1; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

python3 "$root/tests/meshlab/sample_inputs.py" "$work"
mv "$work/tets.mesh" "$work/surface.mesh"
bash "$here/private_meshlab.sh" "$work/meshlab" "$plugin" >/dev/null

cat > "$work/drive.sh" <<DRIVE
set -euo pipefail
"$work/meshlab/bin/meshlab" "$work/surface.ply" > "$work/gui.log" 2>&1 &
pid=\$!
trap 'kill \$pid 2>/dev/null || true' EXIT
for _ in \$(seq 60); do
  w=\$(xdotool search --onlyvisible --class meshlab 2>/dev/null | head -n1 || true)
  [[ -n "\$w" ]] && break
  sleep 0.5
done
[[ -n "\$w" ]] || { echo "screenshot: no MeshLab window" >&2; exit 1; }
sleep 3
xdotool windowsize "\$w" 1280 800 windowmove "\$w" 0 0
sleep 2
xdotool mousemove 120 10 click 1; sleep 1     # Filters
xdotool mousemove 155 86 click 1; sleep 1     # Selection
xdotool mousemove 640 512 click 1; sleep 2    # Select Missing Boundary Faces
xdotool mousemove 297 309 click 1; sleep 3    # Apply
xdotool mousemove 104 309 click 1; sleep 2    # Close
import -window root "$out"
DRIVE
xvfb-run -a -s "-screen 0 1280x800x24" bash "$work/drive.sh"
# The GUI's log has the filter's line: proof that it ran (not just a picture).
grep -h "Select Missing Boundary Faces: " "$work/gui.log" || { echo "screenshot: the filter did not run" >&2; exit 1; }
echo "$out"
