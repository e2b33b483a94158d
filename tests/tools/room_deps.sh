#!/usr/bin/env bash
# The rooms of host/ (docs/architecture.md) depend on each other in one direction only: a file
# of a room may include headers of its own room and of the rooms listed before it in ORDER,
# never of a room listed after it, so the rooms have no cycles. Also: every #include of a host
# header names its room ("render/frame.h"), and every .c/.cpp file under host/ is listed in
# host/CMakeLists.txt.   bash room_deps.sh <source root>
set -u
root=${1:?usage: room_deps.sh <source root>}
ORDER=(base scene io cl render study bench gen cmd)
rank() { local i; for i in "${!ORDER[@]}"; do [ "${ORDER[$i]}" = "$1" ] && { echo "$i"; return; }; done; echo -1; }
bad=0
for dir in "$root"/host/*/; do
    room=$(basename "$dir")
    r=$(rank "$room")
    [ "$r" -ge 0 ] || { echo "FAIL: host/$room is not a room of ORDER (add it, in its place)"; bad=1; continue; }
    while IFS= read -r hit; do
        file=${hit%%:*}
        inc=$(sed -E 's/.*#include "([^"]+)".*/\1/' <<<"${hit#*:}")
        case "$inc" in shared/* | packet/* | version.h | bench_build.h) continue ;; esac
        other=${inc%%/*}
        if [ "$other" = "$inc" ]; then
            echo "FAIL: ${file#"$root"/}: #include \"$inc\" names no room"; bad=1; continue
        fi
        o=$(rank "$other")
        if [ "$o" -lt 0 ] || [ "$o" -gt "$r" ]; then
            echo "FAIL: ${file#"$root"/}: host/$room includes $inc (room $other comes after it)"; bad=1
        fi
    done < <(grep -rHn '^#include "' "$dir")
done
for src in $(cd "$root/host" && find . -name '*.c' -o -name '*.cpp' | sed 's|^\./||'); do
    grep -qE "(^|[[:space:]])$src([[:space:]]|\)|$)" "$root/host/CMakeLists.txt" ||
        { echo "FAIL: host/$src is not listed in host/CMakeLists.txt"; bad=1; }
done
[ "$bad" -eq 0 ] && echo "PASS: room_deps" && exit 0
exit 1
