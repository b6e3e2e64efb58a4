"""fairway from Python: the ship-traffic capacity simulator of fairways,
straits and canals (Fujii's blocking areas), for notebooks and scripts.

    import fairway
    run = fairway.run(fairway.Scenario.default())
    run.summary["flow_ships_per_h"]          # 148.5 ships/h
    run.gates                                 # a pandas DataFrame

Runs and sweeps are the library's own, bit for bit those of the command
line (`fairway run`, `fairway sweep`) for the same scenario and seed. The
GIL is released while they work; Ctrl-C stops them (KeyboardInterrupt,
nothing written). Tables come as pandas DataFrames when pandas is
installed (it is imported only when a table is asked for), else as plain
dicts of column lists. Units are in the names: `_m`, `_s`, `_kn`,
`_ships_per_h`. The science and every key are in the repository's
`docs/` (models.md, simulator.md, scenario.md).
"""

from __future__ import annotations

import csv
import io
import json
import os
from typing import Any, Callable, Dict, List, Optional, Union

from . import _fairway
from ._fairway import OutputError, ScenarioError

__all__ = [
    "Fit",
    "Observation",
    "OutputError",
    "Run",
    "Scenario",
    "ScenarioError",
    "SweepResult",
    "capacity",
    "fit",
    "observe",
    "run",
    "sweep",
    "__version__",
]

__version__ = _fairway.version()

PathLike = Union[str, "os.PathLike[str]"]


def _table(data: bytes) -> Any:
    """A CSV as a pandas DataFrame, or without pandas a dict of columns
    (numbers where every cell of a column is one)."""
    try:
        import pandas
    except ImportError:
        pandas = None
    if pandas is not None:
        return pandas.read_csv(io.BytesIO(data))
    rows = list(csv.reader(io.StringIO(data.decode("utf-8"))))
    if not rows:
        return {}
    header, body = rows[0], rows[1:]
    columns: Dict[str, List[Any]] = {name: [] for name in header}
    for row in body:
        for name, cell in zip(header, row):
            columns[name].append(cell)
    for name, cells in columns.items():
        try:
            columns[name] = [float(c) for c in cells]
        except ValueError:
            pass
    return columns


def _write(raw: Any, dir: PathLike, force: bool) -> None:
    """Writes `raw`'s folder at `dir` under the command line's rule, with
    what it replaced, if anything, as a warning."""
    note = raw.write(os.fspath(dir), force)
    if note:
        import warnings

        warnings.warn(note, stacklevel=3)


