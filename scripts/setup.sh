#!/usr/bin/env bash
# Quick start, step 1: installs the missing Debian 12 packages, builds the
# Release preset and runs the default example (examples/default), then
# exports it for ParaView. Safe to run again: it only installs what is
# missing, rebuilds incrementally and overwrites out/default.h5 and
# out/default_vtk/.
set -euo pipefail

repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$repo_root"
# shellcheck source=scripts/lib/packages.sh
source scripts/lib/packages.sh

kiesel_log "repository: $repo_root"
kiesel_ensure_packages
kiesel_build release

kiesel=build/release/apps/kiesel/kiesel
scene=examples/default/scene.yaml
results=out/default.h5
vtk_dir=out/default_vtk

mkdir -p out
kiesel_log "running the default example: $kiesel run $scene -o $results"
start=$SECONDS
"$kiesel" run "$scene" -o "$results"
kiesel_log "simulation finished in $((SECONDS - start)) s"

rm -rf "$vtk_dir"
kiesel_log "exporting for ParaView: $kiesel export vtk $results $vtk_dir"
"$kiesel" export vtk "$results" "$vtk_dir"

kiesel_log "results (HDF5):   $repo_root/$results"
found_pvd=0
while IFS= read -r pvd; do
    kiesel_log "ParaView series: $repo_root/$pvd"
    found_pvd=1
done < <(find "$vtk_dir" -maxdepth 1 -name '*.pvd' -print | sort)
if ((found_pvd == 0)); then
    kiesel_log "error: no .pvd file in $vtk_dir" >&2
    exit 1
fi
kiesel_log "open the .pvd files in ParaView (File > Open); see README.md, 'Opening results in ParaView'"
kiesel_log "next: ./scripts/test.sh builds and runs the whole test suite"
