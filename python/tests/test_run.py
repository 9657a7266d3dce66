"""Runs through the module: the results file is the CLI's, progress is reported, and a run stops
early from a callback, from another thread, or on an exception, leaving a file with the frames up
to the stop."""
import os
import signal
import subprocess
import threading
import time

import h5py
import numpy as np
import pytest

import kiesel


# The skin tuner's factor follows the measured cost of the list builds (wall time), so two runs of
# the CLI differ in it too; it changes no result (the lists only bring pairs into range).
NOT_COMPARED = {"frames/history_skin_factor"}


def datasets(path):
    """Every dataset of a results file by name, and every attribute but the creation time."""
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            for key, value in obj.attrs.items():
                if key != "created":
                    out[f"{name}@{key}"] = value
            if isinstance(obj, h5py.Dataset) and name not in NOT_COMPARED:
                out[name] = obj[()]
        f.visititems(visit)
        for key, value in f.attrs.items():
            if key != "created":
                out[f"@{key}"] = value
    return out


def test_a_run_from_python_writes_the_file_the_cli_writes(box_results, kiesel_cli, scenes, tmp_path):
    mine, _ = box_results
    cli = tmp_path / "cli.h5"
    subprocess.run([str(kiesel_cli), "run", str(scenes / "box.yaml"), "-o", str(cli), "-q", "-t", "1"], check=True)
    a, b = datasets(mine), datasets(cli)
    assert sorted(a) == sorted(b)
    assert len([k for k in a if k.startswith("frames/")]) >= 20
    for name in a:
        assert np.array_equal(a[name], b[name]), name  # bit for bit (threads change no bit)


def test_progress_is_reported_with_fraction_and_eta(tmp_path, scenes):
    reports = []
    summary = kiesel.run(str(scenes / "box.yaml"), output=str(tmp_path / "p.h5"), progress=reports.append,
                         progress_interval=0.0)
    assert summary.completed and summary.steps == 4000 and summary.frames == 21
    assert reports[-1].final and not any(p.final for p in reports[:-1])
    assert reports[-1].step == reports[-1].last_step == 4000 and reports[-1].fraction == 1.0
    steps = [p.step for p in reports]
    assert steps == sorted(steps) and len(reports) >= 2
    for p in reports:
        assert 0.0 <= p.fraction <= 1.0 and p.time == pytest.approx(p.step * 5.0e-6, rel=1e-12)
        assert p.eta_seconds is None or p.eta_seconds >= 0.0
    assert "steps" in summary.text and summary["output"] == str(tmp_path / "p.h5")


def assert_stopped_file(path, summary, save_every):
    """A stopped run's file: readable, its frames every save_every steps and the stop's last."""
    r = kiesel.Results(str(path))
    assert not summary.completed and len(r) == summary.frames
    steps = [r[k].step for k in range(len(r))]
    assert steps[-1] == summary.final_step
    assert all(s % save_every == 0 for s in steps[:-1]) and steps == sorted(set(steps))
    return r


def test_a_progress_callback_stops_the_run_by_returning_false(tmp_path, scenes):
    out = tmp_path / "stop.h5"
    summary = kiesel.run(str(scenes / "long.yaml"), output=str(out), progress_interval=0.0,
                         progress=lambda p: p.step < 3000)
    # The callback sees the step count at most every 20 ms of stepping (ProgressTimer), so the stop
    # comes a little after step 3000, long before the 2 million steps.
    assert 3000 <= summary.final_step < 1_000_000
    assert_stopped_file(out, summary, save_every=40)


def test_stop_run_raised_in_a_frame_callback_stops_the_run(tmp_path, scenes):
    out = tmp_path / "frames.h5"
    seen = []

    def on_frame(frame):
        seen.append(frame.step)
        if len(seen) == 5:
            raise kiesel.StopRun()

    summary = kiesel.run(str(scenes / "long.yaml"), output=str(out), on_frame=on_frame)
    # The stop comes before the step after the frame of step 160, which is then the last completed
    # step and already saved.
    assert seen == [0, 40, 80, 120, 160] and summary.final_step == 160
    r = assert_stopped_file(out, summary, save_every=40)
    assert [r[k].step for k in range(len(r))] == [0, 40, 80, 120, 160]


