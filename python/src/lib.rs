//! `fairway._fairway`: the Rust side of the Python package. It is thin on
//! purpose: scenarios are resolved, runs and sweeps made and their files
//! written by the library exactly as the command line does, and handed to
//! Python as JSON text and CSV bytes, which `fairway/__init__.py` turns into
//! dicts and DataFrames. Long work runs on a thread of its own with the GIL
//! released, while the calling thread watches for Ctrl-C and reports
//! progress.

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::Duration;

use fairway::output::kind::OutputKind;
use fairway::output::run_files::{Manifest, gates_csv, run_files, ships_csv};
use fairway::output::store::{NamedFile, check_target, write_folder};
use fairway::output::sweep_files::sweep_files;
use fairway::scenario::{self, LoadError, Scenario};
use fairway::sim::run::{RunOutput, run_until};
use fairway::sweep::{Sweep, execute};
use pyo3::create_exception;
use pyo3::exceptions::{PyOSError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyBytes;

create_exception!(
    _fairway,
    ScenarioError,
    PyValueError,
    "A scenario the library refuses: `key`, `file`, `line` and `column` say where."
);
create_exception!(
    _fairway,
    OutputError,
    PyOSError,
    "An output folder fairway may not write, or could not."
);

/// A `ScenarioError` with the error's place as attributes.
fn scenario_error(py: Python<'_>, e: &fairway::scenario::ScenarioError) -> PyErr {
    let err = ScenarioError::new_err(e.to_string());
    let value = err.value(py);
    let _ = value.setattr("key", e.key.clone());
    let _ = value.setattr("file", e.source_name.clone());
    let _ = value.setattr("line", e.line);
    let _ = value.setattr("column", e.column);
    err
}

/// A load error as Python sees it: a scenario's fault is a `ScenarioError`
/// with its place; a file that cannot be read an `OSError`.
fn load_error(py: Python<'_>, e: LoadError) -> PyErr {
    match e {
        LoadError::Invalid(s) => scenario_error(py, &s),
        LoadError::Read { .. } => PyOSError::new_err(format!("{e}: {}", error_chain(&e))),
        other => {
            let err = ScenarioError::new_err(other.to_string());
            let value = err.value(py);
            let _ = value.setattr("key", "");
            let _ = value.setattr("file", "");
            let _ = value.setattr("line", 0);
            let _ = value.setattr("column", 0);
            err
        }
    }
}

fn error_chain(e: &dyn std::error::Error) -> String {
    let mut out = Vec::new();
    let mut cause = e.source();
    while let Some(c) = cause {
        out.push(c.to_string());
        cause = c.source();
    }
    out.join(": ")
}

/// A scenario: its text, where it came from, the overrides set on it, and
/// the scenario they resolve to.
#[pyclass(module = "fairway._fairway", frozen)]
#[derive(Clone)]
struct RawScenario {
    source: String,
    text: String,
    sets: Vec<String>,
    resolved: Scenario,
}

#[pymethods]
impl RawScenario {
    /// The scenario in the TOML file at `path` (its side files beside it).
    #[staticmethod]
    fn load(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        let (source, text) = scenario::read(&path).map_err(|e| load_error(py, e))?;
        Self::resolve(py, source, text, Vec::new())
    }

    /// The scenario in `text`, named `name` in messages. A scenario given as
    /// text reads no side files.
    #[staticmethod]
    fn from_toml(py: Python<'_>, text: String, name: String) -> PyResult<Self> {
        let resolved =
            fairway::scenario::resolve::parse(&name, &text).map_err(|e| scenario_error(py, &e))?;
        Ok(Self {
            source: name,
            text,
            sets: Vec::new(),
            resolved,
        })
    }

    /// The built-in default scenario (the Keihin canal).
    #[staticmethod]
    fn default(py: Python<'_>) -> PyResult<Self> {
        Self::resolve(
            py,
            scenario::DEFAULT_SCENARIO_SOURCE.to_string(),
            scenario::DEFAULT_SCENARIO_TOML.to_string(),
            Vec::new(),
        )
    }

    /// This scenario with `key=value` set (`value` in TOML), validated as
    /// `--set` is.
    fn set(&self, py: Python<'_>, assignment: String) -> PyResult<Self> {
        let mut sets = self.sets.clone();
        sets.push(assignment);
        Self::resolve(py, self.source.clone(), self.text.clone(), sets)
    }

    /// The scenario's text with its overrides applied.
    fn to_toml(&self) -> PyResult<String> {
        fairway::scenario::overrides::apply(&self.text, &self.sets)
            .map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// The resolved scenario as JSON (what a run's manifest holds).
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.resolved).map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// Its name.
    #[getter]
    fn name(&self) -> String {
        self.resolved.name.clone()
    }

    /// Its source: the file, or the name given to its text.
    #[getter]
    fn source(&self) -> String {
        self.source.clone()
    }

    /// The overrides set on it, as `key=value`.
    #[getter]
    fn sets(&self) -> Vec<String> {
        self.sets.clone()
    }

    /// Steps in the whole run.
    #[getter]
    fn steps(&self) -> u64 {
        self.resolved.steps()
    }
}

impl RawScenario {
    fn resolve(py: Python<'_>, source: String, text: String, sets: Vec<String>) -> PyResult<Self> {
        let resolved = scenario::load_text(&source, &text, &sets).map_err(|e| load_error(py, e))?;
        Ok(Self {
            source,
            text,
            sets,
            resolved,
        })
    }
}

/// Runs `work` on a thread of its own, the GIL released, while this thread
/// checks for signals (Ctrl-C) and calls `progress(done)` with the counter
/// `work` keeps, every 100 ms, and takes the result the moment it is there.
/// A signal stops the work (it sees the flag it is given) and is raised
/// once it has stopped; its result is dropped.
fn interruptible<T: Send>(
    py: Python<'_>,
    progress: Option<&Bound<'_, PyAny>>,
    work: impl FnOnce(&AtomicBool, &AtomicU64) -> T + Send,
) -> PyResult<T> {
    let stop = AtomicBool::new(false);
    let done = AtomicU64::new(0);
    let (sender, receiver) = std::sync::mpsc::channel();
    // Locked only by this thread: the lock makes it shareable with the
    // GIL released.
    let receiver = std::sync::Mutex::new(receiver);
    std::thread::scope(|scope| {
        let worker = scope.spawn(|| {
            let _ = sender.send(work(&stop, &done));
        });
        let halt = |e: PyErr| {
            stop.store(true, Ordering::SeqCst);
            let _ = py.detach(|| worker.join());
            Err(e)
        };
        let mut reported = u64::MAX;
        loop {
            let waited = py.detach(|| {
                let receiver = receiver.lock().expect("only this thread locks it");
                receiver.recv_timeout(Duration::from_millis(100))
            });
            match waited {
                Ok(result) => {
                    if let Some(callback) = progress {
                        callback.call1((done.load(Ordering::SeqCst),))?;
                    }
                    return Ok(result);
                }
                Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => {
                    return Err(PyValueError::new_err("the run panicked"));
                }
                Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {}
            }
            if let Err(e) = py.check_signals() {
                return halt(e);
            }
            let now = done.load(Ordering::SeqCst);
            if let Some(callback) = progress
                && now != reported
            {
                reported = now;
                if let Err(e) = callback.call1((now,)) {
                    return halt(e);
                }
            }
        }
    })
}

/// A finished run and what it writes.
#[pyclass(module = "fairway._fairway", frozen)]
struct RawRun {
    scenario: RawScenario,
    out: RunOutput,
}

#[pymethods]
impl RawRun {
    /// `summary.json`'s text.
    fn summary_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.out.summary).map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// The CSV of `table` (`gates`, `ships`, `timeseries`,
    /// `relative_positions`, `meetings`, `crossings`), as the run's folder
    /// has it.
    fn table_csv<'py>(&self, py: Python<'py>, table: &str) -> PyResult<Bound<'py, PyBytes>> {
        use fairway::columns::csv_bytes;
        let out = &self.out;
        let bytes = match table {
            "gates" => gates_csv(out),
            "ships" => ships_csv(out),
            "timeseries" => csv_bytes(&out.timeseries),
            "relative_positions" => csv_bytes(&out.relative_positions),
            "meetings" => csv_bytes(&out.encounters),
            "crossings" => csv_bytes(&out.ferry_crossings),
            other => {
                return Err(PyValueError::new_err(format!(
                    "no table `{other}`: the tables are gates, ships, timeseries, \
                     relative_positions, meetings and crossings"
                )));
            }
        }
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
        Ok(PyBytes::new(py, &bytes))
    }

    /// Writes the run's folder at `dir` under the command line's rule (it
    /// replaces only a folder of a run's own files unless `force`); returns
    /// what it says it replaced, if anything.
    fn write(&self, py: Python<'_>, dir: PathBuf, force: bool) -> PyResult<Option<String>> {
        let s = &self.scenario;
        let files: Vec<NamedFile> = {
            let manifest = Manifest::new(&s.resolved, &s.source, &s.sets);
            run_files(&s.resolved, &self.out, &manifest, None)
                .map_err(|e| OutputError::new_err(e.to_string()))?
        };
        write_named(py, &dir, OutputKind::Run, &files, force)
    }
}

