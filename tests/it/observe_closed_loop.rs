//! The closed loop of observation: simulate with a known, non-default blocking
//! area and behaviour that spreads followers over the boundary (random entry
//! with overtaking), estimate the area back from the relative positions, and
//! recover it; and the error of both estimators against the number of pairs.

use fairway::observe::Pair;
use fairway::observe::estimate::{Estimator, estimate};
use fairway::scenario::{DEFAULT_SCENARIO_TOML, overrides, resolve};
use rand::SeedableRng;
use rand::seq::SliceRandom;
use rand_chacha::ChaCha8Rng;

/// The run's pairs and the true `(r, s)`, m.
fn simulated_pairs(measure_h: f64) -> (Vec<Pair>, (f64, f64)) {
    let text = overrides::apply(
        DEFAULT_SCENARIO_TOML,
        &[
            "blocking.r_scale=1.3".into(),
            "fairway.width_m=600".into(),
            "fairway.length_m=8000".into(),
            "entry.policy=\"random\"".into(),
            "fleet.speed.residual_sd=0.063".into(),
            "behaviour.lateral_speed_mps=0.2".into(),
            format!("time.measure_h={measure_h}"),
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
    (pairs, (truth.r_m, truth.s_m))
}

#[test]
fn r_and_s_are_recovered_from_simulated_traffic() {
    let (pairs, (r_true, s_true)) = simulated_pairs(1.0);
    // r = 1.3 · 201.40 = 261.8 m, s = 144.0 m.
    assert!((r_true - 261.8).abs() < 0.1 && (s_true - 144.0).abs() < 0.1);
    for estimator in [Estimator::Peaks, Estimator::Hole] {
        let e = estimate(&pairs, estimator, 7).expect("enough pairs");
        assert!(e.pairs > 1000, "{} pairs", e.pairs);
        if estimator == Estimator::Hole {
            // Followers on the edge to the metre: the hole finds it to 0.5 %
            // (measured 0.0 %; the search's coarsest grid is 5.6 %).
            assert!((e.r_m.estimate / r_true - 1.0).abs() < 0.005, "{e:?}");
            assert!((e.s_m.estimate / s_true - 1.0).abs() < 0.005, "{e:?}");
        }
        // Stated tolerance: 3 % on both semi-axes.
        assert!(
            (e.r_m.estimate / r_true - 1.0).abs() < 0.03,
            "{estimator:?}: r {} vs {r_true}",
            e.r_m.estimate,
        );
        assert!(
            (e.s_m.estimate / s_true - 1.0).abs() < 0.03,
            "{estimator:?}: s {} vs {s_true}",
            e.s_m.estimate,
        );
        assert!(
            e.r_m.ci_low <= e.r_m.estimate && e.r_m.estimate <= e.r_m.ci_high,
            "{e:?}"
        );
        assert!(
            e.s_m.ci_low <= e.s_m.estimate && e.s_m.estimate <= e.s_m.ci_high,
            "{e:?}"
        );
        assert!(e.warnings.is_empty());
        // The peaks of the along-course density lie behind the leader, in
        // metres, near the boundary.
        assert!(!e.peaks_m.is_empty());
        for &(xi, eta) in &e.peaks_m {
            let rho = ((xi / r_true).powi(2) + (eta / s_true).powi(2)).sqrt();
            assert!(xi < 0.0 && (0.8..1.3).contains(&rho), "{xi} {eta}: {rho}");
        }
    }
}

/// Root-mean-square relative errors of `r` and `s` over `draws` random
/// subsets of `n` pairs, and how many subsets gave no estimate.
fn error_at(
    pool: &[Pair],
    n: usize,
    draws: u64,
    estimator: Estimator,
    truth: (f64, f64),
) -> (f64, f64, u64) {
    let (mut sr, mut ss, mut none) = (0.0, 0.0, 0);
    let scale = {
        let mut l: Vec<f64> = pool.iter().map(|p| p.leader_lpp_m).collect();
        l.sort_by(f64::total_cmp);
        l[l.len() / 2]
    };
    for draw in 0..draws {
        let mut rng = ChaCha8Rng::seed_from_u64(draw);
        let mut subset = pool.to_vec();
        subset.shuffle(&mut rng);
        subset.truncate(n);
        match estimator.in_lengths(&subset) {
            Some((r, s)) => {
                sr += (r * scale / truth.0 - 1.0).powi(2);
                ss += (s * scale / truth.1 - 1.0).powi(2);
            }
            None => none += 1,
        }
    }
    let got = (draws - none).max(1) as f64;
    ((sr / got).sqrt(), (ss / got).sqrt(), none)
}

/// `pairs` with independent normal errors of SD `sd_m` on `ξ` and `η`:
/// what AIS positions (GPS, a few metres) and headings (1°, several
/// metres at a few hundred metres astern) add.
fn with_position_errors(pairs: &[Pair], sd_m: f64, seed: u64) -> Vec<Pair> {
    use rand_distr::{Distribution, Normal};
    let normal = Normal::new(0.0, sd_m).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    pairs
        .iter()
        .map(|p| Pair {
            xi_m: (p.xi_m + normal.sample(&mut rng)).min(-1e-9),
            eta_m: p.eta_m + normal.sample(&mut rng),
            ..*p
        })
        .collect()
}

/// Simulated followers sit on their leaders' boundaries to the metre, which
/// makes the hole easy to find; the goal is checked with 5 m position
/// errors added, and the table printed for both.
#[test]
fn hole_estimates_are_within_10_percent_at_300_pairs_5_at_1000() {
    let (exact, truth) = simulated_pairs(4.0);
    assert!(exact.len() > 6000, "{} pairs", exact.len());
    let draws = 20;
    let mut table =
        String::from("position error | pairs | estimator | rms r | rms s | no estimate\n");
    let mut hole = Vec::new();
    for sd_m in [0.0, 5.0] {
        let pool = with_position_errors(&exact, sd_m, 11);
        for n in [100, 300, 1000, 3000] {
            for estimator in [Estimator::Hole, Estimator::Peaks] {
                let (er, es, none) = error_at(&pool, n, draws, estimator, truth);
                table += &format!(
                    "{sd_m} m | {n} | {estimator:?} | {er:.3} | {es:.3} | {none}/{draws}\n"
                );
                if estimator == Estimator::Hole && sd_m > 0.0 {
                    hole.push((n, er, es, none));
                }
            }
        }
    }
    println!("{table}");
    // Profile-likelihood intervals from 1000 noisy pairs: around the
    // estimate, neither empty nor wider than a fifth of it.
    let noisy = with_position_errors(&exact, 5.0, 11);
    let e = estimate(&noisy[..1000], Estimator::Hole, 1).expect("an estimate");
    for (name, i) in [("r", e.r_m), ("s", e.s_m)] {
        assert!(
            i.ci_low < i.estimate && i.estimate < i.ci_high,
            "{name}: {i:?}"
        );
        assert!(i.ci_high - i.ci_low < 0.2 * i.estimate, "{name}: {i:?}");
    }
    for (n, er, es, none) in hole {
        let goal = match n {
            300 => 0.10,
            1000 | 3000 => 0.05,
            _ => continue,
        };
        assert_eq!(none, 0, "{table}");
        assert!(
            er < goal && es < goal,
            "{n} pairs: rms r {er}, s {es} against {goal}\n{table}"
        );
    }
}
