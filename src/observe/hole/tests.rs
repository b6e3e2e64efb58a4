use super::*;

#[test]
fn the_hole_likelihood_by_hand() {
    let density = |sigma, eps, edge| Density { sigma, eps, edge };
    // 10 points far outside a hole of 20 in a window of 100, ε = 0.01,
    // no crowd: each has the density 1/(100 − 0.99·20) = 1/80.2.
    let outside = [10.0; 10];
    let l = hole_log_likelihood(&outside, density(0.1, 0.01, 0.0), 20.0, 15.0, 100.0);
    assert!((l + 10.0 * 80.2f64.ln()).abs() < 1e-12, "{l}");
    // One of them deep inside: ln 0.01 more.
    let mut one_in = outside;
    one_in[0] = -10.0;
    let l1 = hole_log_likelihood(&one_in, density(0.1, 0.01, 0.0), 20.0, 15.0, 100.0);
    assert!((l1 - l - 0.01f64.ln()).abs() < 1e-12);
    // On the edge, with a crowd of 0.4 on an edge of length 15 and
    // σ = 0.3: 0.6/80.2 · (0.01 + 0.99/2) + 0.4 φ(0)/(0.3 · 15).
    let mut on_edge = outside;
    on_edge[0] = 0.0;
    let l2 = hole_log_likelihood(&on_edge, density(0.3, 0.01, 0.4), 20.0, 15.0, 100.0);
    let phi0 = 1.0 / (2.0 * std::f64::consts::PI).sqrt();
    let expected = (0.6 / 80.2 * (0.01 + 0.99 * 0.5) + 0.4 * phi0 / (0.3 * 15.0)).ln()
        + 9.0 * (0.6f64 / 80.2).ln();
    assert!((l2 - expected).abs() < 1e-9, "{l2} {expected}");
}

#[test]
fn the_pilot_takes_the_five_percent_quantiles_behind_and_abeam() {
    // 40 points behind (|ξ| ≥ |η|) at ξ = −1 … −40, η = 0, and 40 beside
    // at η = 1 … 40, ξ = −0.5: the 5 % quantile is the third of each
    // (index 40/20 = 2): r 3, s 3. Four of each are too few.
    let mut points: Vec<(f64, f64)> = (1..=40).map(|k| (-(k as f64), 0.0)).collect();
    points.extend((1..=40).map(|k| (-0.5, k as f64)));
    assert_eq!(pilot(&points), Some((3.0, 3.0)));
    let few: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|p| p.0.abs() < 5.0 && p.1.abs() < 5.0)
        .collect();
    assert_eq!(pilot(&few), None);
}

#[test]
fn the_half_arc_of_a_circle_is_pi_r() {
    assert!((half_arc_length(2.0, 2.0) - 2.0 * std::f64::consts::PI).abs() < 1e-12);
    // r = 2, s = 1: Ramanujan gives π (9 − √35) = 9.688421 for the
    // whole ellipse (the exact perimeter is 9.688448).
    assert!((half_arc_length(2.0, 1.0) - 0.5 * 9.688_421).abs() < 1e-5);
}

#[test]
fn the_edge_distance_is_zero_on_it_and_first_order_near_it() {
    // r = 2, s = 1: (−3, 0) is 1 outside, to first order
    // (ρ² − 1)/|∇ρ²| = (9/4 − 1)/(3/2) = 5/6; (0, 0.5) is 0.5 inside,
    // to first order (1/4 − 1)/1 = −3/4.
    assert!((edge_distance(-3.0, 0.0, 2.0, 1.0) - 5.0 / 6.0).abs() < 1e-12);
    assert!((edge_distance(-2.0, 0.0, 2.0, 1.0)).abs() < 1e-12);
    assert!((edge_distance(0.0, 0.5, 2.0, 1.0) + 0.75).abs() < 1e-12);
    // At the bow itself no gradient: inside by the smaller semi-axis.
    assert_eq!(edge_distance(0.0, 0.0, 2.0, 1.0), -1.0);
}

#[test]
fn the_most_likely_hole_touches_the_points_around_it() {
    // Points on a lattice of 0.1 outside the half ellipse r = 2, s = 1,
    // none inside: the hole found is the largest that holds none, so it
    // lies within a lattice step of (2, 1).
    let mut points = Vec::new();
    for i in 1..=60 {
        for j in -30..=30 {
            let (xi, eta) = (-0.1 * i as f64, 0.1 * j as f64);
            if (xi / 2.0).powi(2) + eta * eta >= 1.0 {
                points.push((xi, eta));
            }
        }
    }
    let (r, s) = most_likely_hole(&points, 4.0, 2.0).unwrap();
    assert!((r - 2.0).abs() < 0.1 && (s - 1.0).abs() < 0.1, "{r} {s}");
}
