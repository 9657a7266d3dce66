#!/usr/bin/env bash
# Builds the libFuzzer targets (CMake preset `fuzz`: clang, ASan + UBSan) and runs each for a
# time budget, starting from the seed corpus in fuzz/corpus/<target>/ and a work corpus kept in
# build/fuzz/corpus/<target>/ (so later runs go on where earlier ones stopped).
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]        SECONDS per target (default 30); TARGET: scene stl results
#   scripts/fuzz.sh --runs N [TARGET...]         N executions per target instead of a time budget
#
# Exits 0 when no target found a crash, leak, timeout, out-of-memory or undefined behaviour in
# our code; 1 otherwise (the input is kept under build/fuzz/artifacts/<target>/ and named in the
# output); 0 with a message, doing nothing, when clang or its fuzzer runtime (Debian:
# libclang-rt-14-dev) is missing.
#
# Known HDF5 bugs: HDF5 1.10.8 itself crashes or hangs on some damaged files (an out-of-bounds
# memcpy in H5HG_read, an endless loop loading a global heap; fuzz/hdf5_issues/README.md). A crash
# or timeout whose stack starts inside libhdf5 (on memory libhdf5 allocated) is not ours: it is
# reported as a warning, its input kept under build/fuzz/artifacts/<target>/hdf5/, and the target
# restarts for the rest of its budget. Leaks inside libhdf5 are suppressed (fuzz/lsan.supp).
set -euo pipefail

repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$repo_root"

log() { printf '[kiesel fuzz] %s\n' "$*"; }

mode=time
budget=30
if [[ "${1:-}" == "--runs" ]]; then
    mode=runs
    budget=${2:?--runs needs a number}
    shift 2
elif [[ "${1:-}" =~ ^[0-9]+$ ]]; then
    budget=$1
    shift
