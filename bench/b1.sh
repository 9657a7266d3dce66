#!/usr/bin/env bash
# Benchmark B1 "settle" (bench/b1/README.md, after ../shared/bench/B1.md):
# Kiesel and LAMMPS one after the other on the same particle file, in one
# script, so that the ratio is measured under the same machine conditions.
#
# usage: bench/b1.sh [SIZE...]        SIZE in {1k, 10k, 100k, 1M}; default: 10k 100k
# env:   STEPS=20000  KIESEL_THREADS="1 2"  LAMMPS_RANKS="1"  KIESEL_SKIN=auto
#        BUILD_DIR=build/release  WORK=bench/work
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
steps=${STEPS:-20000}
kiesel_threads=${KIESEL_THREADS:-"1 2"}
lammps_ranks=${LAMMPS_RANKS:-1}
skin=${KIESEL_SKIN:-auto}
build=${BUILD_DIR:-build/release}
work=${WORK:-bench/work}
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(10k 100k)

py=/usr/bin/python3
[ -x "$py" ] || py=python3
if [ ! -x "$build/bench/kiesel_b1" ]; then
  cmake --preset release >/dev/null && cmake --build "$build" --target kiesel_b1
fi
have_lammps=1
command -v lmp >/dev/null && command -v mpirun >/dev/null || {
  echo "note: LAMMPS not found (apt-get install -y lammps openmpi-bin): Kiesel only" >&2
  have_lammps=0
}
mkdir -p "$work"

dims() {
  case $1 in
    1k) echo "10 10 10" ;; 10k) echo "40 25 10" ;; 100k) echo "100 100 10" ;; 1M) echo "400 250 10" ;;
    *) echo "unknown size $1 (1k, 10k, 100k, 1M)" >&2; exit 2 ;;
  esac
}

# peak RSS in MB from /usr/bin/time -v output
rss_mb() { awk -F: '/Maximum resident set size/ {printf "%.0f", $2/1024}' "$1"; }

rows=()
for size in "${sizes[@]}"; do
  prefix="$work/b1_$size"
  [ -f "$prefix.txt" ] || "$py" bench/b1/gen_lattice.py $(dims "$size") "$prefix" >/dev/null
  n=$(($(wc -l <"$prefix.txt") - 1))

  if [ $have_lammps = 1 ]; then
    for ranks in $lammps_ranks; do
      log="$work/lammps_${size}_${ranks}.log"
      /usr/bin/time -v mpirun --allow-run-as-root -np "$ranks" lmp -in bench/b1/lammps_b1.in \
        -var data "$prefix.data" -var steps "$steps" -log none >"$log" 2>"$log.time"
      loop=$(awk '/^Loop time of/ {print $4}' "$log")
      wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {n=split($2,a,":"); s=0; for(i=1;i<=n;i++) s=s*60+a[i]; print s}' "$log.time")
      last=$(awk -v s="$steps" '$1 == s && NF >= 9 {print}' "$log" | tail -1)
      read -r _ _ ncont _ ke erot zcm zmax _ <<<"$last"
      pss=$(awk -v n="$n" -v s="$steps" -v t="$loop" 'BEGIN {printf "%.3g", n*s/t}')
      rows+=("$size|LAMMPS|$ranks rank|$wall|$loop|$pss|$(rss_mb "$log.time")|$ncont|$ke|$erot|$(awk -v z="$zcm" 'BEGIN{printf "%.4f", z*1e3}')")
      eval "lammps_pss_${size}_${ranks}=$pss"
    done
  fi
  for threads in $kiesel_threads; do
    out="$work/kiesel_${size}_${threads}.json"
    /usr/bin/time -v "$build/bench/kiesel_b1" "$prefix.txt" "$steps" "$threads" "$skin" >"$out" 2>"$out.time"
    wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {n=split($2,a,":"); s=0; for(i=1;i<=n;i++) s=s*60+a[i]; print s}' "$out.time")
    row=$("$py" -c 'import json,sys; d=json.load(open(sys.argv[1])); print("%.2f|%.3g|%d|%.4g|%.4g|%.4f|%.3g" % (d["loop_s"], d["particle_steps_per_s"], d["contacts_pp"], d["ke_trans_J"], d["ke_rot_J"], d["z_cm_mm"], d["skin_m"]))' "$out")
    IFS='|' read -r loop pss ncont ke erot zcm skin_m <<<"$row"
    rows+=("$size|Kiesel|$threads thread|$wall|$loop|$pss|$(rss_mb "$out.time")|$ncont|$ke|$erot|$zcm (skin $skin_m m)")
    eval "kiesel_pss_${size}_${threads}=$pss"
  done
done

printf '\nB1 settle, %s steps, %s\n' "$steps" "$(date -u +%Y-%m-%dT%H:%MZ)"
printf '| N | code | cores | wall s | loop s | particle-steps/s | peak RSS MB | p-p contacts | KE trans J | KE rot J | z_cm mm |\n'
printf '|---|---|---|---|---|---|---|---|---|---|---|\n'
for r in "${rows[@]}"; do printf '| %s |\n' "${r//|/ | }"; done
echo
for size in "${sizes[@]}"; do
  for threads in $kiesel_threads; do
    k=$(eval echo "\${kiesel_pss_${size}_${threads}:-}")
    l=$(eval echo "\${lammps_pss_${size}_1:-}")
    if [ -n "$k" ] && [ -n "$l" ]; then
      awk -v k="$k" -v l="$l" -v s="$size" -v t="$threads" \
        'BEGIN {printf "%s: Kiesel %s thread(s) / LAMMPS 1 rank = %.2f\n", s, t, k/l}'
    fi
  done
  k1=$(eval echo "\${kiesel_pss_${size}_1:-}"); k2=$(eval echo "\${kiesel_pss_${size}_2:-}")
  if [ -n "$k1" ] && [ -n "$k2" ]; then
    awk -v a="$k1" -v b="$k2" -v s="$size" \
      'BEGIN {printf "%s: Kiesel 2-thread speed-up = %.2f\n", s, b/a}'
  fi
done
