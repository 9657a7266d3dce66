"""Reading a results file: everything the module gives equals what h5py reads from the same file
(bit for bit: both read the same doubles), the arrays are views (no copy), the interpolation at
a saved time is that frame, and refresh() follows a file that a run is still writing."""
import gc

import h5py
import numpy as np
import pytest

import kiesel


def test_static_data_is_what_h5py_reads(box_results):
    path, summary = box_results
    r = kiesel.Results(str(path))
    with h5py.File(path, "r") as f:
        n = f["particles/radius"].shape[0]
        assert r.particle_count == n == summary.particles == 64
        np.testing.assert_array_equal(r.radii, f["particles/radius"][:])
        np.testing.assert_array_equal(r.contact_radii, f["particles/contact_radius"][:])
        np.testing.assert_array_equal(r.particle_materials, f["particles/material"][:])
        np.testing.assert_array_equal(r.particle_ids, np.arange(n))
        assert [m.name for m in r.materials] == [s.decode() for s in f["materials/name"][:]]
        np.testing.assert_array_equal([m.density for m in r.materials], f["materials/density"][:])
        # The engines' mass, rho 4/3 pi r^3, in the same order of operations.
        rho = f["materials/density"][:][f["particles/material"][:]]
        r3 = f["particles/radius"][:]
        np.testing.assert_array_equal(r.masses, rho * 4.0 / 3.0 * np.pi * r3 * r3 * r3)
        np.testing.assert_array_equal(r.times, f["frames/time"][:])
        assert len(r) == r.frame_count == summary.frames == f["frames/time"].shape[0] == 21
        assert r.wall_count == len(r.walls) == 1
        wall = r.walls[0]
        assert wall.name == f["walls/0"].attrs["name"].decode() == "box"
        np.testing.assert_array_equal(wall.vertices, f["walls/0/vertices"][:])
        np.testing.assert_array_equal(wall.triangles, f["walls/0/triangles"][:])
        assert r.time_step == f["scene"].attrs["time_step"] == 5.0e-6
        np.testing.assert_array_equal(r.gravity, f["scene"].attrs["gravity"])
        assert r.scene_text == f["scene/text"][()].decode()
        assert r.pp_model == "hertz_mindlin" and r.bond_count == 0 and r.insert_times is None
        assert r.contents["temperature"] is False


def test_every_frame_is_what_h5py_reads(box_results):
    path, _ = box_results
    r = kiesel.Results(str(path))
    names = {"positions": "position", "velocities": "velocity", "angular_velocities": "angular_velocity",
             "forces": "force", "torques": "torque", "orientations": "orientation", "active": "active",
             "wall_offsets": "wall_offset", "wall_rotations": "wall_rotation", "wall_velocities": "wall_velocity",
             "wall_angular_velocities": "wall_angular_velocity", "wall_forces": "wall_force",
             "wall_torques": "wall_torque"}
    with h5py.File(path, "r") as f:
        fr = f["frames"]
        for k in range(len(r)):
            frame = r[k]
            assert frame.time == fr["time"][k] and frame.step == fr["step"][k] == 200 * k
            assert frame.contacts_pp == fr["contacts_pp"][k] and frame.contacts_pw == fr["contacts_pw"][k]
            for mine, theirs in names.items():
                np.testing.assert_array_equal(getattr(frame, mine), fr[theirs][k], err_msg=f"{mine} of frame {k}")
            assert frame.active.dtype == np.bool_ and frame.temperatures is None
            h = frame.history
            assert h.valid
            first, count = fr["history_pair_first"][k], fr["history_pair_count"][k]
            np.testing.assert_array_equal(h.pair_ids, f["history/pair_ids"][first:first + count])
            np.testing.assert_array_equal(h.pair_tangential, f["history/pair_tangential"][first:first + count])
            first, count = fr["history_wall_first"][k], fr["history_wall_count"][k]
            np.testing.assert_array_equal(h.wall_ids, f["history/wall_ids"][first:first + count])
            np.testing.assert_array_equal(h.wall_tangential, f["history/wall_tangential"][first:first + count])
        # The bed has settled into contact by the end: the history is not trivially empty.
        assert r[-1].history.pair_count > 0 and r[-1].history.wall_count > 0
        assert r[-1].time == r[len(r) - 1].time
        assert [frame.step for frame in r] == list(range(0, 4001, 200))  # iteration reads every frame


def test_arrays_are_views_of_the_frame_not_copies(box_results):
    path, _ = box_results
    r = kiesel.Results(str(path))
    frame = r[3]
    a, b = frame.positions, frame.positions
    # Two reads are two views of one memory (a copy would own its own): the frame's vector.
    assert np.shares_memory(a, b) and a.base is not None and not a.flags.owndata
    assert not np.shares_memory(frame.positions, frame.velocities)
    assert not a.flags.writeable
    # Wall and history members are strided views into the frame's structs.
    assert np.shares_memory(frame.wall_forces, frame.wall_forces)
    assert frame.wall_forces.strides[0] > 3 * 8
    assert np.shares_memory(frame.history.pair_tangential, frame.history.pair_tangential)
    # Static arrays are views of the reader's vectors.
    assert np.shares_memory(r.radii, r.radii)
    # A view keeps its frame alive.
    expected = a.copy()
    del frame, b
    gc.collect()
    np.testing.assert_array_equal(a, expected)


