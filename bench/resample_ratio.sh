#!/usr/bin/env bash
# Issue 11 item 6's figure in one command: resampling the blunt fin's
# density `isoparametric` as a whole `hexray resample` process (start-up,
# reading, deriving density, sampling, writing the .vti: the wall clock of
# the process) against vtkResampleToImage's Update() alone (its reading not
# counted; bench/vtk_resample.py), interleaved round by round (hexray, VTK,
# hexray, VTK, ...) so both see the same machine. For each output size it
# prints one JSON line: both medians, their ratio (the issue's target: at
# most 0.2), hexray's sampling time and points per second per core, and the
# last round's node-by-node comparison with VTK.
#
#   bench/resample_ratio.sh [ROUNDS] [HEXRAY] [DIMS...]
#       defaults: 5, build/hexray, 40x32x32 80x64x64 160x128x128
#   BASELINE=other/hexray bench/resample_ratio.sh ...
#       also runs another build's process in each round (its median and
#       `speedup` = baseline / hexray in the line), for before/after figures
#
# Each line carries the load average (1 min) before and after the size's rounds.
# Needs ../shared/data/bluntfin and python3-vtk9; prints {"skipped": ...}
# and exits 0 where either is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-5}
hexray=${2:-build/hexray}
shift $(($# < 2 ? $# : 2))
sizes=("$@")
((${#sizes[@]})) || sizes=(40x32x32 80x64x64 160x128x128)
data=../shared/data/bluntfin

skip() { printf '{"skipped": "%s"}\n' "$1"; exit 0; }
[[ -f $data/bluntfinxyz.bin && -f $data/bluntfinq.bin ]] || skip "$data is absent"
/usr/bin/python3 -c 'import vtk' 2>/dev/null || skip "python3-vtk9 is not installed"
[[ -x $hexray ]] || skip "$hexray is not built"

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
baseline=${BASELINE:-}
run_hexray() {  # BINARY DIMS: one whole process, its --stats line; its wall clock in $elapsed_us
    local timed  # the process alone, from its start to its exit (bench/process_wall.py)
    timed=$(/usr/bin/python3 bench/process_wall.py "$1" resample "$data/bluntfinxyz.bin" "$data/bluntfinq.bin" \
        --field density --method isoparametric --dims "$2" -o "$out/fin.vti" --quiet --stats)
    elapsed_us=${timed%%$'\n'*}
    line=${timed#*$'\n'}
}
for dims in "${sizes[@]}"; do
    wall_ms=() stats=() vtk_ms=() base_ms=()
    load_before=$(cut -d' ' -f1 /proc/loadavg)
    for ((r = 0; r < rounds; r++)); do
        if [[ -n $baseline ]]; then
            run_hexray "$baseline" "$dims"
            base_ms+=("$elapsed_us")
        fi
        run_hexray "$hexray" "$dims"
        wall_ms+=("$elapsed_us")  # microseconds, as integers
        stats+=("$line")
        compare=()
        ((r == rounds - 1)) && compare=(--compare "$out/fin.vti")
        vtk=$(/usr/bin/python3 bench/vtk_resample.py --dims "$dims" --rounds 1 "${compare[@]}")
        vtk_ms+=("$vtk")
    done
    load_after=$(cut -d' ' -f1 /proc/loadavg)
    /usr/bin/python3 - "$dims" "${wall_ms[*]}" "$(printf '%s\n' "${stats[@]}")" "$(printf '%s\n' "${vtk_ms[@]}")" \
        "${base_ms[*]:-}" "$load_before" "$load_after" <<'PY'
import json, statistics, sys
dims, wall, stats, vtk = sys.argv[1], [int(w) / 1000 for w in sys.argv[2].split()], \
    [json.loads(l) for l in sys.argv[3].splitlines()], [json.loads(l) for l in sys.argv[4].splitlines()]
base = [int(w) / 1000 for w in sys.argv[5].split()]
vtk_ms = [v["update_ms_median"] for v in vtk]
hm, vm = statistics.median(wall), statistics.median(vtk_ms)
extra = {"baseline_process_ms": base, "baseline_median": statistics.median(base),
         "speedup": round(statistics.median(base) / hm, 3)} if base else {}
print(json.dumps({"dims": dims, "points": stats[0]["points"], "load_before": float(sys.argv[6]),
                  "load_after": float(sys.argv[7]), "hexray_process_ms": wall,
                  "vtk_update_ms": vtk_ms, "hexray_median": hm, "vtk_median": vm, "ratio": round(hm / vm, 3),
                  "target": 0.2, "hexray_sample_ms_median": statistics.median(s["sample_ms"] for s in stats),
                  "points_per_second_per_core": round(statistics.median(s["points_per_second_per_core"] for s in stats)),
                  "threads": stats[0]["threads"], "walk": stats[-1]["walk"], "fallback": stats[-1]["fallback"],
                  "outside": stats[-1]["outside"], **extra, "compare": vtk[-1].get("compare")}))
PY
done
