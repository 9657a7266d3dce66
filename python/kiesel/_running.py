"""kiesel.run(): set up and execute a run in one call (the run library through kiesel.Run)."""
import warnings as _warnings

from ._kiesel import Run


class RunSummary(dict):
    """What a run reports at its end: the keys of `kiesel run --summary-json` (completed, steps,
    frames, simulated_time_s, loop_seconds, contacts_pp, output, ...) and 'text', the CLI's
    summary. Keys read as attributes too: summary.completed."""

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None

    def __str__(self):
        return self["text"]


def run(scene, output=None, *, threads=0, device=None, until=None, progress=None, on_frame=None,
        on_warning=None, control=None, progress_interval=0.2, device_memory_limit=0):
    """Runs a scene (a kiesel.Scene or a scene file's path) and returns its RunSummary.

    The results file is the one `kiesel run SCENE -o OUTPUT` writes. progress(Progress) is called
    at most every progress_interval seconds and once at the end; returning False or raising
    kiesel.StopRun stops the run, which saves the last completed step and closes the file
    (summary.completed is then False). control: a kiesel.RunControl that another thread may stop,
    pause and resume. The setup's warnings go to warnings.warn (RuntimeWarning), as do the run's
    unless on_warning(message) is given. Raises kiesel.SetupError (an InputError) when the run
    cannot start and kiesel.RunFailure when it fails while running."""
    job = Run(scene, output=output, threads=threads, device=device, until=until,
              device_memory_limit=device_memory_limit)
    for w in job.warnings:
        if on_warning is None:
            _warnings.warn(w, RuntimeWarning, stacklevel=2)
        else:
            on_warning(w)
    return job.execute(progress=progress, on_frame=on_frame, on_warning=on_warning,
                       control=control, progress_interval=progress_interval)
