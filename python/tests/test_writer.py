"""Scenes saved as YAML (Scene.to_yaml, Scene.save; docs/scene.md "Saving scenes"): what is saved reads
back to the same scene, and a run of a scene built in Python stores that YAML, so that `kiesel run
--resume` continues it to the bits of an uninterrupted run (issue 17)."""
import subprocess

import numpy as np

import kiesel


def built_scene():
    """Beads dropped into a box with friction, built in code: contacts with springs by the end."""
    s = kiesel.Scene()
    s.time_step, s.end_time, s.save_interval = 5.0e-6, 4.0e-3, 1.0e-3
    s.add_material("glass", density=2500, youngs_modulus=5.0e7, poisson_ratio=0.3)
    s.set_interaction(restitution=0.5, sliding_friction=0.5, rolling_friction=0.02)
    grid = np.array([[x, y, z] for z in range(3) for y in range(3) for x in range(3)], dtype=float)
    s.add_particles(1.2e-3 + 2.1e-3 * grid, radius=1.0e-3, material="glass",
                    velocities=np.tile([0.01, -0.02, -0.3], (27, 1)))
    s.add_wall("box", *kiesel.box_mesh([0, 0, 0], [7.5e-3, 7.5e-3, 0.02], open_top=True), material="glass")
    return s


def last_frame(path):
    end = kiesel.Results(str(path))[-1]
    return {"step": np.array(end.step), "positions": np.array(end.positions), "velocities": np.array(end.velocities),
            "angular_velocities": np.array(end.angular_velocities), "forces": np.array(end.forces)}


def test_a_saved_scene_reads_back_to_the_same_yaml(tmp_path, scenes):
    s = built_scene()
    text = s.to_yaml()
    again = kiesel.Scene.from_yaml(text)
    assert again.to_yaml() == text
    np.testing.assert_array_equal(again.positions, s.positions)
    s.save(tmp_path / "saved.yaml")
    assert (tmp_path / "saved.yaml").read_text() == text
    loaded = kiesel.Scene.load(scenes / "box.yaml")  # unchanged: its header comments are kept
    assert loaded.to_yaml().startswith("# 64 beads settling in a box")
    assert kiesel.Scene.from_yaml(loaded.to_yaml()).to_yaml() == loaded.to_yaml()


def test_a_run_of_a_scene_built_in_python_resumes_with_the_cli(tmp_path, kiesel_cli):
    s = built_scene()
    s.save(tmp_path / "saved.yaml")
    first = tmp_path / "first.h5"
    assert kiesel.run(s, output=str(first), threads=1, until=2.0e-3).completed
    stored = kiesel.Results(str(first)).scene_text  # the scene writer's text, not "" (issue 17)
    assert stored.endswith(s.to_yaml()) and kiesel.Scene.from_yaml(stored).to_yaml() == stored
    resumed = tmp_path / "resumed.h5"
    subprocess.run([str(kiesel_cli), "run", "--resume", str(first), "-o", str(resumed), "-q", "-t", "1"], check=True)
    whole = tmp_path / "whole.h5"
    subprocess.run([str(kiesel_cli), "run", str(tmp_path / "saved.yaml"), "-o", str(whole), "-q", "-t", "1"],
                   check=True)
    a, b = last_frame(whole), last_frame(resumed)
    for name in a:
        assert np.array_equal(a[name], b[name]), name
    assert a["step"] == 800