def test_another_thread_stops_the_run_while_the_gil_is_released(tmp_path, scenes):
    out = tmp_path / "thread.h5"
    control = kiesel.RunControl()
    ticks = []

    def stopper():
        # Runs only while the run has released the GIL: no callback comes within 1000 s.
        for _ in range(50):
            ticks.append(time.monotonic())
            time.sleep(0.002)
        control.stop()

    t = threading.Thread(target=stopper)
    job = kiesel.Run(str(scenes / "long.yaml"), output=str(out))
    t.start()
    summary = job.execute(control=control, progress_interval=1000.0)
    t.join()
    assert len(ticks) == 50 and control.stop_requested
    assert_stopped_file(out, summary, save_every=40)
    with pytest.raises(RuntimeError):
        job.execute()  # once per Run


def test_an_exception_in_a_callback_stops_the_run_and_is_raised(tmp_path, scenes):
    out = tmp_path / "error.h5"

    def progress(p):
        if p.step > 100:
            raise ZeroDivisionError("from the callback")

    with pytest.raises(ZeroDivisionError, match="from the callback"):
        kiesel.run(str(scenes / "long.yaml"), output=str(out), progress=progress, progress_interval=0.0)
    r = kiesel.Results(str(out))  # closed and readable
    assert len(r) >= 2 and r[-1].step > 100


def test_a_run_that_cannot_start_is_a_setup_error(tmp_path, scenes):
    with pytest.raises(kiesel.SetupError) as e:
        kiesel.Run(str(scenes / "box.yaml"), output=str(tmp_path / "x.h5"), until=1.0e-9)
    assert e.value.problem == "input" and e.value.field == "--until"
    with pytest.raises(kiesel.SetupError) as e:
        kiesel.Run(str(scenes / "box.yaml"), output=str(scenes / "box.yaml"))
    assert e.value.problem == "output_is_input"


def test_ctrl_c_stops_the_run_and_raises_keyboard_interrupt(tmp_path, scenes):
    out = tmp_path / "sigint.h5"
    # SIGINT while the run steps: Python's handler only notes it; the run looks at every progress
    # report, stops, closes the file, and KeyboardInterrupt is raised then.
    timer = threading.Timer(0.2, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            kiesel.run(str(scenes / "long.yaml"), output=str(out), progress_interval=0.05)
    finally:
        timer.cancel()
    r = kiesel.Results(str(out))
    assert len(r) >= 2 and r[-1].step < 2_000_000


def test_a_run_with_monitors_says_where_their_table_is(tmp_path, scenes):
    scene = tmp_path / "monitored.yaml"
    scene.write_text((scenes / "box.yaml").read_text() +
                     "monitors:\n"
                     "  - {name: speed, target: particles, quantity: velocity, statistics: [mean, max]}\n"
                     "  - {name: floor, target: walls, quantity: force, component: z}\n")
    job = kiesel.Run(str(scene), output=str(tmp_path / "m.h5"), until=2.0e-3)
    assert job.monitors == str(tmp_path / "m_monitors.csv")
    assert job.monitor_columns == ["time [s]", "speed.velocity_magnitude_mean [m/s]",
                                   "speed.velocity_magnitude_max [m/s]", "floor.box_force_z [N]"]
    reports = []
    summary = job.execute(progress=lambda p: reports.append(p.monitors), progress_interval=0)
    assert summary.monitors == job.monitors
    # The latest row at each report: empty only before the writer thread computed the first.
    assert reports and all(not r or list(r) == job.monitor_columns for r in reports)
    assert all(r["time [s]"] in (0.0, 1.0e-3, 2.0e-3) for r in reports if r)
    lines = (tmp_path / "m_monitors.csv").read_text().splitlines()
    assert lines[0] == ",".join(job.monitor_columns)
    assert len(lines) == 1 + summary.frames == 4  # 0, 1, 2 ms
    with h5py.File(tmp_path / "m.h5", "r") as f:
        assert [float(r.split(",")[0]) for r in lines[1:]] == list(f["frames/time"][()])
    assert kiesel.Run(str(scenes / "box.yaml"), output=str(tmp_path / "n.h5")).monitors is None