def test_a_frame_can_be_read_in_part(box_results):
    path, _ = box_results
    r = kiesel.Results(str(path))
    part, whole = r.frame(5, datasets=["position"]), r[5]
    np.testing.assert_array_equal(part.positions, whole.positions)
    assert part.step == whole.step and part.contacts_pp == whole.contacts_pp
    assert part.velocities.shape == (0, 3) and not part.history.valid


def test_the_state_at_a_saved_time_is_that_frame_and_between_frames_the_lerp(box_results):
    path, _ = box_results
    r = kiesel.Results(str(path))
    times = r.times
    for k in (0, 7, len(r) - 1):
        exact, at = r[k], r.at(times[k])
        for name in ("positions", "velocities", "forces", "orientations", "wall_offsets"):
            np.testing.assert_array_equal(getattr(at, name), getattr(exact, name))
        assert at.step == exact.step
    # Halfway: a + s (b - a) with s = 0.5, the expression of io/results/frame_interpolation.cpp.
    a, b = r[4], r[5]
    mid = r.at(0.5 * (times[4] + times[5]))
    s = (0.5 * (times[4] + times[5]) - times[4]) / (times[5] - times[4])
    np.testing.assert_array_equal(mid.positions, a.positions + (b.positions - a.positions) * s)
    assert not mid.history.valid
    with pytest.raises(ValueError):
        r.at(times[-1] + 1.0)
    with pytest.raises(IndexError):
        r[len(r)]
    assert r[-1].step == r[len(r) - 1].step


def test_a_missing_or_foreign_file_is_an_input_error(tmp_path):
    with pytest.raises(kiesel.InputError) as e:
        kiesel.Results(str(tmp_path / "nothing.h5"))
    assert e.value.file == str(tmp_path / "nothing.h5")
    foreign = tmp_path / "foreign.h5"
    with h5py.File(foreign, "w") as f:
        f["x"] = 1
    with pytest.raises(ValueError) as e:
        kiesel.Results(str(foreign))
    assert str(foreign) in str(e.value)


def test_refresh_follows_a_run_that_is_still_writing(tmp_path, scenes):
    out = tmp_path / "live.h5"
    seen = {}

    def on_frame(frame):
        # Called on the run's thread after the frame went to the writer thread: the file is open for
        # writing and holds at least the frames before this one.
        if frame.step == 400 and "reader" not in seen:
            seen["reader"] = kiesel.Results(str(out))
            seen["early"] = len(seen["reader"])

    summary = kiesel.run(str(scenes / "box.yaml"), output=str(out), on_frame=on_frame)
    reader = seen["reader"]
    assert 1 <= seen["early"] <= 3 and len(reader) == seen["early"]
    assert reader.refresh() == summary.frames == 21
    np.testing.assert_array_equal(reader[-1].positions, kiesel.Results(str(out))[-1].positions)


def test_collisions_are_what_h5py_reads(tmp_path, scenes):
    out = tmp_path / "impacts.h5"
    summary = kiesel.run(str(scenes / "impacts.yaml"), output=str(out), threads=1)
    assert summary.completed
    r = kiesel.Results(str(out))
    assert r.contents["collisions"] is True
    c = r.collisions
    # The beads' head-on impact, then each bead on the plate (wall 0).
    assert sorted(c["kind"]) == [0, 1, 1]
    assert c["i"].dtype == np.uint32 and c["dissipated_energy"].dtype == np.float64
    with h5py.File(out, "r") as f:
        g = f["collisions"]
        n = g["frame_records"][-1]
        assert len(c["i"]) == n == 3
        np.testing.assert_array_equal(c["i"], g["ids"][:n, 0])
        np.testing.assert_array_equal(c["j"], g["ids"][:n, 1])
        np.testing.assert_array_equal(c["kind"], g["kind"][:n])
        for name in ("start_time", "end_time", "max_normal_force", "max_force", "impact_normal_velocity",
                     "impact_tangential_velocity", "rebound_normal_velocity", "rebound_tangential_velocity",
                     "dissipated_energy"):
            np.testing.assert_array_equal(c[name], g[name][:n])
    np.testing.assert_array_equal(c["duration"], c["end_time"] - c["start_time"])
    # Restitution 0.5 (Tsuji damping: exactly e, docs/models.md), energy lost in each.
    np.testing.assert_allclose(c["rebound_normal_velocity"] / c["impact_normal_velocity"], 0.5, atol=0.05)
    assert (c["dissipated_energy"] > 0).all()
    # The analysis library's collisions group gives the same numbers.
    if kiesel.HAVE_ANALYSIS:
        t = kiesel.analyze(r, "collisions_pw", "impact_velocity", statistics=["mean", "count"])
        pw = c["kind"] == 1
        assert t["impact_velocity_normal_count"][0] == 2
        assert t["impact_velocity_normal_mean"][0] == pytest.approx(c["impact_normal_velocity"][pw].mean(), rel=1e-12)
        n = kiesel.analyze(r, "collisions", "number")
        assert n["number"][0] == 3


def test_files_without_collisions_give_none(box_results):
    path, _ = box_results
    r = kiesel.Results(str(path))
    assert r.contents["collisions"] is False and r.collisions is None
