//! Engine cost on one thread: one step of saturated fairways with
//! about 100, 1 000, 10 000 and 100 000 ships present, the blocking test
//! (analytic fast path against the parry query), and a full Keihin run.
//! Throughput is in ship-updates (ship-steps), so criterion's "elem/s" is
//! ship-updates per second.

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use fairway::blocking::rule::PlacedArea;
use fairway::blocking::shapes::{HALF_ELLIPSE_EDGES, half_ellipse_polygon};
use fairway::scenario::{DEFAULT_SCENARIO_SOURCE, DEFAULT_SCENARIO_TOML, overrides, resolve};
use fairway::sim::engine::Simulation;
use parry2d::math::{Pose, Vector};
use parry2d::query::PointQuery;
use std::hint::black_box;

/// A 1 km fairway of 25 m ships (10 rows), long enough for `ships` ships,
/// warm-started on the strip lattice and stepped until it has settled.
fn saturated(ships: u64) -> Simulation {
    let length_m = ships as f64 * 201.4 / 10.0;
    let text = overrides::apply(
        DEFAULT_SCENARIO_TOML,
        &[
            "fairway.width_m=1000".into(),
            format!("fairway.length_m={length_m:.0}"),
            "time.initial=\"lattice\"".into(),
        ],
    )
    .unwrap();
    let scenario = resolve::parse("bench", &text).unwrap();
    let mut sim = Simulation::new(&scenario);
    for _ in 0..20 {
        sim.step();
    }
    sim
}

fn steps(c: &mut Criterion) {
    let mut group = c.benchmark_group("engine/step_saturated_1km");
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

fn keihin_run(c: &mut Criterion) {
    let scenario = resolve::parse(DEFAULT_SCENARIO_SOURCE, DEFAULT_SCENARIO_TOML).unwrap();
    let updates = fairway::sim::run::run(&scenario, &mut |_, _| {})
        .summary
        .ship_updates;
    let mut group = c.benchmark_group("engine/keihin_full_run");
    group.throughput(Throughput::Elements(updates));
    group.sample_size(10);
    group.bench_function("earliest", |b| {
        b.iter_batched(
            || scenario.clone(),
            |s| fairway::sim::run::run(&s, &mut |_, _| {}),
            BatchSize::SmallInput,
        )
    });
    group.finish();
}

criterion_group!(benches, steps, blocking_test, keihin_run);
criterion_main!(benches);
