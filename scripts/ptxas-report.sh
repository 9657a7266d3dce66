#!/usr/bin/env bash
# Registers, stack and spills of the device engine's kernels, as ptxas reports
# them when it compiles src/kiesel/sim/device/device_engine_cuda.cu. Needs
# nvcc, not a GPU: the register pressure of the pair and integration functors
# can be watched on any machine with the toolkit (about 4 minutes on 2 cores).
#
# usage: scripts/ptxas-report.sh            env: ARCH (90), NVCC (/usr/local/cuda/bin/nvcc)
set -euo pipefail
cd "$(dirname "$0")/.."
arch=${ARCH:-90}
nvcc=${NVCC:-/usr/local/cuda/bin/nvcc}
[ -x "$nvcc" ] || { echo "ptxas-report: no nvcc at $nvcc (set NVCC)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The flags of src/kiesel/sim/CMakeLists.txt for this file, for one architecture.
"$nvcc" -DKIESEL_HAVE_CUDA -DKIESEL_HAVE_THRUST -Isrc -O3 -DNDEBUG -std=c++20 --expt-relaxed-constexpr \
  -Xcudafe=--diag_suppress=esa_on_defaulted_function_ignored "--generate-code=arch=compute_$arch,code=[sm_$arch]" \
  -Xptxas -v -x cu -c src/kiesel/sim/device/device_engine_cuda.cu -o "$work/engine.o" >"$work/ptxas.log" 2>&1 ||
  { tail -30 "$work/ptxas.log"; exit 1; }

py=/usr/bin/python3; [ -x "$py" ] || py=python3
"$py" - "$work/ptxas.log" "$arch" <<'PY'
import re, sys
log, arch = sys.argv[1], sys.argv[2]
# Kernels of the engine (its functors), not CUB's own sort/scan/reduce kernels.
names = ["PairPass", "GatherIntegrate", "CountPairs", "FillPairs", "IncomingKey", "CountWallSlots",
         "FillWallSlots", "CountTriangleCells", "FillTriangleCells", "CarryOver", "BlockWallReactions",
         "CellOf", "MortonOf", "BoundsOf", "TotalOf"]
rows, cur, stack = {}, None, None
for line in open(log):
    m = re.search(r"Compiling entry function '([^']+)'", line)
    if m:
        cur = next((n for n in names if n in m.group(1)), None)
        if cur and "SoleContactLaw" in m.group(1):
            cur += " (Hertz-Mindlin only)"
        if cur and "each_particle" in m.group(1):
            cur += " [own launch]"  # the default; KIESEL_CUDA_LAUNCH=thrust runs the other
        continue
    m = re.search(r"(\d+) bytes stack frame, (\d+) bytes spill stores, (\d+) bytes spill loads", line)
    if m and cur:
        stack = tuple(int(x) for x in m.groups())
        continue
    m = re.search(r"Used (\d+) registers", line)
    if m and cur and stack is not None:
        key = (cur, int(m.group(1))) + stack
        rows[key] = rows.get(key, 0) + 1
        cur, stack = None, None
print("| kernel (sm_%s) | registers | stack B | spill stores B | spill loads B | instances |" % arch)
print("|---|---|---|---|---|---|")
for (name, regs, st, ss, sl), count in sorted(rows.items(), key=lambda kv: (names.index(kv[0][0].split(" ")[0]), kv[0][0], -kv[0][1])):
    print("| %s | %d | %d | %d | %d | %d |" % (name, regs, st, ss, sl, count))
PY
