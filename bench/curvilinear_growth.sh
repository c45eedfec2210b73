#!/usr/bin/env bash
# Issue 13's growth figures for the curvilinear ray caster: how a frame's
# time grows with cells (the generated warped box from 16³ to 128³ cells, at
# 512²) and with pixels (the 32³-cell box from 256² to 1024²), every pixel
# traced (render.adaptive_tolerance = 0), isoparametric, the default
# pre-integration. One JSON line per frame: render_ms (median of ROUNDS),
# volume_spans (cells crossed) and ns per cell crossed per core, twice: from
# the wall clock (render_ms × threads: right on an idle machine only) and
# from the process's CPU time (user + system, /usr/bin/time) less a 16²
# frame's (start-up, loading, prepare), which a loaded machine does not
# inflate by the cores it withholds.
#
#   bench/curvilinear_growth.sh [ROUNDS] [HEXRAY]     defaults: 3, build/hexray
#
# THREADS (default 2) sets --threads.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-3}
hexray=${2:-build/hexray}
threads=${THREADS:-2}
[[ -x $hexray ]] || { printf '{"skipped": "%s is not built"}\n' "$hexray"; exit 0; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cat >"$out/warped.toml" <<'TOML'
[camera]
eye = [3.0, 2.4, 4.2]
look_at = [0.0, 0.0, 0.0]
up = [0.0, 1.0, 0.0]
fov = 40.0

[[object]]
type = "curvilinear_volume"
source = "generate:warped_box"
field = "value"
interpolation = "isoparametric"
transfer = { preset = "paper", opacity_unit = 2.0 }
TOML
run() {  # NODES SIZE: the --stats line, then the CPU seconds (user + system) on the last line
    /usr/bin/time -f "%U %S" -o "$out/time" "$hexray" render "$out/warped.toml" -q --stats -o "$out/frame.exr" \
        --threads "$threads" --width "$2" --height "$2" --set "object.0.dims=[$1, $1, $1]" \
        --set render.adaptive_tolerance=0
    awk '{print $1 + $2}' "$out/time"
}
frame() {  # NODES SIZE
    local ms=() cpu=() base=() stats
    for ((r = 0; r < rounds; r++)); do
        base+=("$(run "$1" 16 | tail -n 1)")
        stats=$(run "$1" "$2")
        ms+=("$(sed -n 's/.*"render_ms": \([0-9.]*\).*/\1/p' <<<"$stats")")
        cpu+=("$(tail -n 1 <<<"$stats")")
    done
    /usr/bin/python3 - "$1" "$2" "$threads" "$(sed -n 's/.*"volume_spans": \([0-9]*\).*/\1/p' <<<"$stats")" \
        "${ms[*]}" "${cpu[*]}" "${base[*]}" <<'PY'
import json, statistics, sys
nodes, size, threads, spans = (int(x) for x in sys.argv[1:5])
ms, cpu, base = ([float(x) for x in arg.split()] for arg in sys.argv[5:8])
m = statistics.median(ms)
render_cpu = statistics.median(c - b for c, b in zip(cpu, base))
print(json.dumps({"cells": (nodes - 1) ** 3, "size": size, "threads": threads, "render_ms": ms, "median_ms": m,
                  "volume_spans": spans, "ns_per_cell_crossed_per_core": round(m * 1e6 * threads / spans, 1),
                  "cpu_s": cpu, "cpu_s_16px_frame": base,
                  "ns_per_cell_crossed_per_core_cpu": round(render_cpu * 1e9 / spans, 1)}))
PY
}
for nodes in 17 33 65 129; do frame "$nodes" 512; done
for size in 256 1024; do frame 33 "$size"; done
