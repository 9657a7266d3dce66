#!/usr/bin/env bash
# Quick start, step 2 (and what .ci/run calls): installs the missing Debian 12
# packages, checks the C++ style (scripts/format.sh --check) and the direction of
# the includes between modules (scripts/check-layers.sh), builds the Release
# preset and runs the whole test suite with `ctest --preset release` (output on
# failure, 2 jobs), then fuzzes each input reader for 15 s (scripts/fuzz.sh).
# Exits non-zero when a check, the build, any test or the fuzzing fails. Extra
# arguments go to ctest, e.g.
#   ./scripts/test.sh -L unit
set -euo pipefail

repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$repo_root"
# shellcheck source=scripts/lib/packages.sh
source scripts/lib/packages.sh

kiesel_log "repository: $repo_root"
kiesel_ensure_packages

# Style first: it takes seconds and names the files to fix (scripts/format.sh fixes them).
kiesel_log "style: scripts/format.sh --check"
scripts/format.sh --check
kiesel_log "layers: scripts/check-layers.sh"
scripts/check-layers.sh
kiesel_build release

kiesel_log "testing: ctest --preset release $*"
ctest --preset release "$@"
kiesel_log "all tests passed"

# A short fuzzing run of the input readers (scene, STL, results), 15 s each; scripts/fuzz.sh skips
# it with a message when clang's fuzzer runtime is not installed.
kiesel_log "fuzzing: scripts/fuzz.sh 15"
scripts/fuzz.sh 15