def _toml_value(value: Any) -> str:
    """`value` written as TOML, for `Scenario.set` and `Scenario.from_dict`."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(float(value)) if isinstance(value, float) else str(value)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k} = {_toml_value(v)}" for k, v in value.items()) + "}"
    raise TypeError(f"cannot write {value!r} ({type(value).__name__}) as a scenario value")


def _toml_document(d: Dict[str, Any]) -> str:
    """A scenario dict as a TOML document: top-level values, then one
    table per dict (lists of dicts as arrays of tables)."""
    lines: List[str] = []
    tables: List[str] = []

    def table(prefix: str, body: Dict[str, Any]) -> None:
        plain = [(k, v) for k, v in body.items() if not _is_table(v)]
        tables.append(f"[{prefix}]")
        tables.extend(f"{k} = {_toml_value(v)}" for k, v in plain)
        for k, v in body.items():
            emit(f"{prefix}.{k}", v)

    def emit(name: str, v: Any) -> None:
        if isinstance(v, dict):
            table(name, v)
        elif isinstance(v, list) and v and all(isinstance(e, dict) for e in v):
            for e in v:
                tables.append(f"[[{name}]]")
                tables.extend(f"{k} = {_toml_value(x)}" for k, x in e.items())

    for k, v in d.items():
        if _is_table(v):
            emit(k, v)
        else:
            lines.append(f"{k} = {_toml_value(v)}")
    return "\n".join(lines + tables) + "\n"


def _is_table(v: Any) -> bool:
    return isinstance(v, dict) or (
        isinstance(v, list) and bool(v) and all(isinstance(e, dict) for e in v)
    )


class Scenario:
    """A validated scenario: the TOML of `docs/scenario.md`, from a file, a
    string or a dict, with overrides set as `fairway run --set` does.
    Every error is a `ScenarioError` naming the key, the file and the
    line, with the command line's message."""

    def __init__(self, raw: "_fairway.RawScenario"):
        self._raw = raw

    @staticmethod
    def load(path: PathLike) -> "Scenario":
        """The scenario in the TOML file at `path` (side files, such as a
        GeoJSON centreline or a timetable, are read beside it)."""
        return Scenario(_fairway.RawScenario.load(os.fspath(path)))

    @staticmethod
    def from_toml(text: str, name: str = "<string>") -> "Scenario":
        """The scenario in `text`; `name` stands for the file in messages.
        A scenario given as text reads no side files."""
        return Scenario(_fairway.RawScenario.from_toml(text, name))

    @staticmethod
    def from_dict(d: Dict[str, Any], name: str = "<dict>") -> "Scenario":
        """The scenario of a dict shaped as the TOML file is (tables as
        dicts, `[[…]]` lists as lists of dicts)."""
        return Scenario.from_toml(_toml_document(d), name)

    @staticmethod
    def default() -> "Scenario":
        """The built-in default scenario: the Keihin canal, 25 m ships,
        250 m wide, saturated (`scenarios/keihin-canal.toml`)."""
        return Scenario(_fairway.RawScenario.default())

    def set(self, key: str, value: Any) -> "Scenario":
        """A new scenario with `key` set to `value` (a number, string,
        bool, list or dict), validated as `--set key=value` is; this one is
        unchanged. A value already written in TOML goes through
        `set_toml`."""
        return Scenario(self._raw.set(f"{key}={_toml_value(value)}"))

    def set_toml(self, key: str, toml_value: str) -> "Scenario":
        """A new scenario with `key` set to `toml_value`, written in TOML,
        exactly as `--set key=toml_value` takes it."""
        return Scenario(self._raw.set(f"{key}={toml_value}"))

    def to_toml(self) -> str:
        """The scenario's TOML, the overrides applied."""
        return self._raw.to_toml()

    def to_dict(self) -> Dict[str, Any]:
        """The resolved scenario (every default filled in), as a run's
        manifest records it."""
        return json.loads(self._raw.to_json())

    @property
    def name(self) -> str:
        """Its name (the default output folder's)."""
        return self._raw.name

    @property
    def overrides(self) -> List[str]:
        """The overrides set on it, as `key=value`."""
        return list(self._raw.sets)

    def __repr__(self) -> str:
        sets = "".join(f" --set {s}" for s in self._raw.sets)
        return f"<fairway.Scenario {self.name!r} from {self._raw.source}{sets}>"


class Run:
    """A finished run: `summary` (dict, `summary.json`), the tables
    `gates`, `ships`, `timeseries`, `relative_positions`, `meetings`,
    `crossings` (DataFrames with pandas, else dicts of columns), and
    `write(dir)`, which writes the run's folder as `fairway run --out`."""

    def __init__(self, raw: "_fairway.RawRun", scenario: Scenario):
        self._raw = raw
        self.scenario = scenario
        self._summary: Optional[Dict[str, Any]] = None

    @property
    def summary(self) -> Dict[str, Any]:
        """`summary.json`: flows in ships/h, densities per km², speeds in
        kn, each beside its theory (`docs/simulator.md` §5)."""
        if self._summary is None:
            self._summary = json.loads(self._raw.summary_json())
        return self._summary

    def table(self, name: str) -> Any:
        """The table `name` as the run's CSV file of that name holds it."""
        return _table(self._raw.table_csv(name))

    @property
    def gates(self) -> Any:
        """Every gate crossing (`gates.csv`): time, ship, gate, position."""
        return self.table("gates")

    @property
    def ships(self) -> Any:
        """Every ship that entered (`ships.csv`): arrival, entry, gate and
        exit times, waits, transit."""
        return self.table("ships")

    @property
    def timeseries(self) -> Any:
        """Flow, density, speed and queue by interval (`timeseries.csv`)."""
        return self.table("timeseries")

    @property
    def relative_positions(self) -> Any:
        """Followers in their leader's bow frame (`relative_positions.csv`)."""
        return self.table("relative_positions")

    @property
    def meetings(self) -> Any:
        """Every meeting and overtaking (`meetings.csv`)."""
        return self.table("meetings")

    @property
    def crossings(self) -> Any:
        """Every ferry's crossing (`crossings.csv`)."""
        return self.table("crossings")

    def write(self, dir: PathLike, force: bool = False) -> None:
        """Writes the run's folder at `dir` under the command line's rule:
        a folder holding anything but a run's own files is refused
        (`OutputError`) unless `force`."""
        _write(self._raw, dir, force)

    def __repr__(self) -> str:
        s = self.summary
        return (
            f"<fairway.Run {self.scenario.name!r}: {s['flow_ships_per_h']:.1f} ships/h, "
            f"{s['ratio_to_strip']:.3f} of strip packing>"
        )


