#!/usr/bin/env bash
# Issue 4 item 9's figure in one command: the default blunt fin frame's time
# in hexray against VTK 9.1's unstructured-grid ray caster, measured in the
# same run and interleaved (hexray, VTK, hexray, VTK, ...), so the ratio is
# not spoiled by what the machine did in between. hexray is timed twice a
# round: as shipped (adaptive refinement, the default), tracing every pixel
# (render.adaptive_tolerance = 0; issue 13's like-for-like row), the same
# with R's physical trilinear interpolation, and every pixel on one thread
# (issue 13: 2 threads ≥ 1.8× one). Prints one JSON line.
#
#   bench/vtk_ratio.sh [ROUNDS] [HEXRAY] [SIZE]     defaults: 3, build/hexray, 512
#
# SIZE: the frame's width and height on both sides (issue 13: the ratio
# must not grow from 256 to 1024). THREADS (default 2) sets hexray's
# --threads for all but the one-thread row; VTK's mapper uses every core.
# BASELINE=path/to/another/hexray adds that build's default and every-pixel
# rows to each round (before and after a change, interleaved with VTK in
# one run); RECTILINEAR=0 leaves out the rectilinear line; EXTRA_ROWS=0 the
# trilinear and one-thread rows (null in the JSON), for a shorter run.
#
# Needs ../shared/data/bluntfin, python3-vtk9 and xvfb (see bench/README.md);
# prints {"skipped": ...} and exits 0 where any of them is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-3}
hexray=${2:-build/hexray}
size=${3:-512}
threads=${THREADS:-2}
data=../shared/data/bluntfin

skip() { printf '{"skipped": "%s"}\n' "$1"; exit 0; }
[[ -f $data/bluntfinxyz.bin && -f $data/bluntfinq.bin ]] || skip "$data is absent"
/usr/bin/python3 -c 'import vtk' 2>/dev/null || skip "python3-vtk9 is not installed"
command -v xvfb-run >/dev/null || skip "xvfb-run is not installed"
[[ -x $hexray ]] || skip "$hexray is not built"

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
baseline=${BASELINE:-}
hexray_ms=() every_ms=() trilinear_ms=() one_thread_ms=() vtk_ms=() base_ms=() base_every_ms=()
render_ms() {  # THREADS [--set ...]
    local n=$1
    shift
    "${binary:-$hexray}" render scenes/bluntfin_volume.toml --set "object.0.grid=$PWD/$data/bluntfinxyz.bin" \
        --set "object.0.solution=$PWD/$data/bluntfinq.bin" -q --stats -o "$out/frame.exr" \
        --width "$size" --height "$size" --threads "$n" "$@" |
        sed -n 's/.*"render_ms": \([0-9.]*\).*/\1/p'
}
load_start=$(cut -d' ' -f1 /proc/loadavg)  # the machine's 1-minute load average, before and after
for ((r = 0; r < rounds; r++)); do
    hexray_ms+=("$(render_ms "$threads")")
    every_ms+=("$(render_ms "$threads" --set render.adaptive_tolerance=0)")
    if [[ ${EXTRA_ROWS:-1} != 0 ]]; then
        trilinear_ms+=("$(render_ms "$threads" --set render.adaptive_tolerance=0 --set object.0.interpolation=trilinear)")
        one_thread_ms+=("$(render_ms 1 --set render.adaptive_tolerance=0)")
    fi
    if [[ -n $baseline ]]; then
        base_ms+=("$(binary=$baseline render_ms "$threads")")
        base_every_ms+=("$(binary=$baseline render_ms "$threads" --set render.adaptive_tolerance=0)")
    fi
    vtk=$(xvfb-run -a -s "-screen 0 1100x1100x24" /usr/bin/python3 bench/vtk_reference.py --frames 3 --size "$size" |
        tail -n 1)
    vtk_ms+=("$(sed -n 's/.*"ms_median": \([0-9.]*\).*/\1/p' <<<"$vtk")")
done
/usr/bin/python3 - "$size" "$threads" "${hexray_ms[*]}" "${every_ms[*]}" "${trilinear_ms[*]}" "${one_thread_ms[*]}" \
    "${vtk_ms[*]}" "${base_ms[*]}" "${base_every_ms[*]}" "$load_start $(cut -d' ' -f1 /proc/loadavg)" <<'PY'
import json, statistics, sys
size, threads = int(sys.argv[1]), int(sys.argv[2])
h, e, t, o, v = ([float(x) for x in arg.split()] for arg in sys.argv[3:8])
hm, em, vm = (statistics.median(x) for x in (h, e, v))
tm, om = (statistics.median(x) if x else None for x in (t, o))
def ratio(a, b): return round(a / b, 3) if a is not None else None
row = {"size": size, "threads": threads, "load_average": [float(x) for x in sys.argv[10].split()], "hexray_render_ms": h,
       "hexray_every_pixel_ms": e, "hexray_trilinear_every_pixel_ms": t, "hexray_one_thread_every_pixel_ms": o,
       "vtk_ms_median": v, "hexray_median": hm, "hexray_every_pixel_median": em,
       "hexray_trilinear_every_pixel_median": tm, "hexray_one_thread_every_pixel_median": om, "vtk_median": vm,
       "ratio": ratio(hm, vm), "ratio_every_pixel": ratio(em, vm),
       "ratio_trilinear_every_pixel": ratio(tm, vm), "thread_speedup": round(om / em, 2) if om else None,
       "targets": {"ratio": 0.1, "ratio_every_pixel": 0.5, "thread_speedup": 1.8}}
if sys.argv[8]:
    b, be = ([float(x) for x in arg.split()] for arg in sys.argv[8:10])
    row.update({"baseline_render_ms": b, "baseline_every_pixel_ms": be,
                "baseline_ratio": round(statistics.median(b) / vm, 3),
                "baseline_ratio_every_pixel": round(statistics.median(be) / vm, 3)})
print(json.dumps(row))
PY
[[ ${RECTILINEAR:-1} == 0 ]] && exit 0
# Issue 13's rectilinear rows against vtkFixedPointVolumeRayCastMapper: one
# more JSON line (bench/vtk_rectilinear.py).
# The same SIZE, THREADS and BASELINE (the line ran at 512², without the
# baseline, whatever they were).
xvfb-run -a -s "-screen 0 1100x1100x24" /usr/bin/python3 bench/vtk_rectilinear.py --rounds "$rounds" --hexray "$hexray" \
    --size "$size" --threads "$threads" ${baseline:+--baseline "$baseline"}
