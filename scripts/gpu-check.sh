#!/usr/bin/env bash
# GPU check (issue 3): on a machine with an NVIDIA GPU, builds Kiesel with
# CUDA, runs the CUDA test suite, runs benchmark B1 on the GPU at 1M and 10M
# particles and on the CPU (and device-on-host) at 100k, and prints one
# table: particle-steps/s, GPU memory per particle, share of the main
# phases; B1 at 1M twice, with the step kernels' own launch and through
# thrust::for_each (KIESEL_CUDA_LAUNCH). Meant to finish within 8 minutes on one H100.
#
# usage: scripts/gpu-check.sh            env: STEPS (20000), ARCH (90), BUILD (build/gpu), JOBS (nproc)
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${STEPS:-20000}
arch=${ARCH:-90}
build=${BUILD:-build/gpu}
jobs=${JOBS:-$(nproc)}
start=$(date +%s)
say() { printf '[gpu-check %4ds] %s\n' $(($(date +%s) - start)) "$*"; }

command -v nvidia-smi >/dev/null && nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader || true
gen=Ninja
command -v ninja >/dev/null || gen="Unix Makefiles"
say "configure + build (CUDA arch sm_$arch, $jobs jobs)"
cmake -S . -B "$build" -G "$gen" -DCMAKE_BUILD_TYPE=Release -DKIESEL_CUDA=ON \
  -DCMAKE_CUDA_ARCHITECTURES="$arch" -DCMAKE_CUDA_COMPILER=${CUDACXX:-/usr/local/cuda/bin/nvcc} >"$build.configure.log" 2>&1 ||
  { tail -30 "$build.configure.log"; exit 1; }
cmake --build "$build" -j "$jobs" --target kiesel_b1 kiesel_validation >"$build.build.log" 2>&1 ||
  { tail -40 "$build.build.log"; exit 1; }

say "CUDA validation suite"
set +e
KIESEL_TEST_BACKEND=cuda timeout 240 "$build/tests/kiesel_validation" --gtest_brief=1 >"$build.cuda-tests.log" 2>&1
tests_rc=$?
set -e
tail -3 "$build.cuda-tests.log"

b1() {  # LATTICE THREADS DEVICE -> json line; env PROFILE=1 times the phases, LAUNCH picks the step kernels' launch
  env ${PROFILE:+KIESEL_PROFILE=1} KIESEL_CUDA_LAUNCH=${LAUNCH:-own} timeout 300 \
    "$build/bench/kiesel_b1" "$1" "$steps" "$2" auto "$3" 2>/dev/null | tail -1
}
# 1M twice, phases timed (a synchronisation after each, about 1 s in 20,000 steps): the step
# kernels with their own launch (the default) and through thrust::for_each.
say "B1 GPU 1M, own launch";      g1=$(PROFILE=1 b1 400x250x10 1 gpu)
say "B1 GPU 1M, thrust::for_each"; g1t=$(PROFILE=1 LAUNCH=thrust b1 400x250x10 1 gpu)
say "B1 GPU 10M";   g10=$(b1 1000x1000x10 1 gpu)
say "B1 CPU 100k";  c100=$(b1 100x100x10 0 cpu)
say "B1 device-on-host 100k"; d100=$(b1 100x100x10 0 device-host)

py=/usr/bin/python3; [ -x "$py" ] || py=python3
"$py" - "$g1" "$g1t" "$g10" "$c100" "$d100" <<'PY'
import json, sys
rows = [json.loads(a) for a in sys.argv[1:] if a.strip().startswith("{")]
# GPU B/particle: cudaMemGetInfo after the run minus before (CUDA only);
# engine B/particle: the engine's own count, at the end / at its peak (any device engine).
print("\n| device | launch | N | threads | loop s | particle-steps/s | GPU B/particle | engine B/particle end / peak | skin m | contacts pp | KE trans J | z_cm mm |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
for r in rows:
    print("| %s | %s | %d | %d | %.2f | %.3g | %s | %s | %.3g | %d | %.4g | %.4f |" % (
        r["device"], r.get("launch", "-") if r["device"] == "cuda" else "-", r["particles"], r["threads"],
        r["loop_s"], r["particle_steps_per_s"],
        "%.0f" % r["gpu_bytes_per_particle"] if r["device"] == "cuda" else "-",
        "%.0f / %.0f" % (r["device_bytes_per_particle"], r["device_peak_bytes_per_particle"]) if r["device"] != "cpu" else "-",
        r["skin_m"], r["contacts_pp"], r["ke_trans_J"], r["z_cm_mm"]))
for r in rows:
    phases = {k[6:-2]: v for k, v in r.items() if k.startswith("phase ")}
    total = sum(phases.values())
    if total > 0:
        print("\nphases, %s %s %d: " % (r["device"], r.get("launch", ""), r["particles"]) +
              ", ".join("%s %.3f s (%.0f %%)" % (k, v, 100 * v / total) for k, v in phases.items()))
gpu1 = {r.get("launch"): r for r in rows if r["device"] == "cuda" and r["particles"] < 5000000}
if "own" in gpu1 and "thrust" in gpu1:
    print("\nown launch / thrust::for_each at 1M: %.3f" % (gpu1["own"]["particle_steps_per_s"] /
                                                         gpu1["thrust"]["particle_steps_per_s"]))
for r in rows:
    if r["device"] == "cuda" and r["particles"] >= 5000000:
        print("\ntarget at 10M: %.3g particle-steps/s (>= 1.5e9: %s), %.0f GPU B/particle and %.0f engine peak (<= 600: %s)" % (
            r["particle_steps_per_s"], "yes" if r["particle_steps_per_s"] >= 1.5e9 else "NO",
            r["gpu_bytes_per_particle"], r["device_peak_bytes_per_particle"],
            "yes" if max(r["gpu_bytes_per_particle"], r["device_peak_bytes_per_particle"]) <= 600 else "NO"))
cpu = [r for r in rows if r["device"] == "cpu"]
dev = [r for r in rows if r["device"] == "device-host"]
if cpu and dev:
    print("\ndevice-on-host / CPU engine at 100k: %.2f" % (dev[0]["particle_steps_per_s"] / cpu[0]["particle_steps_per_s"]))
PY
say "done (CUDA tests exit code $tests_rc)"
exit $tests_rc
