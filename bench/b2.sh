#!/usr/bin/env bash
# Benchmark B2 "dense" (../shared/bench/B2.md): the B1 column settled to rest,
# gravity tilted by 10 degrees at t = 0, 20,000 steps from zero contact history.
# Kiesel and LAMMPS one after the other on the same bed, in one script, so that
# the ratio is measured under the same machine conditions.
#
# usage: bench/b2.sh [SIZE...]        SIZE in {1k, 10k, 100k}; default: 10k 100k (1k: quick checks only)
# env:   STEPS=20000  KIESEL_THREADS="1 2"  LAMMPS_RANKS="1"  KIESEL_SKIN=auto  ROUNDS=1
#        BUILD_DIR=build/release  WORK=bench/work
#        SETTLE_RANKS: LAMMPS ranks that make a missing bed (default 1, and 2 for 100k, as in B2.md:
#        the bed repeats bit for bit only with the same rank count and LAMMPS build)
# A missing bed is made first with LAMMPS (gen_lattice.py, then bench/b2/lammps_b2_settle.in:
# about 2.5 min for 10k on 1 rank, 18 min for 100k on 2 ranks) and kept in WORK.
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${STEPS:-20000}
kiesel_threads=${KIESEL_THREADS:-"1 2"}
lammps_ranks=${LAMMPS_RANKS:-1}
skin=${KIESEL_SKIN:-auto}
rounds=${ROUNDS:-1}
build=${BUILD_DIR:-build/release}
work=${WORK:-bench/work}
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(10k 100k)

py=/usr/bin/python3
[ -x "$py" ] || py=python3
if [ ! -x "$build/bench/kiesel_b2" ]; then
  cmake --preset release >/dev/null && cmake --build "$build" --target kiesel_b2
fi
have_lammps=1
command -v lmp >/dev/null && command -v mpirun >/dev/null || {
  echo "note: LAMMPS not found (apt-get install -y lammps openmpi-bin): Kiesel only, and no bed can be made" >&2
  have_lammps=0
}
mkdir -p "$work"
load_before=$(cut -d' ' -f1-3 /proc/loadavg)

dims() {
  case $1 in
    1k) echo "10 10 10" ;; 10k) echo "40 25 10" ;; 100k) echo "100 100 10" ;;
    *) echo "unknown size $1 (1k, 10k, 100k)" >&2; exit 2 ;;
  esac
}

# peak RSS in MB and wall seconds from /usr/bin/time -v output
rss_mb() { awk -F: '/Maximum resident set size/ {printf "%.0f", $2/1024}' "$1"; }
wall_s() { awk -F': ' '/Elapsed \(wall clock\)/ {n=split($2,a,":"); s=0; for(i=1;i<=n;i++) s=s*60+a[i]; print s}' "$1"; }
mm() { awk -v v="$1" -v p="$2" 'BEGIN {printf "%." p "f", v*1e3}'; }

# The settled bed <work>/b2_<size>_bed.txt: one header line, then x y z vx vy vz wx wy wz per particle
# (SI, sorted by id), the plain-text copy of LAMMPS' dump as B2.md makes it.
make_bed() {
  local size=$1 lattice="$work/b1_$1" bed="$work/b2_$1_bed"
  [ -f "$bed.txt" ] && return 0
  if [ ! -f "$bed.dump" ]; then
    [ $have_lammps = 1 ] || { echo "no bed $bed.txt and no LAMMPS to make it" >&2; exit 2; }
    # shellcheck disable=SC2046  # dims gives three words
    [ -f "$lattice.data" ] || "$py" bench/b1/gen_lattice.py $(dims "$size") "$lattice" >/dev/null
    local ranks=${SETTLE_RANKS:-$([ "$size" = 100k ] && echo 2 || echo 1)}
    echo "making the settled bed $bed ($size, LAMMPS $ranks rank(s)) ..." >&2
    /usr/bin/time -v mpirun --allow-run-as-root -np "$ranks" lmp -in bench/b2/lammps_b2_settle.in \
      -var data "$lattice.data" -var out "$bed" -log "$bed.settle.log" >"$bed.settle.out" 2>"$bed.settle.time"
    echo "  settled in $(wall_s "$bed.settle.time") s wall: $(awk '/^Loop time of/ {print $4 " s loop, " $9 " steps"; exit}' "$bed.settle.out")" >&2
  fi
  local header
  header=$(head -1 "$lattice.txt" 2>/dev/null | sed -n 's/.*lattice \([0-9]* [0-9]* [0-9]*\) seed [0-9]* \(box .*\)$/\1 \2/p')
  [ -n "$header" ] || header="$(dims "$size") box $(sed -n '6,8p' "$bed.dump" | awk '{printf "%s%.6g", NR>1?" ":"", $2}') d 0.001 rho 2500"
  { echo "# B2 settled bed $header; x y z vx vy vz wx wy wz (SI)"; tail -n +10 "$bed.dump"; } >"$bed.txt"
}

