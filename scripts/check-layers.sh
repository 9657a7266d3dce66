#!/usr/bin/env bash
# Checks that the includes between the modules of src/kiesel, apps/ and bench/ point only the
# allowed way: the dependency rule of src/kiesel/CMakeLists.txt, which the target links express.
# The target links cannot see a header-only include (every target shares the include root
# src/), so this check reads the #include lines. Exits 1 and names each file that includes a
# module its own may not depend on. scripts/test.sh (so CI) runs it.
#
# usage: scripts/check-layers.sh [--graph]     --graph: also print every arrow with its include count
set -euo pipefail
graph=${1:-}
cd "$(dirname "${BASH_SOURCE[0]}")/.."
py=/usr/bin/python3
[ -x "$py" ] || py=python3
git ls-files -- 'src/kiesel/*' 'apps/*' 'bench/*' | grep -E '\.(hpp|h|cpp|inl|cu)$' | "$py" -c '
import collections
import re, sys
# module -> modules it may include (besides itself). Keep in step with src/kiesel/CMakeLists.txt.
allowed = {
    "core": set(),
    "geometry": {"core"},
    "models": {"core"},
    "catalog": {"core", "models"},
    "integrate": {"core"},
    "contact": {"core", "models", "geometry", "integrate"},
    "nsearch": {"core", "geometry"},
    "sim": {"core", "models", "catalog", "geometry", "integrate", "contact", "nsearch"},
    "io": {"core", "catalog", "geometry"},
    "run": {"core", "sim", "io", "analysis"},  # the monitors: the analysers at every save
    "analysis": {"core", "geometry", "io", "catalog", "nsearch", "models"},
    "apps": {"core", "catalog", "io", "run", "analysis", "sim"},  # sim: the GUI draws the box of sim::box_at
    "bench": {"core", "geometry", "sim", "io"},
}
bad = []
arrows = collections.Counter()
for path in sys.stdin.read().split():
    parts = path.split("/")
    module = parts[2] if parts[0] == "src" else parts[0]
    if module not in allowed:
        bad.append(f"{path}: module {module} is not in the table of scripts/check-layers.sh")
        continue
    for n, line in enumerate(open(path, encoding="utf-8"), 1):
        m = re.match(r"\s*#\s*include\s+\"kiesel/([a-z_]+)/", line)
        if m and m.group(1) != module:
            arrows[(module, m.group(1))] += 1
        # ARCHITECTURE.md: nothing under src/ includes Qt (the GUI, apps/kiesel-gui, sits on top).
        if parts[0] == "src" and re.match(r"\s*#\s*include\s+<Q", line):
            bad.append(f"{path}:{n}: src/ may not include Qt ({line.strip()})")
        if m and m.group(1) != module and m.group(1) not in allowed[module]:
            bad.append(f"{path}:{n}: {module} may not include kiesel/{m.group(1)}/ ({line.strip()})")
if sys.argv[1:] == ["--graph"]:
    for (a, b), n in sorted(arrows.items()): print(f"{a} -> {b} ({n})")
if bad:
    print("layers: includes against the dependency rule (src/kiesel/CMakeLists.txt):", file=sys.stderr)
    for b in bad: print("  " + b, file=sys.stderr)
    sys.exit(1)
print("layers: every include between modules points the allowed way")
' $graph
