//! Engine cost on one thread: one step of saturated fairways with
//! about 100, 1 000, 10 000 and 100 000 ships present, and of 20 km long
//! saturated fairways 1, 2, 5 and 10 km wide, the blocking test
//! (analytic fast path against the parry query), a full Keihin run, full
//! runs of the 20 km fairways 1 and 10 km wide, and a step of a fairway
//! with a bend against the same fairway straight.
//! Throughput is in ship-updates (ship-steps), so criterion's "elem/s" is
//! ship-updates per second.

use criterion::measurement::WallTime;
use criterion::{
    BatchSize, BenchmarkGroup, Criterion, Throughput, criterion_group, criterion_main,
};
use fairway::blocking::rule::PlacedArea;
use fairway::blocking::shapes::{HALF_ELLIPSE_EDGES, half_ellipse_polygon};
use fairway::scenario::{
    DEFAULT_SCENARIO_SOURCE, DEFAULT_SCENARIO_TOML, Scenario, overrides, resolve,
};
use fairway::sim::engine::Simulation;

mod common;
use common::{lattice_scenario, lattice_started};
use parry2d::math::{Pose, Vector};
use parry2d::query::PointQuery;
use std::hint::black_box;

/// A fairway of 25 m ships (`s` = 110.8 m, so `W/s` rows), long enough
/// for `ships` ships, warm-started on the strip lattice and stepped until it
/// has settled. 1 km wide up to 10 000 ships; wider beyond, so that the
/// length stays inside the 1 000 km a scenario allows.
fn saturated(ships: u64) -> Simulation {
    let width_m: f64 = if ships > 10_000 { 4000.0 } else { 1000.0 };
    let rows = (width_m / 110.8).floor();
    lattice_started(width_m, ships as f64 * 201.4 / rows, 20)
}

/// A saturated fairway 20 km long and `width_m` wide, of 25 m ships,
/// warm-started on the strip lattice and stepped until its entrance has
/// filled: the cost per ship-update against the width (entry searches grow
/// with the number of ships abreast at the entrance).
fn saturated_wide(width_m: f64) -> Simulation {
    lattice_started(width_m, 20_000.0, 200)
}

fn steps_by_width(c: &mut Criterion) {
    let mut group = c.benchmark_group("engine/step_20km_by_width");
    group.sample_size(20);
    for width_km in [1, 2, 5, 10] {
        let mut sim = saturated_wide(width_km as f64 * 1000.0);
        let present = sim.ships().len() as u64;
        group.throughput(Throughput::Elements(present));
        group.bench_function(format!("{width_km}km_{present}_ships"), |b| {
            b.iter(|| sim.step())
        });
    }
    group.finish();
}

fn steps(c: &mut Criterion) {
    let mut group = c.benchmark_group("engine/step_saturated");
    group.sample_size(20);
    for ships in [100, 1_000, 10_000, 100_000] {
        let mut sim = saturated(ships);
        let present = sim.ships().len() as u64;
        group.throughput(Throughput::Elements(present));
        group.bench_function(format!("{present}_ships"), |b| b.iter(|| sim.step()));
    }
    group.finish();
}

fn blocking_test(c: &mut Criterion) {
    let area = PlacedArea {
        x_m: 0.0,
        y_m: 0.0,
        r_m: 201.4,
        s_m: 110.8,
    };
    let polygon = half_ellipse_polygon(area.r_m, area.s_m, HALF_ELLIPSE_EDGES);
    let pose = Pose::identity();
    let points: Vec<(f64, f64)> = (0..1024)
        .map(|k| {
            let t = k as f64 * 0.618_034;
            (-250.0 * t.fract(), 130.0 * (2.0 * (t * 7.0).fract() - 1.0))
        })
        .collect();
    let mut group = c.benchmark_group("blocking/point_in_area");
    group.throughput(Throughput::Elements(points.len() as u64));
    group.bench_function("analytic", |b| {
        b.iter(|| {
            points
                .iter()
                .filter(|(x, y)| area.contains(black_box(*x), black_box(*y)))
                .count()
        })
    });
    group.bench_function("parry_polygon", |b| {
        b.iter(|| {
            points
                .iter()
                .filter(|(x, y)| polygon.contains_point(&pose, Vector::new(*x as f32, *y as f32)))
                .count()
        })
    });
    group.finish();
}

