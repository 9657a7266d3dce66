"""Kiesel DEM from Python: results files, scenes and runs (docs/python.md).

    import kiesel
    scene = kiesel.Scene.load("scene.yaml")
    summary = kiesel.run(scene, output="out.h5", progress=lambda p: print(p.fraction))
    results = kiesel.Results("out.h5")
    x = results[-1].positions          # (N, 3) numpy view of the frame, no copy
"""
import os as _os

# OpenMP threads that sleep rather than spin while they wait (src/kiesel/core/omp_wait_policy.hpp:
# a spinning thread beside other work made 2-thread runs up to 30x slower). The `kiesel` program
# runs itself again with this set; a Python process cannot, but libgomp reads the variable when it
# is first loaded, which is below, with the extension, unless another module loaded it before.
# A policy the environment chose (OMP_WAIT_POLICY or GOMP_SPINCOUNT) is kept, as the CLI keeps it.
if "GOMP_SPINCOUNT" not in _os.environ:
    _os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

from ._kiesel import (  # noqa: E402
    Frame,
    ContactHistory,
    InputError,
    Material,
    Progress,
    Results,
    Run,
    RunControl,
    RunFailure,
    Scene,
    SceneMaterial,
    SetupError,
    StopRun,
    Wall,
    box_mesh,
    cylinder_mesh,
    plane_mesh,
    HAVE_ANALYSIS,
)
from ._running import RunSummary, run  # noqa: E402

if HAVE_ANALYSIS:
    from ._kiesel import Region, known_analysers, quantity_unit  # noqa: E402
    from ._analysis import Table, analyze, values_at  # noqa: E402

__all__ = [
    "ContactHistory",
    "Frame",
    "HAVE_ANALYSIS",
    "InputError",
    "Material",
    "Progress",
    "Results",
    "Run",
    "RunControl",
    "RunFailure",
    "RunSummary",
    "Scene",
    "SceneMaterial",
    "SetupError",
    "StopRun",
    "Wall",
    "box_mesh",
    "cylinder_mesh",
    "plane_mesh",
    "run",
]
if HAVE_ANALYSIS:
    __all__ += ["Region", "Table", "analyze", "known_analysers", "quantity_unit", "values_at"]
