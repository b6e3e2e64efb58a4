//! The entrance as a queue (`docs/models.md` §4.1): ships arrive at random
//! and the fairway serves them in lanes, each lane taking one ship every
//! `r / V` (its blocking area's length at the lane speed). Poisson arrivals
//! and a constant service time make one lane an M/D/1 queue, with the exact
//! Pollaczek–Khinchine mean wait, and `k` lanes an M/D/k queue, with
//! Cosmetatos' approximation from the M/M/k wait (Erlang's C formula).
//!
//! # References
//! References 5 and 6 of `docs/models.md`: Cosmetatos (1975) for M/D/k,
//! and a queueing text for M/M/k and Pollaczek–Khinchine.

/// Erlang's C formula: the probability that an arrival waits in an M/M/k
/// queue with `servers` servers and offered load `a = λ D` (erlangs), from
/// Erlang's B by the stable recursion `B_j = a B_{j−1} / (j + a B_{j−1})`,
/// `C = k B_k / (k − a (1 − B_k))` (eq. Q1). 1 when `a ≥ k`.
///
/// ```
/// use fairway::model::traffic::queue::erlang_c;
/// // Two servers, a = 1: B_1 = 1/2, B_2 = 0.5/2.5 = 0.2,
/// // C = 2 × 0.2 / (2 − 0.8) = 1/3.
/// assert!((erlang_c(2, 1.0) - 1.0 / 3.0).abs() < 1e-12);
/// // One server: C = a (the utilisation).
/// assert!((erlang_c(1, 0.7) - 0.7).abs() < 1e-12);
/// ```
pub fn erlang_c(servers: u32, offered_erlangs: f64) -> f64 {
    let k = f64::from(servers);
    if offered_erlangs >= k {
        return 1.0;
    }
    let mut b = 1.0;
    for j in 1..=servers {
        b = offered_erlangs * b / (f64::from(j) + offered_erlangs * b);
    }
    k * b / (k - offered_erlangs * (1.0 - b))
}

/// Mean wait in queue (s) of an M/M/k queue: `C D / (k − a)` with
/// `a = λ D` (eq. Q2); infinite when `a ≥ k`.
///
/// ```
/// use fairway::model::traffic::queue::mmk_wait_s;
/// // Two servers, D = 10 s, λ = 0.1/s (a = 1): (1/3) × 10 / 1 = 3.333 s.
/// assert!((mmk_wait_s(2, 0.1, 10.0) - 10.0 / 3.0).abs() < 1e-12);
/// ```
pub fn mmk_wait_s(servers: u32, arrivals_per_s: f64, service_s: f64) -> f64 {
    let a = arrivals_per_s * service_s;
    let k = f64::from(servers);
    if a >= k {
        return f64::INFINITY;
    }
    erlang_c(servers, a) * service_s / (k - a)
}

/// Mean wait in queue (s) of an M/D/k queue by Cosmetatos' approximation
/// (eq. Q3): `½ [1 + (1 − ρ)(k − 1)(√(4 + 5k) − 2)/(16 ρ k)] W_q(M/M/k)`,
/// `ρ = λ D / k`. For one server the bracket is 1 and this is the exact
/// M/D/1 wait `ρ D / (2 (1 − ρ))` (Pollaczek–Khinchine, eq. Q4). Infinite
/// when `ρ ≥ 1`; 0 with no arrivals.
///
/// ```
/// use fairway::model::traffic::queue::mdk_wait_s;
/// // One lane, D = 10 s, ρ = 0.5: 0.5 × 10 / (2 × 0.5) = 5 s.
/// assert!((mdk_wait_s(1, 0.05, 10.0) - 5.0).abs() < 1e-12);
/// // Two lanes, D = 10 s, λ = 0.1/s (ρ = 0.5): the bracket is
/// // 1 + 0.5 × 1 × (√14 − 2)/16 = 1.054427, so ½ × 1.054427 × 3.3333 s
/// // = 1.757378 s.
/// assert!((mdk_wait_s(2, 0.1, 10.0) - 1.757378).abs() < 1e-6);
/// ```
pub fn mdk_wait_s(servers: u32, arrivals_per_s: f64, service_s: f64) -> f64 {
    let k = f64::from(servers);
    let rho = arrivals_per_s * service_s / k;
    if rho <= 0.0 {
        return 0.0;
    }
    let correction =
        1.0 + (1.0 - rho) * (k - 1.0) * ((4.0 + 5.0 * k).sqrt() - 2.0) / (16.0 * rho * k);
    0.5 * correction * mmk_wait_s(servers, arrivals_per_s, service_s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_lane_is_pollaczek_khinchine_at_every_load() {
        // ρ D / (2 (1 − ρ)) for D = 60 s: 30 s at ρ = 0.5, 70 s at 0.7,
        // 270 s at 0.9.
        for (rho, wait_s) in [(0.5, 30.0), (0.7, 70.0), (0.9, 270.0)] {
            let w = mdk_wait_s(1, rho / 60.0, 60.0);
            assert!((w - wait_s).abs() < 1e-9, "{rho}: {w}");
        }
        assert_eq!(mdk_wait_s(1, 1.0 / 60.0, 60.0), f64::INFINITY);
        assert_eq!(mdk_wait_s(3, 0.0, 60.0), 0.0);
    }

    #[test]
    fn erlang_c_by_hand_at_three_servers() {
        // k = 3, a = 2: B_1 = 2/3, B_2 = (4/3)/(2 + 4/3) = 0.4,
        // B_3 = 0.8/3.8 = 0.210526; C = 3 × 0.210526 / (3 − 2 × 0.789474)
        // = 0.444444.
        assert!((erlang_c(3, 2.0) - 4.0 / 9.0).abs() < 1e-12);
        // M/M/3 wait with D = 30 s: C D / (k − a) = 0.4444 × 30 = 13.333 s;
        // M/D/3: ρ = 2/3, bracket 1 + (1/3)(2)(√19 − 2)/(16 × 2/3 × 3)
        // = 1 + 1.572599/32 = 1.049144, wait ½ × 1.049144 × 13.3333 = 6.994292 s.
        assert!((mmk_wait_s(3, 2.0 / 30.0, 30.0) - 40.0 / 3.0).abs() < 1e-9);
        assert!((mdk_wait_s(3, 2.0 / 30.0, 30.0) - 6.994292).abs() < 1e-6);
    }
}
