"""The Python package against the command line: every function, the error
mapping, a run and a sweep bit for bit the CLI's, an interrupted sweep
that leaves nothing behind, and tables without pandas."""

import builtins
import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

import fairway

ROOT = Path(__file__).resolve().parents[2]
TINY_SWEEP = ROOT / "tests" / "fixtures" / "tiny-sweep.toml"


def cli() -> str:
    """The `fairway` binary: `FAIRWAY_BIN`, else the repository's release build."""
    path = os.environ.get("FAIRWAY_BIN", str(ROOT / "target" / "release" / "fairway"))
    if not Path(path).exists():
        pytest.skip(f"no fairway binary at {path}: run `cargo build --release` first")
    return path


def fairway_cli(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    out = subprocess.run([cli(), *args], cwd=cwd, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return out


def test_the_readme_one_liner_prints_the_keihin_flow():
    out = subprocess.run(
        [
            sys.executable,
            "-c",
            "import fairway; print(fairway.run(fairway.Scenario.default()).summary['flow_ships_per_h'])",
        ],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "148.5"


def test_capacity_is_the_clis_json():
    theirs = json.loads(fairway_cli("capacity", "--lpp", "100", "--width", "500", "--json").stdout)
    assert fairway.capacity(lpp_m=100, width_m=500) == theirs
    # With the options the CLI has.
    theirs = json.loads(
        fairway_cli(
            "capacity", "--lpp", "50", "--width", "300", "--speed-kn", "12",
            "--bank-clearance", "40", "--speed-exponent", "0.5", "--json",
        ).stdout
    )
    ours = fairway.capacity(
        lpp_m=50, width_m=300, speed_kn=12, bank_clearance_m=40, speed_exponent=0.5
    )
    assert ours == theirs
    with pytest.raises(ValueError, match="lpp_m 100"):
        fairway.capacity(lpp_m=100, width_m=10)


def test_a_run_from_python_is_the_clis_run_bit_for_bit(tmp_path, monkeypatch):
    # Loaded by the same name as the CLI is given it (the manifest says it).
    monkeypatch.chdir(ROOT)
    scenario = fairway.Scenario.load("scenarios/two-way.toml").set("time.measure_h", 0.5)
    ours = tmp_path / "py"
    run = fairway.run(scenario, out=ours)
    theirs = tmp_path / "cli"
    fairway_cli(
        "run", "scenarios/two-way.toml", "--set", "time.measure_h=0.5", "--out", str(theirs)
    )
    names = sorted(p.name for p in theirs.iterdir())
    assert sorted(p.name for p in ours.iterdir()) == names
    for name in names:
        a, b = (ours / name).read_bytes(), (theirs / name).read_bytes()
        if name == "summary.json":
            a, b = json.loads(a), json.loads(b)
            for s in (a, b):
                s.pop("wall_s")
                for d in s["directions"]:
                    d["summary"].pop("wall_s")
        if name == "manifest.json":
            a, b = json.loads(a), json.loads(b)
        assert a == b, name
    # The tables are the folder's files.
    gates = run.gates
    assert len(gates) == sum(1 for _ in open(theirs / "gates.csv")) - 1
    assert list(gates.columns) == open(theirs / "gates.csv").readline().strip().split(",")
    assert len(run.ships) == run.summary["ships_entered"]
    assert len(run.timeseries) > 0 and len(run.relative_positions) > 0
    assert len(run.meetings) == sum(1 for _ in open(theirs / "meetings.csv")) - 1
    assert repr(run).startswith("<fairway.Run 'two-way'")


def test_scenarios_come_from_files_text_and_dicts_alike():
    path = ROOT / "scenarios" / "keihin-canal.toml"
    text = path.read_text()
    from_file = fairway.Scenario.load(path)
    from_text = fairway.Scenario.from_toml(text)
    as_dict = {
        "name": "keihin-canal",
        "seed": 20261213,
        "fairway": {"width_m": 250.0, "length_m": 5000.0},
        "fleet": {
            "length": {"kind": "fixed", "lpp_m": 25.0},
            "speed": {"kind": "regression", "residual_sd": 0.0},
        },
        "blocking": {"speed_exponent": 0.0},
        "demand": {"kind": "saturated"},
        "entry": {"policy": "earliest"},
        "behaviour": {"lateral_speed_mps": 0.0},
        "time": {"dt_s": 1.0, "warmup_h": 1.0, "measure_h": 2.0},
    }
    from_dict = fairway.Scenario.from_dict(as_dict)
    resolved = from_file.to_dict()
    assert from_text.to_dict() == resolved
    assert from_dict.to_dict() == resolved
    assert fairway.Scenario.default().to_dict() == resolved
    assert from_file.name == "keihin-canal"
    # Lists of tables as lists of dicts.
    crossing = dict(
        as_dict,
        traffic={
            "crossing": [
                {"chainage_m": 2500.0, "lpp_m": 30.0, "speed_kn": 10.0, "headway_s": 900.0}
            ]
        },
    )
    assert fairway.Scenario.from_dict(crossing).to_dict()["crossings"][0]["lpp_m"] == 30.0


def test_set_overrides_as_the_cli_does_and_leaves_the_scenario_alone(tmp_path):
    base = fairway.Scenario.default()
    wide = base.set("fairway.width_m", 400).set("time.measure_h", 0.5)
    assert base.to_dict()["fairway"]["width_m"] == 250.0
    assert wide.to_dict()["fairway"]["width_m"] == 400.0
    assert wide.overrides == ["fairway.width_m=400", "time.measure_h=0.5"]
    poisson = base.set("demand", {"kind": "poisson", "ships_per_h": 30.0})
    assert poisson.to_dict()["demand"] == {"kind": "poisson", "ships_per_h": 30.0}
    same = base.set_toml("demand", '{kind = "poisson", ships_per_h = 30.0}')
    assert same.to_dict() == poisson.to_dict()
    assert "width_m = 400" in wide.to_toml()
    # The CLI's run of the same overrides measures the same.
    theirs = json.loads(
        fairway_cli(
            "run", "--set", "fairway.width_m=400", "--set", "time.measure_h=0.5",
            "--json", "--out", str(tmp_path / "cli"),
        ).stdout
    )
    ours = fairway.run(wide).summary
    for s in (theirs, ours):
        s.pop("wall_s")
    assert ours == theirs


def test_scenario_errors_name_the_key_the_file_and_the_line(tmp_path):
    bad = tmp_path / "bad.toml"
    text = (ROOT / "scenarios" / "keihin-canal.toml").read_text().replace(
        "width_m = 250.0", "width_m = -250.0"
    )
    bad.write_text(text)
    with pytest.raises(fairway.ScenarioError) as e:
        fairway.Scenario.load(bad)
    line = next(i for i, l in enumerate(text.splitlines(), 1) if "width_m = -250.0" in l)
    assert (e.value.key, e.value.file, e.value.line) == ("fairway.width_m", str(bad), line)
    assert "must be above 0" in str(e.value)
    assert isinstance(e.value, ValueError)
    # The same message as the command line's.
    out = subprocess.run([cli(), "run", str(bad)], capture_output=True, text=True)
    assert out.returncode == 2
    assert str(e.value) in out.stderr
    # From --set: line 0, the override named.
    with pytest.raises(fairway.ScenarioError) as e:
        fairway.Scenario.default().set("fairway.width_m", -3)
    assert (e.value.key, e.value.line) == ("fairway.width_m", 0)
    assert "--set fairway.width_m=-3" in str(e.value)
    with pytest.raises(fairway.ScenarioError) as e:
        fairway.Scenario.from_toml("name = 3", name="mine.toml")
    assert e.value.file == "mine.toml"
    with pytest.raises(OSError):
        fairway.Scenario.load(tmp_path / "missing.toml")
    with pytest.raises(TypeError):
        fairway.Scenario.default().set("seed", object())


def test_a_folder_that_is_not_a_runs_is_refused_as_an_output_error(tmp_path):
    (tmp_path / "mine.txt").write_text("my notes")
    run = fairway.run(fairway.Scenario.default().set("time.measure_h", 0.1))
    with pytest.raises(fairway.OutputError, match="mine.txt"):
        run.write(tmp_path)
    assert (tmp_path / "mine.txt").read_text() == "my notes"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mine.txt"]
    # A run's own folder is replaced.
    run.write(tmp_path / "out")
    run.write(tmp_path / "out")
    assert (tmp_path / "out" / "summary.json").exists()


def test_a_sweep_from_python_is_the_clis_sweep_bit_for_bit(tmp_path):
    scenario = fairway.Scenario.load(TINY_SWEEP)
    ours = fairway.sweep(scenario, threads=2, progress=False, out=tmp_path / "py")
    theirs = tmp_path / "cli"
    fairway_cli("sweep", str(TINY_SWEEP), "--out", str(theirs), "--threads", "1")
    for name in ["runs.csv", "summary.csv", "intervals.csv"]:
        assert (tmp_path / "py" / name).read_bytes() == (theirs / name).read_bytes(), name
        assert ours.file(name) == (theirs / name).read_bytes()
    runs = ours.runs
    assert len(runs) == 18
    assert set(runs["entry.policy"]) == {"earliest", "random"}
    assert len(ours.summary) == 6
    with pytest.raises(fairway.ScenarioError, match="no \\[sweep\\] table"):
        fairway.sweep(fairway.Scenario.default(), progress=False)


def test_ctrl_c_stops_a_sweep_and_nothing_is_written(tmp_path):
    # Minutes of work uninterrupted; the interrupt comes after 0.3 s.
    scenario = fairway.Scenario.load(TINY_SWEEP).set("time.measure_h", 400.0)
    out = tmp_path / "out"
    for work in (
        lambda: fairway.sweep(scenario, threads=2, progress=False, out=out),
        lambda: fairway.run(fairway.Scenario.default().set("time.measure_h", 4000.0), out=out),
    ):
        timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
        started = time.monotonic()
        timer.start()
        try:
            with pytest.raises(KeyboardInterrupt):
                work()
        finally:
            timer.cancel()
        # Stopped within a few steps of the interrupt, and nothing written.
        assert time.monotonic() - started < 5.0
        assert not out.exists()


def test_progress_is_reported_and_a_failing_callback_stops_the_run():
    seen = []
    raw = fairway._fairway.run(
        fairway.Scenario.default().set("time.measure_h", 0.5)._raw, seen.append
    )
    assert seen and seen == sorted(seen)
    assert json.loads(raw.summary_json())["flow_ships_per_h"] > 0

    def fail(done):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        fairway._fairway.run(fairway.Scenario.default()._raw, fail)


def test_without_pandas_the_tables_are_dicts_of_columns(monkeypatch):
    real_import = builtins.__import__

    def no_pandas(name, *args, **kwargs):
        if name == "pandas":
            raise ImportError("no pandas here")
        return real_import(name, *args, **kwargs)

    run = fairway.run(fairway.Scenario.default().set("time.measure_h", 0.2))
    monkeypatch.setattr(builtins, "__import__", no_pandas)
    gates = run.gates
    assert isinstance(gates, dict)
    assert list(gates) == ["t_s", "ship_id", "y_m", "lpp_m", "speed_kn"]
    assert all(isinstance(t, float) for t in gates["t_s"])
    assert gates["t_s"] == sorted(gates["t_s"])


def test_pandas_is_imported_only_when_a_table_is_asked_for():
    code = (
        "import sys, fairway; r = fairway.run(fairway.Scenario.default().set('time.measure_h', 0.1));"
        "r.summary; print('pandas' in sys.modules); r.gates; print('pandas' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["False", "True"]


def test_the_width_study_example_plots_the_sweep(tmp_path):
    pytest.importorskip("matplotlib")
    png = tmp_path / "width_study.png"
    out = subprocess.run(
        [sys.executable, str(ROOT / "docs" / "width_study.py"), str(png)],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # Its table: the five widths, each flow below the strip packing.
    rows = [l.split() for l in out.stdout.splitlines()[1:6]]
    assert [float(r[1]) for r in rows] == [1.0, 2.0, 3.0, 5.0, 8.0]
    assert all(0 < float(r[2]) < float(r[4]) for r in rows)


def test_observe_and_fit_are_the_clis(tmp_path):
    runs = tmp_path / "run"
    fairway.run(
        fairway.Scenario.load(ROOT / "scenarios" / "fairway-1km-mixed.toml").set(
            "time.measure_h", 0.5
        ),
        out=runs,
    )
    theirs = json.loads(fairway_cli("observe", str(runs), "--json", "--out", str(tmp_path / "o")).stdout)
    obs = fairway.observe(runs, out=tmp_path / "py-o")
    assert json.loads(json.dumps(obs.analysis, sort_keys=True)) == theirs
    assert obs.file("density.csv") == (tmp_path / "o" / "density.csv").read_bytes()
    xi, eta, counts = obs.density_map()
    assert len(counts) == len(eta) and len(counts[0]) == len(xi)
    total = sum(float(c) for c in obs.density["count"])
    assert abs(sum(sum(row) for row in counts) - total) < 1e-9
    assert (tmp_path / "py-o" / "density.csv").exists()
    theirs = json.loads(fairway_cli("fit", str(runs), "--json").stdout)
    fitted = fairway.fit(runs)
    assert fitted.fleet == theirs
    assert "[fleet]" in fitted.fleet_toml
    with pytest.raises(ValueError, match="estimator"):
        fairway.observe(runs, estimator="guess")
    with pytest.raises(ValueError, match="lpp_class"):
        fairway.observe(runs, lpp_class=(50.0, 10.0))