class SweepResult:
    """A finished sweep: `runs` (one row per run, `runs.csv`) and
    `summary` (per grid point, mean, SD and 95 % CI, `summary.csv`), and
    `write(dir)`, which writes the sweep's folder as `fairway sweep --out`."""

    def __init__(self, raw: "_fairway.RawSweep"):
        self._raw = raw

    def file(self, name: str) -> bytes:
        """The bytes of the sweep folder's `name`."""
        return bytes(self._raw.file(name))

    @property
    def runs(self) -> Any:
        """`runs.csv`: every run's axis values, seed and results."""
        return _table(self.file("runs.csv"))

    @property
    def summary(self) -> Any:
        """`summary.csv`: per grid point, beside the theory."""
        return _table(self.file("summary.csv"))

    def write(self, dir: PathLike, force: bool = False) -> None:
        """Writes the sweep's folder at `dir` under the command line's rule."""
        _write(self._raw, dir, force)


def _bar(total: int, unit: str, enabled: bool) -> Optional[Callable[[int], None]]:
    """A progress callback: tqdm's (its notebook bar in a notebook) when
    tqdm is installed, else a line on stderr; `None` when not enabled."""
    if not enabled:
        return None
    try:
        from tqdm.auto import tqdm

        bar = tqdm(total=total, unit=unit)

        def update(done: int) -> None:
            bar.n = done
            bar.refresh()
            if done >= total:
                bar.close()

        return update
    except ImportError:
        import sys

        def line(done: int) -> None:
            sys.stderr.write(f"\r{done}/{total} {unit}")
            if done >= total:
                sys.stderr.write("\n")

        return line


def run(
    scenario: Optional[Scenario] = None,
    out: Optional[PathLike] = None,
    progress: bool = False,
    force: bool = False,
) -> Run:
    """Runs `scenario` (the default one when `None`) to the end of its
    window and returns the `Run`; with `out`, also writes its folder there
    (as `Run.write`). `progress` shows a bar of the steps. Ctrl-C stops it:
    KeyboardInterrupt, nothing written."""
    scenario = scenario or Scenario.default()
    raw = _fairway.run(scenario._raw, _bar(scenario._raw.steps, "steps", progress))
    result = Run(raw, scenario)
    if out is not None:
        result.write(out, force=force)
    return result


def sweep(
    scenario: Scenario,
    threads: Optional[int] = None,
    progress: bool = True,
    out: Optional[PathLike] = None,
    force: bool = False,
) -> SweepResult:
    """Runs the sweep `scenario`'s `[sweep]` table defines (axes and
    replicates) on `threads` threads (one per core when `None`), the same
    numbers as `fairway sweep`. `progress` shows a bar of the runs (a
    notebook bar with tqdm). Ctrl-C stops it between steps:
    KeyboardInterrupt, nothing written."""
    tasks = _fairway.sweep_tasks(scenario._raw)
    raw = _fairway.sweep(scenario._raw, threads or 0, _bar(tasks, "runs", progress))
    result = SweepResult(raw)
    if out is not None:
        result.write(out, force=force)
    return result


def capacity(
    lpp_m: float,
    width_m: float,
    bank_clearance_m: Optional[float] = None,
    speed_kn: Optional[float] = None,
    speed_exponent: float = 0.0,
) -> Dict[str, Any]:
    """Fujii's theory of one case, as `fairway capacity --json` gives it:
    ships of `lpp_m` in a fairway `width_m` wide; eq. 10's basic capacity,
    the close-packing density, strip packing, lanes, in ships/h and per
    km² (`docs/models.md` §1)."""
    return json.loads(
        _fairway.capacity_json(lpp_m, width_m, bank_clearance_m, speed_kn, speed_exponent)
    )


