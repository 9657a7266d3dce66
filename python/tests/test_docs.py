"""The tutorial of docs/python.md runs: its ```python blocks, in order and in one namespace, in a
temporary directory that sees the repository's examples/ (as the repository root does), so the
tutorial cannot rot."""
import re

import numpy as np

import pytest


def tutorial_blocks(source_dir):
    text = (source_dir / "docs" / "python.md").read_text()
    return re.findall(r"^```python\n(.*?)^```", text, flags=re.S | re.M)


def test_the_tutorial_runs(tmp_path, source_dir, monkeypatch):
    blocks = tutorial_blocks(source_dir)
    assert len(blocks) >= 5
    (tmp_path / "examples").symlink_to(source_dir / "examples")
    monkeypatch.chdir(tmp_path)
    namespace = {"__name__": "__tutorial__"}
    for k, code in enumerate(blocks, 1):
        try:
            exec(compile(code, f"docs/python.md, python block {k}", "exec"), namespace)
        except Exception as e:  # name the block in the failure
            pytest.fail(f"docs/python.md, python block {k} failed: {type(e).__name__}: {e}\n{code}")
    # What the tutorial says it makes.
    assert (tmp_path / "drum.h5").stat().st_size > 0
    for png in ("velocity_profile.png", "lacey.png"):
        assert (tmp_path / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", png
    # The Lacey index of the two blocks side by side, one value per saved frame: far from a random
    # mix (1) in a tenth of a revolution. Not 0 at t = 0: the cells of about 50 beads that
    # straddle the blocks' interface hold both species (0.31 there with this grid).
    m = namespace["m"]
    assert len(m) == 5 and np.all(np.isfinite(m)) and np.all((m >= 0) & (m < 0.6))
