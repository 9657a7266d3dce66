"""kiesel.analyze() and kiesel.values_at(): the C++ analysis library (src/kiesel/analysis/,
docs/analysis.md) on a results file, with numpy columns back. This file only turns keyword
arguments into the library's request; every number comes from the library (no analysis is
written twice)."""
import math

from . import _kiesel


class Table(dict):
    """An analysis result: numpy columns by name, in the library's order, with `units` (name ->
    SI unit; "-" for pure numbers, "" for counts and ids). table["time"], table.units["time"]."""

    def __init__(self, names, units, columns):
        super().__init__(zip(names, columns))
        self.names = list(names)
        self.units = dict(zip(names, units))

    @property
    def rows(self):
        return len(next(iter(self.values()))) if self else 0

    def __repr__(self):
        cols = ", ".join(f"{n} [{self.units[n]}]" if self.units[n] else n for n in self.names)
        return f"<kiesel.Table {self.rows} rows: {cols}>"


def _path(results):
    return results.path if isinstance(results, _kiesel.Results) else str(results)


def _region(volume):
    if volume is None:
        return _kiesel.Region()
    if isinstance(volume, str):
        return _kiesel.Region.named(volume)
    return volume


def _request(target, quantity, component="", statistics=("mean",), bins=20, range=None, materials=None,
             diameter=None, volume=None, time_window=None, times=None, wall=-1, species="material",
             size_edges=None, cell_size=0.0, min_per_cell=10):
    r = _kiesel.AnalysisRequest()
    r.target, r.quantity, r.component = target, quantity, component
    r.statistics = [statistics] if isinstance(statistics, str) else list(statistics)
    lo, hi = (0.0, 0.0) if range is None else range
    r.bins = (int(bins), float(lo), float(hi))
    f = r.filter
    if materials is not None:
        f.materials = [materials] if isinstance(materials, str) else list(materials)
    if diameter is not None:
        f.min_diameter, f.max_diameter = diameter
    f.volume = _region(volume)
    if time_window is not None:
        f.t_begin, f.t_end = (-math.inf if time_window[0] is None else time_window[0],
                              math.inf if time_window[1] is None else time_window[1])
    r.filter = f
    if times is not None:
        r.times = [float(t) for t in times]
    r.wall = wall
    r.species_by = species
    if size_edges is not None:
        r.size_edges = list(size_edges)
    r.cell_size, r.min_per_cell = cell_size, min_per_cell
    return r


def analyze(results, target="particles", quantity="velocity", **options):
    """Runs one analyser of the analysis library over a results file (a path or a kiesel.Results)
    and returns a Table with one row per time ('time' first), or per (time, bin) for
    statistics='distribution'.

    target and quantity name the analyser (kiesel.known_analysers(); docs/analysis.md), e.g.
    ('particles', 'velocity'), ('contacts_pp', 'normal_force'), ('walls', 'force'),
    ('bonds', 'number_broken'), ('mixing', 'lacey'). Options: component ('x', 'y', 'z',
    'magnitude'; stress components), statistics ('mean', 'min', 'max', 'sum', 'count' or a list of
    them; or 'distribution' with bins=N and range=(lo, hi)), materials (names), diameter=(min,
    max) m, volume (a kiesel.Region, or the name of a scene volume), time_window=(begin, end) s,
    times (interpolated states at these times instead of the saved frames), wall (index; -1
    every wall), and for mixing species ('material' or 'size' with size_edges), cell_size (m),
    min_per_cell. A request that does not fit the file is a kiesel.InputError naming the field."""
    return Table(*_kiesel._analyze(_path(results), _request(target, quantity, **options)))


def values_at(results, time, target="particles", quantity="velocity", **options):
    """The analyser's value for every selected particle (contact, bond, wall) at one time, with
    their ids: a Table with 'id' (and 'id2' for contacts) and the value column."""
    return Table(*_kiesel._values_at(_path(results), _request(target, quantity, **options), float(time)))
