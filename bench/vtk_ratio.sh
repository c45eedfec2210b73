#!/usr/bin/env bash
# Issue 4 item 9's figure in one command: the default blunt fin frame's time
# in hexray against VTK 9.1's unstructured-grid ray caster, measured in the
# same run and interleaved (hexray, VTK, hexray, VTK, ...), so the ratio is
# not spoiled by what the machine did in between. hexray is timed twice a
# round: as shipped (adaptive refinement, the default) and tracing every
# pixel (render.adaptive_tolerance = 0). Prints one JSON line.
#
#   bench/vtk_ratio.sh [ROUNDS] [HEXRAY]     defaults: 3, build/hexray
#
# Needs ../shared/data/bluntfin, python3-vtk9 and xvfb (see bench/README.md);
# prints {"skipped": ...} and exits 0 where any of them is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-3}
hexray=${2:-build/hexray}
data=../shared/data/bluntfin

skip() { printf '{"skipped": "%s"}\n' "$1"; exit 0; }
[[ -f $data/bluntfinxyz.bin && -f $data/bluntfinq.bin ]] || skip "$data is absent"
/usr/bin/python3 -c 'import vtk' 2>/dev/null || skip "python3-vtk9 is not installed"
command -v xvfb-run >/dev/null || skip "xvfb-run is not installed"
[[ -x $hexray ]] || skip "$hexray is not built"

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
hexray_ms=() every_ms=() vtk_ms=()
render_ms() {
    "$hexray" render scenes/bluntfin.toml --set "object.0.grid=$PWD/$data/bluntfinxyz.bin" \
        --set "object.0.solution=$PWD/$data/bluntfinq.bin" -q --stats -o "$out/frame.exr" "$@" |
        sed -n 's/.*"render_ms": \([0-9.]*\).*/\1/p'
}
for ((r = 0; r < rounds; r++)); do
    hexray_ms+=("$(render_ms)")
    every_ms+=("$(render_ms --set render.adaptive_tolerance=0)")
    vtk=$(xvfb-run -a -s "-screen 0 1024x768x24" /usr/bin/python3 bench/vtk_reference.py --frames 3 | tail -n 1)
    vtk_ms+=("$(sed -n 's/.*"ms_median": \([0-9.]*\).*/\1/p' <<<"$vtk")")
done
/usr/bin/python3 - "${hexray_ms[*]}" "${every_ms[*]}" "${vtk_ms[*]}" <<'PY'
import json, statistics, sys
h, e, v = ([float(x) for x in arg.split()] for arg in sys.argv[1:4])
hm, em, vm = statistics.median(h), statistics.median(e), statistics.median(v)
print(json.dumps({"hexray_render_ms": h, "hexray_every_pixel_ms": e, "vtk_ms_median": v,
                  "hexray_median": hm, "hexray_every_pixel_median": em, "vtk_median": vm,
                  "ratio": round(hm / vm, 3), "ratio_every_pixel": round(em / vm, 3), "target": 0.25}))
PY
# Issue 13's rectilinear rows against vtkFixedPointVolumeRayCastMapper: one
# more JSON line (bench/vtk_rectilinear.py).
xvfb-run -a -s "-screen 0 1024x768x24" /usr/bin/python3 bench/vtk_rectilinear.py --rounds "$rounds" --hexray "$hexray"
