"""The analysis library through the module: kiesel.analyze and values_at give the library's table
as numpy columns (taken over, not copied), with units; the values are the library's (checked
here against the frame arrays for a mean and a maximum); wrong requests are InputErrors."""
import numpy as np
import pytest

import kiesel

pytestmark = pytest.mark.skipif(not kiesel.HAVE_ANALYSIS, reason="built without the analysis library")


def test_speed_statistics_over_time_are_the_frames(box_results):
    path, _ = box_results
    r = kiesel.Results(str(path))
    t = kiesel.analyze(r, "particles", "velocity", statistics=["mean", "max", "count"])
    assert t.names[0] == "time" and t.units["time"] == "s" and t.rows == len(r)
    np.testing.assert_array_equal(t["time"], r.times)
    mean = next(n for n in t.names if n.endswith("_mean"))
    top = next(n for n in t.names if n.endswith("_max"))
    assert t.units[mean] == "m/s"
    for k in (0, len(r) // 2, len(r) - 1):
        speed = np.linalg.norm(r[k].velocities[r[k].active], axis=1)
        # The same sum in another order: equal to rounding (1e-12 relative).
        assert t[mean][k] == pytest.approx(speed.mean(), rel=1e-12)
        assert t[top][k] == speed.max()
    assert not t[mean].flags.owndata and t[mean].base is not None  # the C++ column, taken over


def test_values_at_a_time_name_every_particle(box_results):
    path, _ = box_results
    r = kiesel.Results(str(path))
    t = kiesel.values_at(str(path), r.times[-1], "particles", "velocity", component="z")
    np.testing.assert_array_equal(t["id"], np.arange(r.particle_count))
    value = [n for n in t.names if n != "id"][0]
    np.testing.assert_array_equal(t[value], r[-1].velocities[:, 2])


def test_a_request_that_does_not_fit_the_file_is_an_input_error(box_results):
    path, _ = box_results
    with pytest.raises(kiesel.InputError):
        kiesel.analyze(path, "particles", "no_such_quantity")
    with pytest.raises(kiesel.InputError):
        kiesel.analyze(path, "particles", "temperature")  # the run has no thermal model
    assert "mixing lacey" in kiesel.known_analysers()
    assert kiesel.quantity_unit("particles", "velocity", "") == "m/s"