/// Runs `scenario`, calling `progress(steps_done)` as it goes; Ctrl-C
/// stops it (`KeyboardInterrupt`, nothing kept).
#[pyfunction]
#[pyo3(signature = (scenario, progress=None))]
fn run(
    py: Python<'_>,
    scenario: &RawScenario,
    progress: Option<Bound<'_, PyAny>>,
) -> PyResult<RawRun> {
    let resolved = &scenario.resolved;
    scenario::check_work(
        &format!("run {}", resolved.name),
        resolved.ship_updates_estimate(),
        false,
    )
    .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let out = interruptible(py, progress.as_ref(), |stop, done| {
        run_until(
            resolved,
            None,
            &mut |steps, _| done.store(steps, Ordering::SeqCst),
            &|| stop.load(Ordering::SeqCst),
        )
    })?;
    let (out, _) = out.ok_or_else(|| PyValueError::new_err("the run was stopped"))?;
    Ok(RawRun {
        scenario: scenario.clone(),
        out,
    })
}

/// A finished sweep's files.
#[pyclass(module = "fairway._fairway", frozen)]
struct RawSweep {
    files: Vec<NamedFile>,
}

#[pymethods]
impl RawSweep {
    /// The bytes of the sweep folder's `name` (`runs.csv`, `summary.csv`,
    /// …).
    fn file<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyBytes>> {
        named(py, &self.files, name)
    }

