#!/usr/bin/env bash
# Whether two builds of `kiesel` give the same results, bit for bit: runs the examples (default,
# settling_box, hopper, heated_bed; short --until) with each binary on the cpu and device-host
# engines and compares every dataset of /frames, /history and /walls of the results files. The
# one dataset left out is frames/history_skin_factor: the skin tuner sets it from step timings,
# so it differs between two runs of one binary (results do not depend on the skin).
# For refactorings that must not change a bit. Exits 0 when all are equal, 1 otherwise.
#
# usage: scripts/same-results.sh OLD_KIESEL NEW_KIESEL        env: WORK (a new temporary folder)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
[ $# -eq 2 ] || { echo "usage: scripts/same-results.sh OLD_KIESEL NEW_KIESEL" >&2; exit 2; }
old=$(readlink -f "$1") new=$(readlink -f "$2")
work=${WORK:-$(mktemp -d)}
py=/usr/bin/python3
[ -x "$py" ] || py=python3
cases=("default 0.05" "settling_box 0.03" "hopper 0.05" "heated_bed 0.02")
status=0
for which in old new; do
  bin=${!which}
  mkdir -p "$work/$which"
  for c in "${cases[@]}"; do
    read -r name until <<<"$c"
    for engine in cpu device-host; do
      "$bin" run "examples/$name/scene.yaml" -o "$work/$which/${name}_$engine.h5" --until "$until" -t 1 \
        --device "$engine" -q >"$work/$which/${name}_$engine.log" 2>&1 ||
        { echo "$which: $name on $engine failed (log: $work/$which/${name}_$engine.log)"; status=1; }
    done
  done
done
"$py" - "$work" <<'PY' || status=1
import glob, hashlib, os, sys
import h5py
work = sys.argv[1]
def digest(path):
    h = hashlib.sha256()
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and name != "frames/history_skin_factor" and \
                    name.split("/")[0] in ("frames", "history", "walls"):
                h.update(name.encode()); h.update(obj[()].tobytes())
        f.visititems(visit)
        return h.hexdigest()[:16], f["frames/time"].shape[0]
bad = 0
for old in sorted(glob.glob(os.path.join(work, "old", "*.h5"))):
    new = os.path.join(work, "new", os.path.basename(old))
    a, n = digest(old)
    b, _ = digest(new) if os.path.exists(new) else ("missing", 0)
    same = a == b
    bad += not same
    print(f"{os.path.basename(old):28s} {n:3d} frames  {'same' if same else 'DIFFERENT'}  {a} {b}")
sys.exit(1 if bad else 0)
PY
if [ $status -eq 0 ]; then echo "same-results: every result is bitwise equal"; rm -rf "$work"; else echo "same-results: differences; files in $work"; fi
exit $status
