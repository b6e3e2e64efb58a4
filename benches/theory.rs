//! Cost of the theoretical yardsticks: one `fairway capacity` case, and the
//! strip-packing search alone at growing widths (its cost is linear in the
//! number of candidate rows, `2h/d`).

use criterion::{Criterion, criterion_group, criterion_main};
use fairway::model::traffic::strip::best_staggered;
use fairway::model::traffic::theory::{CapacityCase, CapacityTheory};
use std::hint::black_box;

fn capacity_case(c: &mut Criterion) {
    c.bench_function("theory/keihin_25m_250m", |b| {
        let case = CapacityCase::new(25.0, 250.0);
        b.iter(|| CapacityTheory::evaluate(black_box(&case)))
    });
}

fn strip_search(c: &mut Criterion) {
    let mut group = c.benchmark_group("strip/best_staggered");
    for band_over_d in [1.0, 10.0, 100.0, 1000.0] {
        group.bench_function(format!("h_over_d_{band_over_d}"), |b| {
            b.iter(|| best_staggered(black_box(band_over_d), black_box(1.0)))
        });
    }
    group.finish();
}

criterion_group!(benches, capacity_case, strip_search);
criterion_main!(benches);