    /// Writes the sweep's folder at `dir` under the command line's rule.
    fn write(&self, py: Python<'_>, dir: PathBuf, force: bool) -> PyResult<Option<String>> {
        write_named(py, &dir, OutputKind::Sweep, &self.files, force)
    }
}

/// The number of tasks of the sweep `scenario` defines (its `[sweep]`
/// table).
#[pyfunction]
fn sweep_tasks(py: Python<'_>, scenario: &RawScenario) -> PyResult<u64> {
    Ok(load_sweep(py, scenario)?.tasks().len() as u64)
}

fn load_sweep(py: Python<'_>, scenario: &RawScenario) -> PyResult<Sweep> {
    let text = fairway::scenario::overrides::apply(&scenario.text, &scenario.sets)
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    Sweep::load(&scenario.source, &text).map_err(|e| match e {
        fairway::sweep::grid::SweepError::Scenario(s) => scenario_error(py, &s),
        other => {
            let err = ScenarioError::new_err(other.to_string());
            let _ = err.value(py).setattr("key", "sweep");
            let _ = err.value(py).setattr("file", scenario.source.clone());
            let _ = err.value(py).setattr("line", 0);
            let _ = err.value(py).setattr("column", 0);
            err
        }
    })
}

/// Runs the sweep `scenario` defines on `threads` threads (0: one per
/// core), calling `progress(runs_done)`; Ctrl-C stops it between steps
/// (`KeyboardInterrupt`, nothing kept).
#[pyfunction]
#[pyo3(signature = (scenario, threads=0, progress=None))]
fn sweep(
    py: Python<'_>,
    scenario: &RawScenario,
    threads: usize,
    progress: Option<Bound<'_, PyAny>>,
) -> PyResult<RawSweep> {
    let sweep = load_sweep(py, scenario)?;
    scenario::check_work(
        &format!("sweep {}", sweep.base.name),
        sweep.ship_updates_estimate(),
        false,
    )
    .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let tasks = sweep.tasks();
    let records = interruptible(py, progress.as_ref(), |stop, done| {
        execute::run_tasks_until(
            &sweep,
            &tasks,
            threads,
            &|| {
                done.fetch_add(1, Ordering::SeqCst);
            },
            &|| stop.load(Ordering::SeqCst),
        )
    })?
    .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let records = records.ok_or_else(|| PyValueError::new_err("the sweep was stopped"))?;
    let (files, _) =
        sweep_files(&sweep, &records, 1).map_err(|e| OutputError::new_err(e.to_string()))?;
    Ok(RawSweep { files })
}

