//! How often ships meet and overtake on a leg (`docs/models.md` §5): the
//! meetings of two opposing steady streams (eq. M1), the overtakings
//! within one stream of mixed speeds (eq. M2), and IWRAP's geometric
//! head-on candidates, the meetings whose lateral positions would make
//! the two hulls touch if neither ship gave way (eq. M3).
//!
//! # References
//! References 9–11 of `docs/models.md`: Wardrop (1952) for the overtaking
//! rate of a stream of mixed speeds, Pedersen (1995) and Friis-Hansen
//! (2008, IWRAP Mk II) for meetings and the geometric probability.

use crate::model::stats::normal_cdf;

/// Meetings per hour on a leg `length_km` long between two opposing
/// steady streams of `q1_per_h` and `q2_per_h` ships per hour at
/// space-mean speeds `v1_kmh` and `v2_kmh` (eq. M1):
/// `N = Q₁ Q₂ L (1/V₁ + 1/V₂)`. Every ship of stream 1 meets, during its
/// transit `L/V₁`, the ships of stream 2 on the leg when it enters
/// (`Q₂ L/V₂`) and those that enter while it sails (`Q₂ L/V₁`). 0 when a
/// stream is empty or does not move.
///
/// ```
/// use fairway::model::traffic::encounters::meetings_per_h;
/// // 10 and 20 ships/h on 5 km at 10 and 20 km/h:
/// // 10 × 20 × 5 × (1/10 + 1/20) = 150 meetings/h.
/// assert!((meetings_per_h(10.0, 10.0, 20.0, 20.0, 5.0) - 150.0).abs() < 1e-9);
/// // An empty or a standing stream: no meetings, whichever it is.
/// assert_eq!(meetings_per_h(0.0, 10.0, 20.0, 20.0, 5.0), 0.0);
/// assert_eq!(meetings_per_h(10.0, 0.0, 20.0, 20.0, 5.0), 0.0);
/// assert_eq!(meetings_per_h(10.0, 10.0, 0.0, 20.0, 5.0), 0.0);
/// assert_eq!(meetings_per_h(10.0, 10.0, 20.0, 0.0, 5.0), 0.0);
/// ```
pub fn meetings_per_h(
    q1_per_h: f64,
    v1_kmh: f64,
    q2_per_h: f64,
    v2_kmh: f64,
    length_km: f64,
) -> f64 {
    if q1_per_h <= 0.0 || q2_per_h <= 0.0 || v1_kmh <= 0.0 || v2_kmh <= 0.0 {
        return 0.0;
    }
    q1_per_h * q2_per_h * length_km * (1.0 / v1_kmh + 1.0 / v2_kmh)
}

