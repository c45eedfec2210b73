#!/usr/bin/env bash
# Issue 13's growth figures for the curvilinear ray caster: how a frame's
# time grows with cells (the generated warped box from 16³ to 128³ cells, at
# 512²) and with pixels (the 32³-cell box from 256² to 1024²), every pixel
# traced (render.adaptive_tolerance = 0), isoparametric, the default
# pre-integration. One JSON line per frame: render_ms (median of ROUNDS),
# volume_spans (cells crossed) and ns per cell crossed per core.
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
frame() {  # NODES SIZE
    local ms=() stats
    for ((r = 0; r < rounds; r++)); do
        stats=$("$hexray" render "$out/warped.toml" -q --stats -o "$out/frame.exr" --threads "$threads" \
            --width "$2" --height "$2" --set "object.0.dims=[$1, $1, $1]" --set render.adaptive_tolerance=0)
        ms+=("$(sed -n 's/.*"render_ms": \([0-9.]*\).*/\1/p' <<<"$stats")")
    done
    /usr/bin/python3 - "$1" "$2" "$threads" "$(sed -n 's/.*"volume_spans": \([0-9]*\).*/\1/p' <<<"$stats")" \
        "${ms[*]}" <<'PY'
import json, statistics, sys
nodes, size, threads, spans = (int(x) for x in sys.argv[1:5])
ms = [float(x) for x in sys.argv[5].split()]
m = statistics.median(ms)
print(json.dumps({"cells": (nodes - 1) ** 3, "size": size, "threads": threads, "render_ms": ms, "median_ms": m,
                  "volume_spans": spans, "ns_per_cell_crossed_per_core": round(m * 1e6 * threads / spans, 1)}))
PY
}
for nodes in 17 33 65 129; do frame "$nodes" 512; done
for size in 256 1024; do frame 33 "$size"; done