/// The AIS options of `observe` and `fit`, as the command line's flags.
#[allow(clippy::too_many_arguments)]
fn ais_options(
    sample_s: f64,
    max_gap_s: f64,
    min_sog_kn: f64,
    ship_types: Option<Vec<String>>,
    area: Option<PathBuf>,
) -> PyResult<fairway::observe::resample::AisOptions> {
    use fairway::model::domain;
    for (name, value, bounds) in [
        ("sample_s", sample_s, domain::AIS_SAMPLE_S),
        ("max_gap_s", max_gap_s, domain::AIS_MAX_GAP_S),
        ("min_sog_kn", min_sog_kn, domain::AIS_MIN_SOG_KN),
    ] {
        bounds
            .check(value)
            .map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?;
    }
    let ship_types = ship_types
        .map(|types| {
            types
                .iter()
                .map(|t| t.parse::<fairway::observe::ais::ShipType>())
                .collect::<Result<Vec<_>, _>>()
        })
        .transpose()
        .map_err(|e| PyValueError::new_err(format!("ship_types: {e}")))?;
    let area = match area {
        None => None,
        Some(path) => {
            let shown = path.display().to_string();
            let size = std::fs::metadata(&path)
                .map_err(|e| PyOSError::new_err(format!("cannot read {shown}: {e}")))?
                .len();
            if size > fairway::geometry::lonlat::MAX_BYTES {
                return Err(PyValueError::new_err(format!(
                    "{shown}: {size} bytes, more than the {} an area may have",
                    fairway::geometry::lonlat::MAX_BYTES
                )));
            }
            let text = std::fs::read_to_string(&path)
                .map_err(|e| PyOSError::new_err(format!("cannot read {shown}: {e}")))?;
            Some(
                fairway::geometry::lonlat::read_area(&text)
                    .map_err(|e| PyValueError::new_err(format!("{shown}: {e}")))?,
            )
        }
    };
    Ok(fairway::observe::resample::AisOptions {
        sample_s,
        max_gap_s,
        area,
        min_sog_kn,
        lpp_class: None,
        ship_types,
    })
}

fn class(name: &str, range: Option<(f64, f64)>) -> PyResult<Option<fairway::observe::Class>> {
    range
        .map(|(lo, hi)| {
            format!("{lo}:{hi}")
                .parse::<fairway::observe::Class>()
                .map_err(|e| PyValueError::new_err(format!("{name}: {e}")))
        })
        .transpose()
}

