#!/usr/bin/env bash
# Regenerates the results fuzzer's seed corpus (fuzz/corpus/results/*.h5) with the current writer:
# `kiesel run` (1 thread) on the scenes in fuzz/seed_scenes/, one of them killed with SIGKILL so that
# its file is never closed, and files with every optional dataset and with bonds written by tests
# (ResultsOptionalTest.FuzzSeed, ResultsBondsTest.FuzzSeed: kiesel run saves no aux values yet, and
# the bond seed sets every bond field). Run it after a change of the results
# format, then commit the files.
#
#   scripts/make_results_seeds.sh [BUILD_DIR]     (default build/release; needs kiesel and kiesel_tests)
set -euo pipefail

repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$repo_root"
build=${1:-build/release}
kiesel=$build/apps/kiesel/kiesel
tests=$build/tests/kiesel_tests
[[ -x $kiesel && -x $tests ]] || { echo "no $kiesel or $tests: build first (cmake --build --preset release)" >&2; exit 1; }

out=fuzz/corpus/results
mkdir -p "$out"
rm -f "$out"/*.h5
for scene in fuzz/seed_scenes/*.yaml; do
    name=$(basename "$scene" .yaml)
    if [[ $name == killed_* ]]; then
        # Killed mid-run: SWMR flag still set, a few frames written.
        "$kiesel" run "$scene" -o "$out/$name.h5" -t 1 -q 2>/dev/null &
        pid=$!
        sleep 0.3
        kill -KILL "$pid" || { echo "$scene: kiesel run ended before it was killed" >&2; exit 1; }
        wait "$pid" 2>/dev/null || true
        [[ -f $out/$name.h5 ]] || { echo "$scene: no results file after 0.3 s" >&2; exit 1; }
    else
        "$kiesel" run "$scene" -o "$out/$name.h5" -t 1 -q 2>/dev/null
    fi
done
KIESEL_WRITE_FUZZ_SEED="$repo_root/$out/optional_data.h5" "$tests" --gtest_filter=ResultsOptionalTest.FuzzSeed >/dev/null
KIESEL_WRITE_FUZZ_SEED="$repo_root/$out/bonds.h5" "$tests" --gtest_filter=ResultsBondsTest.FuzzSeed >/dev/null
ls -l "$out"
