#!/usr/bin/env bash
# Two builds of Kiesel on benchmark B1, run in turns in one script (old, new, old, new, ...),
# so that both see the same machine load: the speed ratio of a change.
#
# usage: bench/compare.sh OLD_KIESEL_B1 NEW_KIESEL_B1 [SIZE...]      SIZE in {1k, 10k, 100k, 1M}; default 10k 100k
# env:   STEPS=5000  ROUNDS=3  THREADS=1  SKIN=0.5 (a fixed skin: the same work in every run; auto
#        tunes from step times and adds noise)  DEVICE=cpu  WORK=bench/work
#        INSTRUCTIONS=1: also count each build's instructions once per size under valgrind's
#        callgrind (repeatable whatever the load; about 50 times slower: use small sizes/steps)
# Prints one row per size: particle-steps/s of every run, the medians and new/old.
set -euo pipefail
cd "$(dirname "$0")/.."
old=$1 new=$2
shift 2
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(10k 100k)
steps=${STEPS:-5000} rounds=${ROUNDS:-3} threads=${THREADS:-1} skin=${SKIN:-0.5} device=${DEVICE:-cpu}
work=${WORK:-bench/work}
py=/usr/bin/python3
[ -x "$py" ] || py=python3
mkdir -p "$work"
dims() {
  case $1 in
    1k) echo "10 10 10" ;; 10k) echo "40 25 10" ;; 100k) echo "100 100 10" ;; 1M) echo "400 250 10" ;;
    *) echo "unknown size $1 (1k, 10k, 100k, 1M)" >&2; exit 2 ;;
  esac
}
pss() { "$py" -c 'import json,sys; print(json.loads(sys.stdin.readline())["particle_steps_per_s"])'; }
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }

printf 'B1, %s steps, %s thread(s), skin %s, device %s, %s rounds, %s; load before: %s\n' "$steps" "$threads" \
  "$skin" "$device" "$rounds" "$(date -u +%Y-%m-%dT%H:%MZ)" "$(cut -d' ' -f1-3 /proc/loadavg)"
printf '| N | old particle-steps/s | new particle-steps/s | old median | new median | new/old |\n|---|---|---|---|---|---|\n'
for size in "${sizes[@]}"; do
  prefix="$work/b1_$size"
  [ -f "$prefix.txt" ] || "$py" bench/b1/gen_lattice.py $(dims "$size") "$prefix" >/dev/null
  o=() n=()
  for ((r = 0; r < rounds; r++)); do
    o+=("$("$old" "$prefix.txt" "$steps" "$threads" "$skin" "$device" | pss)")
    n+=("$("$new" "$prefix.txt" "$steps" "$threads" "$skin" "$device" | pss)")
  done
  mo=$(median "${o[@]}") mn=$(median "${n[@]}")
  printf '| %s | %s | %s | %.4g | %.4g | %.3f |\n' "$size" "${o[*]}" "${n[*]}" "$mo" "$mn" \
    "$(awk -v a="$mo" -v b="$mn" 'BEGIN {print b / a}')"
done
if [[ ${INSTRUCTIONS:-0} == 1 ]]; then
  command -v valgrind >/dev/null || { echo "INSTRUCTIONS=1 needs valgrind" >&2; exit 2; }
  ir() {  # instructions of one run (callgrind's total Ir)
    local f
    f=$(mktemp)
    valgrind --tool=callgrind --callgrind-out-file="$f" "$@" >/dev/null 2>&1
    awk '/^summary:/ {print $2}' "$f"
    rm -f "$f"
  }
  printf '\n| N | old instructions | new instructions | new/old |\n|---|---|---|---|\n'
  for size in "${sizes[@]}"; do
    prefix="$work/b1_$size"
    a=$(ir "$old" "$prefix.txt" "$steps" "$threads" "$skin" "$device")
    b=$(ir "$new" "$prefix.txt" "$steps" "$threads" "$skin" "$device")
    printf '| %s | %s | %s | %.4f |\n' "$size" "$a" "$b" "$(awk -v a="$a" -v b="$b" 'BEGIN {print b / a}')"
  done
fi
printf 'load after: %s\n' "$(cut -d' ' -f1-3 /proc/loadavg)"
