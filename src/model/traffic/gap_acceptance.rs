//! Ferries crossing a fairway (`docs/models.md` §7): the mean wait of a
//! crossing vessel that gives way until the main flow leaves it a gap,
//! after Adams for a Poisson main stream (eq. G1) and for a main stream
//! with a minimum headway, bunched as Tanner's (eq. G2); and the main flow
//! left when ferries with right of way close the line (eq. G3).
//!
//! # References
//! References 13 and 14 of `docs/models.md`: Adams (1936), *Road traffic
//! considered as a random series*; Tanner (1962), *A theoretical analysis
//! of delays at an uncontrolled intersection*.

/// Adams' mean wait of a crossing vessel (eq. G1), s: a main stream of
/// Poisson passages at `q_per_s`, and a critical gap `tau_s` (the crossing
/// goes when no main ship will pass for `tau_s`):
/// `E[W] = (e^{qτ} − 1 − qτ)/q`. `None` without a main stream.
///
/// ```
/// use fairway::model::traffic::gap_acceptance::adams_wait_s;
/// // q = 0.01/s (36 ships/h), τ = 60 s: (e^0.6 − 1.6)/0.01 = 22.212 s.
/// let w = adams_wait_s(0.01, 60.0).unwrap();
/// assert!((w - 22.2119).abs() < 1e-4, "{w}");
/// assert_eq!(adams_wait_s(0.0, 60.0), None);
/// // No gap needed, no wait.
/// assert_eq!(adams_wait_s(0.01, 0.0), Some(0.0));
/// ```
pub fn adams_wait_s(q_per_s: f64, tau_s: f64) -> Option<f64> {
    if q_per_s <= 0.0 || tau_s < 0.0 {
        return None;
    }
    let x = q_per_s * tau_s;
    Some((x.exp_m1() - x) / q_per_s)
}

/// The mean wait of a crossing vessel when the main ships pass no closer
/// than `min_headway_s` β (eq. G2), s: Tanner's main stream, Poisson
/// arrivals at `q_per_s` that queue for the line to pass it at least β
/// apart (the output of an M/D/1 queue: bunches β apart, the gaps after a
/// bunch β plus an exponential idle time), and a critical gap `tau_s` ≥ β.
/// With `ρ = qβ`, `a = τ − β`, `A = 1/q − e^{−qa}(a + 1/q)` and
/// `D = e^{qa}(A + (1 − e^{−qa}) β/(1 − ρ))` (the wait from the end of a
/// bunch),
/// `E[W] = (1 − ρ)A + (1 − e^{−qa})β + ρβ/(2(1 − ρ)²) + D(1 − (1 − ρ)e^{−qa})`;
/// at β = 0 it is Adams' eq. G1. `None` without a main stream, at `ρ ≥ 1`
/// or with `τ < β`.
///
/// ```
/// use fairway::model::traffic::gap_acceptance::{adams_wait_s, tanner_wait_s};
/// // q = 0.01/s, τ = 60 s, β = 20 s: ρ = 0.2, a = 40 s, e^{−0.4} = 0.670320;
/// // A = 100 − 0.670320 × 140 = 6.15520; D = e^{0.4} (6.15520 + 0.329680
/// // × 25) = 1.491825 × 14.39720 = 21.47810; E[W] = 4.92416 + 6.59360
/// // + 3.125 + 21.47810 × 0.463744 = 24.6031 s.
/// let w = tanner_wait_s(0.01, 60.0, 20.0).unwrap();
/// assert!((w - 24.6031).abs() < 1e-3, "{w}");
/// // β → 0 is Adams.
/// let a = adams_wait_s(0.01, 60.0).unwrap();
/// assert!((tanner_wait_s(0.01, 60.0, 0.0).unwrap() - a).abs() < 1e-9);
/// // A main stream at its capacity, or a gap shorter than its headway, or
/// // none at all: none.
/// assert_eq!(tanner_wait_s(0.05, 60.0, 20.0), None);
/// assert_eq!(tanner_wait_s(0.01, 10.0, 20.0), None);
/// assert_eq!(tanner_wait_s(0.0, 60.0, 20.0), None);
/// // τ = β (a = 0): only the bunch a vessel arrives in, ρβ/(2(1 − ρ)²)
/// // = 0.2 × 20 / 1.28 = 3.125 s.
/// let w = tanner_wait_s(0.01, 20.0, 20.0).unwrap();
/// assert!((w - 3.125).abs() < 1e-9, "{w}");
/// ```
pub fn tanner_wait_s(q_per_s: f64, tau_s: f64, min_headway_s: f64) -> Option<f64> {
    let (q, tau, beta) = (q_per_s, tau_s, min_headway_s);
    let rho = q * beta;
    if q <= 0.0 || beta < 0.0 || rho >= 1.0 || tau < beta {
        return None;
    }
    let a = tau - beta;
    let e = (-q * a).exp();
    let idle = 1.0 / q - e * (a + 1.0 / q);
    let busy_s = beta / (1.0 - rho);
    let from_bunch_end = (idle + (1.0 - e) * busy_s) / e;
    Some(
        (1.0 - rho) * idle
            + (1.0 - e) * beta
            + rho * beta / (2.0 * (1.0 - rho).powi(2))
            + from_bunch_end * (1.0 - (1.0 - rho) * e),
    )
}

/// The main flow left (eq. G3), ships/h, when `ferries_per_h` crossings an
/// hour with right of way each close the line for `closed_s`: its
/// saturated flow `saturated_per_h` over the time the line is open,
/// `C (1 − n t_b)` (0 when the line is never open).
///
/// ```
/// use fairway::model::traffic::gap_acceptance::flow_left_per_h;
/// // 150 ships/h, 4 crossings an hour closing it 135 s each: 150 × 0.85.
/// assert!((flow_left_per_h(150.0, 4.0, 135.0) - 127.5).abs() < 1e-12);
/// assert_eq!(flow_left_per_h(150.0, 40.0, 135.0), 0.0);
/// ```
pub fn flow_left_per_h(saturated_per_h: f64, ferries_per_h: f64, closed_s: f64) -> f64 {
    let open = 1.0 - ferries_per_h * closed_s / crate::model::units::SECONDS_PER_HOUR;
    saturated_per_h * open.max(0.0)
}
