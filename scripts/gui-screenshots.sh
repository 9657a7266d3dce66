#!/usr/bin/env bash
# Makes the screenshots of docs/gui.md (docs/images/gui-*.png) from an example scene: runs
# examples/hopper to 0.4 s with the CLI, then lets kiesel-gui photograph each panel
# (`kiesel-gui --screenshot`) under Xvfb with Mesa's software OpenGL, as the GUI test runs.
#
# usage: scripts/gui-screenshots.sh [BUILD_DIR]     (default build/release)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${1:-build/release}
kiesel=$build/apps/kiesel/kiesel
gui=$build/apps/kiesel-gui/kiesel-gui
for p in "$kiesel" "$gui"; do
    [ -x "$p" ] || { echo "gui-screenshots: $p not built (cmake --build --preset release)" >&2; exit 1; }
done
command -v xvfb-run >/dev/null || { echo "gui-screenshots: xvfb-run missing (apt-get install xvfb xauth)" >&2; exit 1; }
out=out/gui-screenshots
mkdir -p "$out" docs/images
if [ ! -f "$out/hopper.h5" ]; then
    "$kiesel" run examples/hopper/scene.yaml -o "$out/hopper.h5" --until 0.4 --quiet
fi
shot() {
    LIBGL_ALWAYS_SOFTWARE=1 QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1280x1024x24" \
        "$gui" --size 1200x720 "$@"
}
# The View panel: coloured by speed at 0.4 s, seen from +y with the near half (y beyond the
# funnel's axis) cut away.
shot --screenshot docs/images/gui-view.png --panel view --color speed --slider 1000 --view back --cut y:0.5 \
    "$out/hopper.h5"
# The Results panel: the `kiesel info` summary, half way through the file, coloured by height.
shot --screenshot docs/images/gui-results.png --panel results --color "position z" --slider 500 --view iso \
    "$out/hopper.h5"
# The Analysis panel: the particles' mean and largest speed over time.
printf 'analyses:\n  - {target: particles, quantity: velocity, statistics: [mean, max]}\n' >"$out/speed.yaml"
shot --screenshot docs/images/gui-analysis.png --panel analysis --analysis "$out/speed.yaml" --slider 1000 \
    --color speed --view back --cut y:0.5 "$out/hopper.h5"
# The Simulator panel: the scene running for a while (the view follows it), then stopped.
shot --screenshot docs/images/gui-simulator.png --panel simulator --run-for 8 --output "$out/live.h5" \
    examples/hopper/scene.yaml
# The Scene panel: examples/complete in the editor, its particle-particle model selected (the
# catalogue's parameter table).
shot --size 1200x900 --screenshot docs/images/gui-scene.png --panel scene --select models.particle_particle \
    examples/complete/scene.yaml
echo "gui-screenshots: wrote docs/images/gui-view.png, gui-results.png, gui-analysis.png, gui-simulator.png, gui-scene.png"