/// Whole runs of the 20 km long saturated fairways 1 and 10 km wide,
/// warm-started on the strip lattice, for 1 h with the window open for the
/// last 45 min: the step with everything a run measures in its window
/// (the relative positions among it), per ship-update.
fn full_runs_by_width(c: &mut Criterion) {
    let mut group = c.benchmark_group("engine/full_run_20km_by_width");
    group.sample_size(10);
    for width_km in [1, 10] {
        let sets = [
            "time.warmup_h=0.25".to_string(),
            "time.measure_h=0.75".into(),
        ];
        let scenario = lattice_scenario(width_km as f64 * 1000.0, 20_000.0, &sets);
        bench_full_run(&mut group, &format!("{width_km}km"), &scenario);
    }
    group.finish();
}

/// One whole run of `scenario` as bench `name`, its throughput the run's
/// ship-updates.
fn bench_full_run(group: &mut BenchmarkGroup<'_, WallTime>, name: &str, scenario: &Scenario) {
    let updates = fairway::sim::run::run(scenario, &mut |_, _| {})
        .summary
        .ship_updates;
    group.throughput(Throughput::Elements(updates));
    group.bench_function(name, |b| {
        b.iter_batched(
            || scenario.clone(),
            |s| fairway::sim::run::run(&s, &mut |_, _| {}),
            BatchSize::SmallInput,
        )
    });
}

fn keihin_run(c: &mut Criterion) {
    let scenario = resolve::parse(DEFAULT_SCENARIO_SOURCE, DEFAULT_SCENARIO_TOML).unwrap();
    let mut group = c.benchmark_group("engine/keihin_full_run");
    group.sample_size(10);
    bench_full_run(&mut group, "earliest", &scenario);
    group.finish();
}

/// A 250 m fairway of 25 m ships, straight or with a 30° bend, saturated
/// and settled: what the plane checks of a bend cost per ship-update.
fn bend_vs_straight(c: &mut Criterion) {
    let mut group = c.benchmark_group("engine/step_250m_bend_vs_straight");
    group.sample_size(20);
    let bend = [
        "fairway.centreline_m=[[0.0, 0.0], [6000.0, 0.0], [11196.152, 3000.0]]",
        "fairway.bend_radius_m=2014",
    ];
    let cases: [(&str, &[&str]); 2] = [
        ("straight", &["fairway.length_m=11975"]),
        ("bend_R2014", &bend),
    ];
    for (name, path) in cases {
        let mut sets: Vec<String> = path.iter().map(|s| s.to_string()).collect();
        sets.push("time.dt_s=2.0".into());
        // A centreline replaces the straight fairway's length.
        let base = if name == "straight" {
            DEFAULT_SCENARIO_TOML.to_string()
        } else {
            DEFAULT_SCENARIO_TOML.replace("length_m = 5000.0\n", "")
        };
        let text = overrides::apply(&base, &sets).unwrap();
        let scenario = resolve::parse("bench", &text).unwrap();
        let mut sim = Simulation::new(&scenario);
        for _ in 0..5000 {
            sim.step();
        }
        group.throughput(Throughput::Elements(sim.ships().len() as u64));
        group.bench_function(format!("{name}_{}_ships", sim.ships().len()), |b| {
            b.iter(|| sim.step())
        });
    }
    group.finish();
}

criterion_group!(
    benches,
    steps,
    steps_by_width,
    blocking_test,
    keihin_run,
    full_runs_by_width,
    bend_vs_straight
);
criterion_main!(benches);
