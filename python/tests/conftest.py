"""Fixtures of the kiesel module's tests: the test scenes, the `kiesel` program of the same build,
and one run of the box scene that the reading tests share (a run costs more than all the reading)."""
import os
import pathlib

import pytest

import kiesel

HERE = pathlib.Path(__file__).resolve().parent
SCENES = HERE / "scenes"
SOURCE_DIR = pathlib.Path(os.environ.get("KIESEL_SOURCE_DIR", HERE.parents[1]))


@pytest.fixture(scope="session")
def scenes():
    return SCENES


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


@pytest.fixture(scope="session")
def kiesel_cli():
    """The `kiesel` program of this build: KIESEL_CLI (set by CTest), else the one beside the package
    (<build>/python/kiesel -> <build>/apps/kiesel/kiesel)."""
    path = pathlib.Path(os.environ.get("KIESEL_CLI") or
                        pathlib.Path(kiesel.__file__).resolve().parents[2] / "apps" / "kiesel" / "kiesel")
    if not path.is_file():
        pytest.skip(f"no kiesel program at {path}")
    return path


@pytest.fixture(scope="session")
def box_results(tmp_path_factory):
    """The box scene run through the module: (path of the results file, the summary)."""
    out = tmp_path_factory.mktemp("box") / "box.h5"
    summary = kiesel.run(str(SCENES / "box.yaml"), output=str(out), threads=2)
    assert summary.completed
    return out, summary