fi
targets=("$@")
((${#targets[@]} > 0)) || targets=(scene stl results)

# clang and its libFuzzer runtime: try to link a trivial fuzz target.
probe_dir=$(mktemp -d)
trap 'rm -rf "$probe_dir"' EXIT
if ! command -v clang++ >/dev/null 2>&1; then
    log "skipping fuzzing: clang++ not found (Debian: apt-get install clang libclang-rt-14-dev)"
    exit 0
fi
printf '#include <cstddef>\n#include <cstdint>\nextern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n' \
    > "$probe_dir/probe.cpp"
if ! clang++ -fsanitize=fuzzer,address,undefined "$probe_dir/probe.cpp" -o "$probe_dir/probe" \
    > "$probe_dir/probe.log" 2>&1; then
    log "skipping fuzzing: clang++ cannot link -fsanitize=fuzzer,address,undefined (Debian: libclang-rt-14-dev)"
    sed 's/^/  /' "$probe_dir/probe.log" | head -5
    exit 0
fi

log "configuring: cmake --preset fuzz"
cmake --preset fuzz > "$probe_dir/configure.log" 2>&1 || { cat "$probe_dir/configure.log"; exit 1; }
log "building: cmake --build --preset fuzz"
cmake --build --preset fuzz

export LSAN_OPTIONS="suppressions=$repo_root/fuzz/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
# Speed (fuzz/README.md, "Speed"): ASan keeps 8 MiB of freed memory in quarantine instead of 256 MiB,
# so allocations reuse warm pages instead of faulting in fresh ones (2x for the results and scene
# targets; a use after free is still caught unless 8 MiB were freed in between).
export ASAN_OPTIONS="quarantine_size_mb=8${ASAN_OPTIONS:+:$ASAN_OPTIONS}"

# libFuzzer flags of one target. results: leaks are checked when the process ends instead of after
# each input that allocated more than it freed, which with HDF5's free lists is most inputs and
# costs a rerun and a scan of the whole heap each (a third of the time). A leak still fails the run
# (LeakSanitizer reports it at exit), without naming the input: reproduce by running the work corpus.
target_flags() {
    case $1 in
        results) echo "-detect_leaks=0" ;;
    esac
}

# Prints "hdf5" when the report in log $1 is a crash inside libhdf5 on memory libhdf5 allocated, a
# signal raised inside libhdf5, a timeout (hang) inside libhdf5, or a malloc beyond libFuzzer's
# limit called by libhdf5; else "ours".
classify() {
    awk '
        function frame_is_runtime(line) {
            return line ~ /__interceptor_|__asan|__sanitizer|__lsan|__ubsan|fuzzer::|in malloc|in calloc|in realloc|in free|in operator new|in operator delete|libc\.so|ld-linux/
        }
        /ERROR: AddressSanitizer|ERROR: LeakSanitizer|runtime error:|ERROR: libFuzzer/ { in_report = 1 }
        # Leaks (libhdf5 ones are suppressed), undefined behaviour (libhdf5 is not instrumented) and
        # exceeding the RSS limit are ours; a crash, a timeout (a hang) or a single huge malloc is
        # classified by its stack.
        /ERROR: LeakSanitizer|runtime error:|ERROR: libFuzzer: out-of-memory \(used/ { ours = 1 }
        in_report && /^ *#[0-9]+ / {
            if (!frame_is_runtime($0)) {
                if (!stack_done) { first = $0; stack_done = 1 }
                if (in_alloc && !alloc_done) { alloc_first = $0; alloc_done = 1 }
            }
        }
        /allocated by thread|freed by thread|previously allocated by thread/ { in_alloc = 1 }
        END {
            hdf5 = (first ~ /libhdf5/) && (!in_alloc || alloc_first ~ /libhdf5/)
            print (hdf5 && !ours) ? "hdf5" : "ours"
        }' "$1"
}

failed=0
for name in "${targets[@]}"; do
    binary=build/fuzz/fuzz/${name}_fuzzer
    seeds=fuzz/corpus/$name
    [[ -x "$binary" && -d "$seeds" ]] || { log "error: unknown target '$name' (scene, stl, results)"; exit 1; }
    work=build/fuzz/corpus/$name
    artifacts=build/fuzz/artifacts/$name
    mkdir -p "$work" "$artifacts/hdf5"
    executed=0
    hdf5_crashes=0
    start=$(date +%s)
    left=$budget
    status=ok
    while ((left > 0)); do
        run_log=$artifacts/last_run.log
        limit=(-max_total_time="$left")
        wall_limit=$((left + 300))
        if [[ $mode == runs ]]; then
            limit=(-runs="$left")
            wall_limit=86400
        fi
        set +e
        # timeout: a hang outside libFuzzer's own -timeout (e.g. at exit) must not stall CI.
        # shellcheck disable=SC2046  # target_flags prints whole flags, none with spaces
        timeout --signal=KILL "$wall_limit" \
            "$binary" "${limit[@]}" -timeout=10 -print_final_stats=1 $(target_flags "$name") \
            -artifact_prefix="$artifacts/" "$work" "$seeds" > "$run_log" 2>&1
        rc=$?
        set -e
        n=$(awk '/stat::number_of_executed_units:/ { n = $2 } END { print n + 0 }' "$run_log")
        executed=$((executed + n))
        if ((rc == 0)); then
            break
        fi
        artifact=$(sed -n 's/.*Test unit written to \(.*\)$/\1/p' "$run_log" | tail -1)
        if [[ -n "$artifact" && "$(classify "$run_log")" == hdf5 ]]; then
            hdf5_crashes=$((hdf5_crashes + 1))
            # Out of the work corpus too, should it be there (a crash while replaying the corpus).
            rm -f "$work/${artifact##*-}"
            if ((n == 0)); then
                stalls=$((${stalls:-0} + 1))
                ((stalls < 5)) || { status=failed; log "error: $name: restarts make no progress"; break; }
            fi
            mv -f "$artifact" "$artifacts/hdf5/"
            cp "$run_log" "$artifacts/hdf5/$(basename "$artifact").log"
            log "warning: $name: HDF5-internal crash (not our code), input kept as $artifacts/hdf5/$(basename "$artifact"):"
            grep -m1 -E 'ERROR: AddressSanitizer|deadly signal' "$run_log" | sed 's/^/  /' || true
            grep -m3 -E '^ *#[0-9]+ .*libhdf5' "$run_log" | sed 's/^/  /' || true
        else
            status=failed
            log "error: $name: the fuzzer found a problem (exit $rc); input: ${artifact:-none}; log: $run_log"
            grep -E -A12 'ERROR: |runtime error:|deadly signal' "$run_log" | head -40 | sed 's/^/  /' || true
            break
        fi
        if [[ $mode == runs ]]; then
            left=$((budget - executed))
        else
            left=$((budget - ($(date +%s) - start)))
        fi
    done
    seconds=$(($(date +%s) - start))
    log "$name: $executed executions in $seconds s, $status (HDF5-internal crashes: $hdf5_crashes)"
    [[ $status == ok ]] || failed=1
done
exit $failed