/// An observation's analysis and the files of its folder.
#[pyclass(module = "fairway._fairway", frozen)]
struct RawObservation {
    json: String,
    files: Vec<NamedFile>,
}

#[pymethods]
impl RawObservation {
    /// The analysis as `fairway observe --json` prints it.
    fn analysis_json(&self) -> String {
        self.json.clone()
    }

    /// The bytes of the folder's `name` (`density.csv`, `ships.csv`, …).
    fn file<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyBytes>> {
        named(py, &self.files, name)
    }

    /// Writes the folder at `dir` under the command line's rule.
    fn write(&self, py: Python<'_>, dir: PathBuf, force: bool) -> PyResult<Option<String>> {
        write_named(py, &dir, OutputKind::Observe, &self.files, force)
    }
}

fn named<'py>(py: Python<'py>, files: &[NamedFile], name: &str) -> PyResult<Bound<'py, PyBytes>> {
    files
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, bytes)| PyBytes::new(py, bytes))
        .ok_or_else(|| PyValueError::new_err(format!("the folder has no `{name}`")))
}

fn write_named(
    py: Python<'_>,
    dir: &std::path::Path,
    kind: OutputKind,
    files: &[NamedFile],
    force: bool,
) -> PyResult<Option<String>> {
    py.detach(|| {
        check_target(dir, kind, force)?;
        write_folder(dir, kind, files, force)
    })
    .map(|replaced| replaced.note(dir))
    .map_err(|e| OutputError::new_err(e.to_string()))
}

/// `fairway observe` of the track CSV, AIS file or run folder at `path`.
#[pyfunction]
#[pyo3(signature = (path, seed=1, estimator="hole", lpp_class=None, speed_class=None,
    sample_s=30.0, max_gap_s=180.0, min_sog_kn=2.0, ship_types=None, area=None))]
#[allow(clippy::too_many_arguments)]
fn observe(
    py: Python<'_>,
    path: PathBuf,
    seed: u64,
    estimator: &str,
    lpp_class: Option<(f64, f64)>,
    speed_class: Option<(f64, f64)>,
    sample_s: f64,
    max_gap_s: f64,
    min_sog_kn: f64,
    ship_types: Option<Vec<String>>,
    area: Option<PathBuf>,
) -> PyResult<RawObservation> {
    use fairway::observe::analysis::{AnalysisOptions, analyse};
    use fairway::observe::estimate::Estimator;
    let estimator = <Estimator as clap::ValueEnum>::from_str(estimator, true)
        .map_err(|e| PyValueError::new_err(format!("estimator: {e}")))?;
    let options = AnalysisOptions {
        lpp_class: class("lpp_class", lpp_class)?,
        speed_class: class("speed_class", speed_class)?,
        estimator,
        seed,
        ais: ais_options(sample_s, max_gap_s, min_sog_kn, ship_types, area)?,
    };
    let analysis = interruptible(py, None, |_, _| analyse(&path, &options, &mut |_, _| {}))?
        .map_err(|e| PyValueError::new_err(format!("{e}")))?;
    let input = path.display().to_string();
    let files = fairway::output::observe_files::observe_files(&analysis, &input, seed)
        .map_err(|e| OutputError::new_err(e.to_string()))?;
    let value =
        serde_json::to_value(&analysis).map_err(|e| PyValueError::new_err(e.to_string()))?;
    Ok(RawObservation {
        json: value.to_string(),
        files,
    })
}

/// A fleet fitted to observed ships, and the files of its folder.
#[pyclass(module = "fairway._fairway", frozen)]
struct RawFit {
    json: String,
    files: Vec<NamedFile>,
}

#[pymethods]
impl RawFit {
    /// The fit as `fairway fit --json` prints it.
    fn fit_json(&self) -> String {
        self.json.clone()
    }

    /// The bytes of the folder's `name` (`fleet.toml`, `fit.json`).
    fn file<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyBytes>> {
        named(py, &self.files, name)
    }

