#!/bin/bash
# What sizing a CPU frame's strips to ~0.5 s costs (issue 19 item 4; docs/decisions.md,
# "Progress"): the same 3840x2160 frames in fixed strips (HFR_CPU_STRIP_SECONDS=0: two
# launches), strips of 0.5 s (the default) and of 1 ms (4 rows, ~520 launches: the cost of a
# launch boundary, amplified), alternated, the order reversed every other rep (the second of
# two runs back to back was the slower by ~5-10 % here, whichever it was); then the medians of the frame's wall time
# (hfr render --verbose's "frame" figure: the gaps between launches included) and of the
# kernels' event times, and each mode against the fixed strips.
#   bench/strip_cost.sh [REPS]       (HFR=path/to/hfr, default build/release/host/hfr)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
hfr=${HFR:-$root/build/release/host/hfr}
reps=${1:-5}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for rep in $(seq "$reps"); do
    for case in "default exact" "default pom" "closeup exact"; do
        set -- $case
        modes="0 0.5 0.001"
        [ $((rep % 2)) -eq 0 ] && modes="0.001 0.5 0"
        for mode in $modes; do
            HFR_CPU_STRIP_SECONDS=$mode "$hfr" render "$root/assets/scenes/$1.json" --technique "$2" \
                --width 3840 --height 2160 --verbose -o "$out/frame.png" 2>&1 >/dev/null |
                awk -v c="$1/$2" -v m="$mode" '/^kernels: primary/ {
                    printf "%s %s %.1f %.3f\n", c, m, $3 + $6 + $9, $(NF - 1) }
                    /^kernels: march \+ shade/ { printf "%s %s %.1f %.3f\n", c, m, $5, $(NF - 1) }'
        done
    done
done | tee "$out/runs.txt" >&2
# medians per case and mode, and each mode's against mode 0 of the same case
sort -k1,1 -k2,2 -k4,4n "$out/runs.txt" | awk '
    { key = $1 " " $2; n[key]++; wall[key, n[key]] = $4; kern[key, n[key]] = $3
      if (!(key in seen)) { seen[key] = 1; order[++keys] = key } }
    function median(arr, key, count,   i, v, tmp, j, t) {
        for (i = 1; i <= count; i++) tmp[i] = arr[key, i]
        for (i = 2; i <= count; i++) { v = tmp[i]; for (j = i - 1; j >= 1 && tmp[j] > v; j--) tmp[j + 1] = tmp[j]; tmp[j + 1] = v }
        return count % 2 ? tmp[(count + 1) / 2] : (tmp[count / 2] + tmp[count / 2 + 1]) / 2 }
    END {
        printf "%-16s %-6s %10s %12s %8s\n", "case", "strips", "frame s", "kernels ms", "vs 0"
        for (k = 1; k <= keys; k++) {
            key = order[k]; split(key, f, " ")
            w = median(wall, key, n[key]); base = median(wall, f[1] " 0", n[f[1] " 0"])
            printf "%-16s %-6s %10.3f %12.1f %+7.1f%%\n", f[1], f[2], w, median(kern, key, n[key]),
                   100 * (w / base - 1) }
    }'
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