rows=()
starts=()
for size in "${sizes[@]}"; do
  dims "$size" >/dev/null
  make_bed "$size"
  bed="$work/b2_${size}_bed"
  n=$(($(wc -l <"$bed.txt") - 1))
  for ((round = 1; round <= rounds; round++)); do
    if [ $have_lammps = 1 ]; then
      for ranks in $lammps_ranks; do
        log="$work/lammps_b2_${size}_${ranks}.log"
        /usr/bin/time -v mpirun --allow-run-as-root -np "$ranks" lmp -in bench/b2/lammps_b2_run.in \
          -var data "$bed.data" -var steps "$steps" -log none >"$log" 2>"$log.time"
        loop=$(awk '/^Loop time of/ {print $4}' "$log")
        # thermo columns: step atoms v_ncont v_Z c_ket c_erot v_xcm v_zcm c_zmax cpu
        for s in 0 "$steps"; do
          read -r _ _ ncont z ke erot xcm zcm zmax _ <<<"$(awk -v s="$s" '$1 == s && NF == 10 {print}' "$log" | tail -1)"
          phys="$ncont|$(awk -v z="$z" 'BEGIN {printf "%.3f", z}')|$(printf '%.3g' "$ke")|$(printf '%.3g' "$erot")|$(mm "$xcm" 4)|$(mm "$zcm" 4)|$(mm "$zmax" 3)"
          if [ "$s" = 0 ]; then
            [ $round = 1 ] && starts+=("$size|start, as LAMMPS reads it ($ranks rank)|—|—|—|—|—|$phys")
          else
            pss=$(awk -v n="$n" -v s="$steps" -v t="$loop" 'BEGIN {printf "%.3g", n*s/t}')
            rows+=("$size|LAMMPS|$ranks rank|$(wall_s "$log.time")|$(printf '%.2f' "$loop")|$pss|$(rss_mb "$log.time")|$phys")
            eval "lammps_pss_${size}_${ranks}_${round}=$pss"
          fi
        done
      done
    fi
    for threads in $kiesel_threads; do
      out="$work/kiesel_b2_${size}_${threads}.json"
      /usr/bin/time -v "$build/bench/kiesel_b2" "$bed.txt" "$steps" "$threads" "$skin" >"$out" 2>"$out.time"
      fields=$("$py" -c '
import json, sys
d = json.load(open(sys.argv[1]))
def phys(s):
    return "%d|%.3f|%.3g|%.3g|%.4f|%.4f|%.3f" % (d["contacts_pp" + s], d["coordination" + s], d["ke_trans" + s + "_J"],
        d["ke_rot" + s + "_J"], d["x_cm" + s + "_mm"], d["z_cm" + s + "_mm"], d["z_max" + s + "_mm"])
print("%.2f|%.3g|%.3g|%d" % (d["loop_s"], d["particle_steps_per_s"], 1e3 * d["skin_m"], d["rebuilds"]))
print(phys(""))
print(phys("_start"))' "$out")
      { IFS='|' read -r loop pss skin_m rebuilds; read -r phys; read -r phys_start; } <<<"$fields"
      rows+=("$size|Kiesel (skin $skin_m mm, $rebuilds list builds)|$threads thread|$(wall_s "$out.time")|$loop|$pss|$(rss_mb "$out.time")|$phys")
      [ $round = 1 ] && [ "$threads" = "${kiesel_threads%% *}" ] &&
        starts+=("$size|start, as Kiesel reads it (contacts: first step)|—|—|—|—|—|$phys_start")
      eval "kiesel_pss_${size}_${threads}_${round}=$pss"
    done
  done
done

header='| N | code | cores | wall s | loop s | particle-steps/s | peak RSS MB | p-p contacts | Z | KE trans J | KE rot J | x_cm mm | z_cm mm | max z mm |'
rule='|---|---|---|---|---|---|---|---|---|---|---|---|---|---|'
printf '\nB2 dense, %s steps, %s; load average before: %s, after: %s\n' "$steps" "$(date -u +%Y-%m-%dT%H:%MZ)" \
  "$load_before" "$(cut -d' ' -f1-3 /proc/loadavg)"
printf '\nStart state of the bed (B2.md: 10k 21431 contacts, Z 4.286, z_cm 3.3640 mm; 100k 218736, 4.375, 3.3256 mm)\n'
printf '%s\n%s\n' "$header" "$rule"
for r in "${starts[@]}"; do printf '| %s |\n' "${r//|/ | }"; done
printf '\nAt the end (t = %s s)\n' "$(awk -v s="$steps" 'BEGIN {print s*1e-6}')"
printf '%s\n%s\n' "$header" "$rule"
for r in "${rows[@]}"; do printf '| %s |\n' "${r//|/ | }"; done
echo
for size in "${sizes[@]}"; do
  for ((round = 1; round <= rounds; round++)); do
    for threads in $kiesel_threads; do
      k=$(eval echo "\${kiesel_pss_${size}_${threads}_${round}:-}")
      l=$(eval echo "\${lammps_pss_${size}_1_${round}:-}")
      if [ -n "$k" ] && [ -n "$l" ]; then
        awk -v k="$k" -v l="$l" -v s="$size" -v t="$threads" -v r="$round" \
          'BEGIN {printf "%s (round %d): Kiesel %s thread(s) / LAMMPS 1 rank = %.2f (particle-steps/s)\n", s, r, t, k/l}'
      fi
    done
  done
done
