#!/usr/bin/env bash
# Analysis speed (issue 17, docs/analysis.md "Speed"): `kiesel analyze` on a results file of
# 1 M particles and 100 frames (made once by kiesel_analysis_file: a jittered, overlapping simple
# cubic lattice), for the velocity distribution and the coordination number, each alone and both
# from one spec file; one thread (the analysers are serial). Prints CPU (user + sys) and wall
# seconds, peak memory and the load average before each run.
#
#   bench/analysis.sh            env: BUILD (build/release), FILE (BUILD/analysis_bench.h5),
#                                     SIDE (100: SIDE^3 particles), FRAMES (100)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD:-build/release}
file=${FILE:-$build/analysis_bench.h5}
side=${SIDE:-100}
frames=${FRAMES:-100}
file=$(realpath -m "$file")
kiesel=$(realpath "$build/apps/kiesel/kiesel")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
if [[ ! -f "$file" ]]; then
    echo "writing $file ($side^3 particles, $frames frames)"
    /usr/bin/time -f "  written in %e s" "$build/bench/kiesel_analysis_file" "$file" "$side" "$frames"
fi
echo "file: $file, $(du -h "$file" | cut -f1)"
cat > "$out/both.yaml" <<'YAML'
analyses:
  - {name: speed, target: particles, quantity: velocity, component: magnitude, statistics: distribution,
     bins: {count: 20, range: [0, 5]}}
  - {name: coordination, target: particles, quantity: coordination, statistics: [mean, min, max]}
YAML
run() {  # NAME ARGS...
    local name=$1
    shift
    local load
    load=$(cut -d' ' -f1 /proc/loadavg)
    /usr/bin/time -f "%U %S %e %M" -o "$out/time" env OMP_NUM_THREADS=1 "$kiesel" analyze "$file" "$@" \
        > "$out/last.out" 2>&1 || { cat "$out/last.out"; exit 1; }
    read -r user sys wall rss < "$out/time"
    printf '| %-40s | %6.1f | %6.1f | %6.0f | %s |\n' "$name" "$(echo "$user + $sys" | bc)" "$wall" \
        "$((rss / 1024))" "$load"
}
echo "| analysis | CPU s | wall s | peak MB | load before |"
echo "|---|---|---|---|---|"
run "velocity distribution (20 bins, 0-5 m/s)" particles velocity --stat distribution --bins 20 --range 0,5
run "coordination (mean, min, max)" particles coordination --stat mean,min,max
(cd "$out" && run "both, one spec file" "$out/both.yaml")