/// Overtakings per hour on a leg `length_km` long in a stream whose ships,
/// counted over `window_h` hours, sailed at `speeds_kmh` (eq. M2):
/// `N = (L / T²) Σ_{i<j} |1/vᵢ − 1/vⱼ|`, the sum over every pair of ships.
/// For two classes of `n_f` fast and `n_s` slow ships this is Wardrop's
/// `Q_f Q_s L (1/V_s − 1/V_f)` with `Q = n / T`; every pair counts once,
/// the faster passing the slower, if the ships sail freely. Speeds that are
/// not positive are left out; 0 with fewer than two ships.
///
/// ```
/// use fairway::model::traffic::encounters::overtakings_per_h;
/// // Over 2 h, 4 ships at 10 km/h and 6 at 20 km/h on 5 km:
/// // Q_f = 3/h, Q_s = 2/h, 3 × 2 × 5 × (1/10 − 1/20) = 1.5 per hour.
/// let speeds = [10.0, 10.0, 10.0, 10.0, 20.0, 20.0, 20.0, 20.0, 20.0, 20.0];
/// assert!((overtakings_per_h(&speeds, 5.0, 2.0) - 1.5).abs() < 1e-12);
/// // Ships of one speed never overtake.
/// assert_eq!(overtakings_per_h(&[15.0; 8], 5.0, 2.0), 0.0);
/// // Two ships, 10 and 20 km/h, over 1 h on 5 km: 5 × (1/10 − 1/20) = 0.25.
/// assert!((overtakings_per_h(&[10.0, 20.0], 5.0, 1.0) - 0.25).abs() < 1e-12);
/// // A ship standing still is left out; one ship, or no window, gives none.
/// assert_eq!(overtakings_per_h(&[0.0, 10.0, 20.0], 5.0, 1.0), overtakings_per_h(&[10.0, 20.0], 5.0, 1.0));
/// assert_eq!(overtakings_per_h(&[10.0], 5.0, 1.0), 0.0);
/// assert_eq!(overtakings_per_h(&[10.0, 20.0], 5.0, 0.0), 0.0);
/// ```
pub fn overtakings_per_h(speeds_kmh: &[f64], length_km: f64, window_h: f64) -> f64 {
    let mut slowness: Vec<f64> = speeds_kmh
        .iter()
        .filter(|&&v| v > 0.0)
        .map(|&v| 1.0 / v)
        .collect();
    if slowness.len() < 2 || window_h <= 0.0 {
        return 0.0;
    }
    slowness.sort_by(f64::total_cmp);
    // Σ_{i<j} (wⱼ − wᵢ) over the sorted slownesses: each wⱼ is added once
    // for each of the j before it, less the sum of those; taken from the
    // least, so that equal speeds add exactly nothing.
    let least = slowness[0];
    let (mut below, mut pairs) = (0.0, 0.0);
    for (j, &w) in slowness.iter().enumerate() {
        let w = w - least;
        pairs += w * j as f64 - below;
        below += w;
    }
    length_km * pairs / (window_h * window_h)
}

/// IWRAP's geometric probability that a meeting is a head-on collision
/// candidate (eq. M3): the two ships' lateral positions normal with means
/// `mean1_m`, `mean2_m` and standard deviations `sd1_m`, `sd2_m` (both
/// offsets in one frame), their hulls touching when the centres are less
/// than `B̄ = (B₁ + B₂)/2` apart:
/// `P_G = Φ((B̄ − μ)/σ) − Φ((−B̄ − μ)/σ)`, `μ = μ₁ − μ₂`,
/// `σ = √(σ₁² + σ₂²)`. With `σ = 0` it is 1 when `|μ| < B̄`, else 0.
///
/// ```
/// use fairway::model::traffic::encounters::head_on_probability;
/// // Means 40 m apart, SDs 30 and 40 m (σ = 50 m), breadths 20 and 30 m
/// // (B̄ = 25 m): Φ(−0.3) − Φ(−1.3) = 0.38209 − 0.09680 = 0.28529.
/// let p = head_on_probability((20.0, 30.0), (-20.0, 40.0), (20.0, 30.0));
/// assert!((p - 0.28529).abs() < 1e-5);
/// // Ships held apart by more than B̄ never touch; centres B̄ apart just
/// // touch, which is no overlap; nearer, they always do.
/// assert_eq!(head_on_probability((50.0, 0.0), (-50.0, 0.0), (20.0, 30.0)), 0.0);
/// assert_eq!(head_on_probability((12.5, 0.0), (-12.5, 0.0), (20.0, 30.0)), 0.0);
/// assert_eq!(head_on_probability((12.0, 0.0), (-12.0, 0.0), (20.0, 30.0)), 1.0);
/// ```
pub fn head_on_probability(
    (mean1_m, sd1_m): (f64, f64),
    (mean2_m, sd2_m): (f64, f64),
    (breadth1_m, breadth2_m): (f64, f64),
) -> f64 {
    let mean_m = mean1_m - mean2_m;
    let half_m = 0.5 * (breadth1_m + breadth2_m);
    let sd_m = (sd1_m * sd1_m + sd2_m * sd2_m).sqrt();
    if sd_m == 0.0 {
        return if mean_m.abs() < half_m { 1.0 } else { 0.0 };
    }
    (normal_cdf((half_m - mean_m) / sd_m) - normal_cdf((-half_m - mean_m) / sd_m)).max(0.0)
}
