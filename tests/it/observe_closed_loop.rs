//! The closed loop of observation: simulate with a known, non-default blocking
//! area and behaviour that spreads followers over the boundary (random entry
//! with overtaking), estimate the area back from the relative positions, and
//! recover it.

use fairway::observe::Pair;
use fairway::observe::estimate::estimate;
use fairway::scenario::{DEFAULT_SCENARIO_TOML, overrides, resolve};

#[test]
fn r_and_s_are_recovered_from_simulated_traffic() {
    let text = overrides::apply(
        DEFAULT_SCENARIO_TOML,
        &[
            "blocking.r_scale=1.3".into(),
            "fairway.width_m=600".into(),
            "fairway.length_m=8000".into(),
            "entry.policy=\"random\"".into(),
            "fleet.speed.residual_sd=0.063".into(),
            "behaviour.lateral_speed_mps=0.2".into(),
            "time.measure_h=1.0".into(),
            "measure.relative_sample_s=30".into(),
        ],
    )
    .unwrap();
    let scenario = resolve::parse("closed-loop", &text).unwrap();
    let out = fairway::sim::run::run(&scenario, &mut |_, _| {});
    let pairs: Vec<Pair> = out
        .relative_positions
        .iter()
        .map(|r| Pair {
            xi_m: r.xi_m,
            eta_m: r.eta_m,
            follower_lpp_m: r.follower_lpp_m,
            leader_lpp_m: r.leader_lpp_m,
            follower_speed_kn: f64::NAN,
            leader_speed_kn: f64::NAN,
            t_s: r.t_s,
        })
        .collect();
    let truth = scenario.reference.area;
    // r = 1.3 · 201.40 = 261.8 m, s = 144.0 m.
    assert!((truth.r_m - 261.8).abs() < 0.1 && (truth.s_m - 144.0).abs() < 0.1);
    let e = estimate(&pairs, 7).expect("enough pairs");
    assert!(e.pairs > 1000, "{} pairs", e.pairs);
    // Stated tolerance: 3 % on both semi-axes.
    assert!(
        (e.r_m.estimate / truth.r_m - 1.0).abs() < 0.03,
        "r {} vs {}",
        e.r_m.estimate,
        truth.r_m
    );
    assert!(
        (e.s_m.estimate / truth.s_m - 1.0).abs() < 0.03,
        "s {} vs {}",
        e.s_m.estimate,
        truth.s_m
    );
    assert!(e.r_m.ci_low <= e.r_m.ci_high && e.s_m.ci_low <= e.s_m.ci_high);
    assert!(e.warnings.is_empty());
}