class Observation:
    """`fairway observe` of a track CSV, an AIS file or a run folder:
    `analysis` (dict: the estimate of `r` and `s` with its intervals, the
    pairs, the observation effort, warnings), `density` (the follower
    density in the leader's frame, `density.csv`), `density_map()` as
    arrays, and `write(dir)`."""

    def __init__(self, raw: "_fairway.RawObservation"):
        self._raw = raw
        self.analysis: Dict[str, Any] = json.loads(raw.analysis_json())

    def file(self, name: str) -> bytes:
        """The bytes of the observation folder's `name`."""
        return bytes(self._raw.file(name))

    @property
    def density(self) -> Any:
        """`density.csv`: followers per cell of the leader's bow frame, in
        leader lengths (`xi_lpp` along, `eta_lpp` across)."""
        return _table(self.file("density.csv"))

    def density_map(self):
        """The density as arrays: `(xi_lpp, eta_lpp, counts)`, the cell
        centres along and across (leader lengths, ascending) and the counts
        with one row per `eta` and one column per `xi` (numpy arrays with
        pandas, else lists)."""
        rows = list(csv.DictReader(io.StringIO(self.file("density.csv").decode("utf-8"))))
        xi = sorted({float(r["xi_lpp"]) for r in rows})
        eta = sorted({float(r["eta_lpp"]) for r in rows})
        at = {(float(r["eta_lpp"]), float(r["xi_lpp"])): float(r["count"]) for r in rows}
        counts = [[at.get((e, x), 0.0) for x in xi] for e in eta]
        try:
            import numpy

            return numpy.array(xi), numpy.array(eta), numpy.array(counts)
        except ImportError:
            return xi, eta, counts

    def write(self, dir: PathLike, force: bool = False) -> None:
        """Writes the observation's folder as `fairway observe --out`."""
        _write(self._raw, dir, force)


class Fit:
    """`fairway fit`: a fleet fitted to observed ships, `fleet` (dict:
    the speed regression with its intervals, the length distribution),
    `fleet_toml` (the `[fleet]` table to paste into a scenario), and
    `write(dir)`."""

    def __init__(self, raw: "_fairway.RawFit"):
        self._raw = raw
        self.fleet: Dict[str, Any] = json.loads(raw.fit_json())

    @property
    def fleet_toml(self) -> str:
        """`fleet.toml`: the fitted `[fleet]` table."""
        return bytes(self._raw.file("fleet.toml")).decode("utf-8")

    def write(self, dir: PathLike, force: bool = False) -> None:
        """Writes the fit's folder as `fairway fit --out`."""
        _write(self._raw, dir, force)


def observe(
    path: PathLike,
    seed: int = 1,
    estimator: str = "hole",
    lpp_class: Optional["tuple[float, float]"] = None,
    speed_class: Optional["tuple[float, float]"] = None,
    sample_s: float = 30.0,
    max_gap_s: float = 180.0,
    min_sog_kn: float = 2.0,
    ship_types: Optional[List[str]] = None,
    area: Optional[PathLike] = None,
    out: Optional[PathLike] = None,
    force: bool = False,
) -> Observation:
    """`fairway observe` of the track CSV, AIS file (MarineCadastre, DMA)
    or run folder at `path`: follower pairs in the leader's frame, and the
    estimate of `r` and `s` (`estimator` "hole" or "peaks") with its
    intervals. `lpp_class` and `speed_class` are `(min, max)` (m, kn);
    `sample_s`, `max_gap_s`, `min_sog_kn`, `ship_types` and `area` (a
    GeoJSON polygon file) shape the AIS tracks as the CLI's flags do."""
    raw = _fairway.observe(
        os.fspath(path), seed, estimator, lpp_class, speed_class, sample_s, max_gap_s,
        min_sog_kn, ship_types, None if area is None else os.fspath(area),
    )
    result = Observation(raw)
    if out is not None:
        result.write(out, force=force)
    return result


def fit(
    path: PathLike,
    lpp_class: Optional["tuple[float, float]"] = None,
    sample_s: float = 30.0,
    max_gap_s: float = 180.0,
    min_sog_kn: float = 2.0,
    ship_types: Optional[List[str]] = None,
    area: Optional[PathLike] = None,
    out: Optional[PathLike] = None,
    force: bool = False,
) -> Fit:
    """`fairway fit` of the AIS file or run folder at `path`: the speed
    regression on length and the length distribution of its ships, with
    their intervals, as a `[fleet]` table."""
    raw = _fairway.fit(
        os.fspath(path), lpp_class, sample_s, max_gap_s, min_sog_kn, ship_types,
        None if area is None else os.fspath(area),
    )
    result = Fit(raw)
    if out is not None:
        result.write(out, force=force)
    return result

