#!/usr/bin/env bash
# Threads on a shared machine (issue 16): `kiesel run` with 1 and 2 threads, in turns in one
# script, (a) on the machine as it is and (b) beside one busy process (a shell loop that never
# sleeps, as another user's job would be), and (c) the OpenMP wait policy on the machine as it is:
# kiesel's default (OMP_WAIT_POLICY=PASSIVE, core/omp_wait_policy.hpp) against ACTIVE (libgomp's
# spinning), both with 2 threads.
#
# usage: bench/threads.sh [SCENE [UNTIL]]   default examples/hopper/scene.yaml to 0.2 s
# env:   KIESEL=build/release/apps/kiesel/kiesel  ROUNDS=2  OUT=/tmp (where the results go)
# Prints one line per run (wall and user seconds) and the medians per case. Run it on an
# otherwise idle machine: (a) and (c) are meaningless beside other work.
set -euo pipefail
cd "$(dirname "$0")/.."
kiesel=${KIESEL:-build/release/apps/kiesel/kiesel}
scene=${1:-examples/hopper/scene.yaml}
until=${2:-0.2}
rounds=${ROUNDS:-2}
out=${OUT:-/tmp}
[ -x "$kiesel" ] || { echo "no $kiesel: build it first (cmake --build --preset release)" >&2; exit 2; }
declare -A wall
run() {  # case-name threads [env...]
  local name=$1 t=$2
  shift 2
  local f
  f=$(mktemp)
  env "$@" /usr/bin/time -f "%e %U" "$kiesel" run "$scene" -o "$out/kiesel_threads_$t.h5" --until "$until" -t "$t" -q \
    >/dev/null 2>"$f"
  read -r w u < <(tail -1 "$f")
  rm -f "$f"
  printf '%-28s -t %s  wall %6.2f s  user %6.2f s\n' "$name" "$t" "$w" "$u"
  wall[$name]="${wall[$name]:-} $w"
}
median() { printf '%s\n' $1 | sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }

echo "scene $scene to $until s; $(nproc) cores; load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
for ((r = 1; r <= rounds; r++)); do
  run "idle, 1 thread" 1
  run "idle, 2 threads" 2
  run "idle, 2 threads, ACTIVE" 2 OMP_WAIT_POLICY=ACTIVE
done
(while :; do :; done) &
busy=$!
trap 'kill $busy 2>/dev/null' EXIT
sleep 1
for ((r = 1; r <= rounds; r++)); do
  run "busy beside, 1 thread" 1
  run "busy beside, 2 threads" 2
done
kill $busy
trap - EXIT
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "| case | median wall s |"
echo "|---|---|"
for name in "idle, 1 thread" "idle, 2 threads" "idle, 2 threads, ACTIVE" "busy beside, 1 thread" "busy beside, 2 threads"; do
  echo "| $name | $(median "${wall[$name]}") |"
done