    /// Writes the folder at `dir` under the command line's rule.
    fn write(&self, py: Python<'_>, dir: PathBuf, force: bool) -> PyResult<Option<String>> {
        write_named(py, &dir, OutputKind::Fit, &self.files, force)
    }
}

/// `fairway fit` of the AIS file or run folder at `path`.
#[pyfunction]
#[pyo3(signature = (path, lpp_class=None, sample_s=30.0, max_gap_s=180.0, min_sog_kn=2.0,
    ship_types=None, area=None))]
#[allow(clippy::too_many_arguments)]
fn fit(
    py: Python<'_>,
    path: PathBuf,
    lpp_class: Option<(f64, f64)>,
    sample_s: f64,
    max_gap_s: f64,
    min_sog_kn: f64,
    ship_types: Option<Vec<String>>,
    area: Option<PathBuf>,
) -> PyResult<RawFit> {
    use fairway::observe::analysis::read_ships;
    let mut options = ais_options(sample_s, max_gap_s, min_sog_kn, ship_types, area)?;
    let lpp_class = class("lpp_class", lpp_class)?;
    options.lpp_class = lpp_class;
    let mut ships = interruptible(py, None, |_, _| read_ships(&path, &options, &mut |_, _| {}))?
        .map_err(|e| PyValueError::new_err(format!("{e}")))?;
    if let Some(class) = lpp_class {
        ships.retain(|s| class.contains(s.lpp_m));
    }
    let input = path.display().to_string();
    let fleet = fairway::observe::fit::fit(&ships, &input)
        .map_err(|e| PyValueError::new_err(format!("{input}: {e}")))?;
    let files = fairway::output::fit_files::fit_files(&fleet, &input)
        .map_err(|e| OutputError::new_err(e.to_string()))?;
    let json = serde_json::to_string(&fleet).map_err(|e| PyValueError::new_err(e.to_string()))?;
    Ok(RawFit { json, files })
}

/// Fujii's theory of one case as JSON, as `fairway capacity --json` prints
/// it.
#[pyfunction]
#[pyo3(signature = (lpp_m, width_m, bank_clearance_m=None, speed_kn=None, speed_exponent=0.0))]
fn capacity_json(
    lpp_m: f64,
    width_m: f64,
    bank_clearance_m: Option<f64>,
    speed_kn: Option<f64>,
    speed_exponent: f64,
) -> PyResult<String> {
    use fairway::model::traffic::blocking::BlockingParams;
    use fairway::model::traffic::theory::{CapacityCase, CapacityTheory};
    let case = CapacityCase {
        lpp_m,
        width_m,
        bank_clearance_m,
        speed_kn,
        blocking: BlockingParams {
            speed_exponent,
            ..BlockingParams::default()
        },
    };
    let theory = CapacityTheory::evaluate(&case)
        .map_err(|e| PyValueError::new_err(format!("lpp_m {lpp_m}, width_m {width_m}: {e}")))?;
    serde_json::to_string(&theory).map_err(|e| PyValueError::new_err(e.to_string()))
}

/// The library's version.
#[pyfunction]
fn version() -> &'static str {
    env!("CARGO_PKG_VERSION")
}

#[pymodule]
fn _fairway(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<RawScenario>()?;
    m.add_class::<RawRun>()?;
    m.add_class::<RawSweep>()?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(sweep, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_tasks, m)?)?;
    m.add_function(wrap_pyfunction!(capacity_json, m)?)?;
    m.add_function(wrap_pyfunction!(observe, m)?)?;
    m.add_function(wrap_pyfunction!(fit, m)?)?;
    m.add_class::<RawObservation>()?;
    m.add_class::<RawFit>()?;
    m.add_function(wrap_pyfunction!(version, m)?)?;
    m.add("ScenarioError", m.py().get_type::<ScenarioError>())?;
    m.add("OutputError", m.py().get_type::<OutputError>())?;
    Ok(())
}
