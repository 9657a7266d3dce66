"""Scenes: read from YAML (errors carry the C++ InputError's file, line and field), inspected,
changed (checked as the reader checks), and built in code."""
import numpy as np
import pytest

import kiesel

BAD_TIME_STEP = """# a scene whose time step is negative (line 5)
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
simulation:
  end_time: 0.01
  time_step: -1.0e-6
  save_interval: 1.0e-3
"""


def test_a_scene_error_is_an_input_error_with_file_line_and_field(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(BAD_TIME_STEP)
    with pytest.raises(kiesel.InputError) as e:
        kiesel.Scene.load(str(path))
    err = e.value
    assert isinstance(err, ValueError)
    assert (err.file, err.line, err.field) == (str(path), 5, "simulation.time_step")
    # The text `kiesel run` prints: file:line: 'field': why.
    assert str(err) == f"{path}:5: 'simulation.time_step': {err.why}"
    with pytest.raises(kiesel.InputError) as e:
        kiesel.Scene.load(str(tmp_path / "missing.yaml"))
    assert e.value.file == str(tmp_path / "missing.yaml")
    with pytest.raises(kiesel.InputError) as e:
        kiesel.Scene.from_yaml(BAD_TIME_STEP, name="inline.yaml")
    assert (e.value.file, e.value.line) == ("inline.yaml", 5)


def test_a_loaded_scene_shows_its_fields(scenes):
    s = kiesel.Scene.load(str(scenes / "box.yaml"))
    assert (s.time_step, s.end_time, s.save_interval) == (5.0e-6, 0.02, 1.0e-3)
    np.testing.assert_array_equal(s.gravity, [0, 0, -9.81])
    assert s.particle_count == 64 and s.positions.shape == (64, 3) and s.wall_count == 1
    np.testing.assert_array_equal(s.radii, np.full(64, 1.0e-3))
    assert [m.name for m in s.materials] == ["glass"] and s.materials[0].density == 2500
    assert s.interaction("glass", "glass")["sliding_friction"] == 0.5
    assert s.particle_particle[0][0] == "hertz_mindlin"
    assert s.text == (scenes / "box.yaml").read_text() and not s.changed
    assert s.walls[0]["name"] == "box" and s.walls[0]["triangles"].shape[1] == 3


def test_changes_are_checked_and_drop_the_yaml_text(scenes):
    s = kiesel.Scene.load(str(scenes / "box.yaml"))
    t = s.copy()
    s.time_step = 2.5e-6
    s.materials[0].density = 3000.0
    x = s.positions
    x[:, 2] += 1.0e-3  # a copy: the scene changes when it is assigned
    assert s.positions[0, 2] != x[0, 2]
    s.positions = x
    assert s.positions[0, 2] == x[0, 2] and s.materials[0].density == 3000.0
    assert s.changed and s.text == "" and t.text != "" and t.time_step == 5.0e-6
    with pytest.raises(kiesel.InputError) as e:
        s.time_step = -1.0
    assert e.value.field == "simulation.time_step" and s.time_step == 2.5e-6
    with pytest.raises(ValueError):
        s.positions = np.zeros((3, 3))  # not one row per particle
    with pytest.raises(ValueError):
        s.materials[0].poisson_ratio = 0.7
    with pytest.raises(ValueError):
        s.set_models(particle_particle="no_such_model")


def test_a_scene_built_in_code_runs_and_falls_freely(tmp_path):
    s = kiesel.Scene()
    s.time_step, s.end_time, s.save_interval = 5.0e-6, 0.02, 0.01
    glass = s.add_material("glass", density=2500, youngs_modulus=5.0e7, poisson_ratio=0.3)
    ids = s.add_particles([[0, 0, 0.05], [0.01, 0, 0.05]], radius=1.0e-3, material="glass",
                          velocities=[[0, 0, 0], [0.1, 0, 0]])
    assert list(ids) == [0, 1] and glass == 0
    s.add_wall("floor", *kiesel.plane_mesh([0, 0, 0], [0, 0, 1], 0.1), material="glass")
    summary = kiesel.run(s, output=str(tmp_path / "code.h5"))
    r = kiesel.Results(str(tmp_path / "code.h5"))
    # The results hold the scene writer's text of the scene (so that the run can be resumed).
    assert summary.completed and len(r) == 3 and r.scene_text == s.to_yaml().replace(
        "simulation:", "# written by the scene writer for this run\nsimulation:", 1)
    end = r[-1]
    t = end.time
    # Free fall, 4.9 mm in 0.02 s: z = z0 - g t^2 / 2; the leap-frog's half-step start shifts it by
    # at most g dt t (first order in dt).
    assert abs(end.positions[0, 2] - (0.05 - 0.5 * 9.81 * t * t)) <= 9.81 * 5.0e-6 * t
    assert abs(end.positions[1, 0] - (0.01 + 0.1 * t)) <= 1e-12  # no force along x
    # Particles added without velocities start at rest (the velocity arrays are optional).
    s.add_particles([[0.02, 0, 0.05]], radius=1.0e-3)
    np.testing.assert_array_equal(s.velocities[2], [0, 0, 0])
    np.testing.assert_array_equal(s.angular_velocities, np.zeros((3, 3)))
    with pytest.raises(kiesel.SetupError):  # no time step set
        kiesel.run(kiesel.Scene(), output=str(tmp_path / "none.h5"))
