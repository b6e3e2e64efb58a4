//! A one-way section the two directions take in turns (`docs/models.md`
//! §6): the flow each direction carries (eq. A1) and Webster's mean delay
//! at a signal under random arrivals (eq. A2).
//!
//! # References
//! Reference 12 of `docs/models.md`: Webster (1958), *Traffic signal
//! settings*.

/// The most a direction carries through a section taken in turns (eq. A1):
/// `C g / (g₁ + g₂ + c₁ + c₂)`, its saturated one-way flow `C` (ships/h)
/// over the share of the cycle that is its green `g` (s); the cycle is both
/// greens `greens_s` and both clearances `clearances_s`. With equal greens
/// and clearances, `C g / (2 (g + c))`.
///
/// ```
/// use fairway::model::traffic::alternation::alternating_flow_per_h;
/// // 150 ships/h, 600 s green each way, 300 s clearance each:
/// // 150 × 600 / 1800 = 50 ships/h.
/// let q = alternating_flow_per_h(150.0, 600.0, (600.0, 600.0), (300.0, 300.0));
/// assert!((q - 50.0).abs() < 1e-12);
/// // Unequal turns: 150 × 900 / (900 + 300 + 400 + 200) = 75.
/// let q = alternating_flow_per_h(150.0, 900.0, (900.0, 300.0), (400.0, 200.0));
/// assert!((q - 75.0).abs() < 1e-12);
/// // No cycle, no flow.
/// assert_eq!(alternating_flow_per_h(150.0, 0.0, (0.0, 0.0), (0.0, 0.0)), 0.0);
/// ```
pub fn alternating_flow_per_h(
    saturated_per_h: f64,
    green_s: f64,
    greens_s: (f64, f64),
    clearances_s: (f64, f64),
) -> f64 {
    let cycle_s = greens_s.0 + greens_s.1 + clearances_s.0 + clearances_s.1;
    if cycle_s <= 0.0 {
        return 0.0;
    }
    saturated_per_h * green_s / cycle_s
}

/// Webster's mean delay per ship at a signal (eq. A2), s: cycle `cycle_s`,
/// effective green `green_s`, arrivals `arrivals_per_s` (Poisson),
/// saturation flow `saturation_per_s`:
/// `d = c(1 − λ)² / (2(1 − λx)) + x² / (2q(1 − x)) − 0.65 (c/q²)^{1/3} x^{2+5λ}`,
/// `λ = g/c`, `x = q/(λ s)`. `None` when the signal cannot serve the
/// arrivals (`x ≥ 1`) or there are none.
///
/// ```
/// use fairway::model::traffic::alternation::webster_delay_s;
/// // c = 1800 s, g = 600 s (λ = 1/3), s = 150/h, q = 30/h (x = 0.6):
/// // 1800 × (2/3)² / (2 × 0.8) = 500 s; 0.36 / (2 × (1/120) × 0.4)
/// // = 54 s; 0.65 × (1800 × 120²)^{1/3} × 0.6^{11/3} = 0.65 × 296.0
/// // × 0.1536 = 29.56 s: 524.44 s.
/// let d = webster_delay_s(1800.0, 600.0, 30.0 / 3600.0, 150.0 / 3600.0).unwrap();
/// assert!((d - 524.44).abs() < 0.01, "{d}");
/// // Arrivals the greens cannot serve (x = 1), and cases without a
/// // signal to wait at: none.
/// assert_eq!(webster_delay_s(1800.0, 600.0, 50.0 / 3600.0, 150.0 / 3600.0), None);
/// assert_eq!(webster_delay_s(1800.0, 600.0, 0.0, 150.0 / 3600.0), None);
/// assert_eq!(webster_delay_s(0.0, 600.0, 30.0 / 3600.0, 150.0 / 3600.0), None);
/// assert_eq!(webster_delay_s(1800.0, 600.0, 30.0 / 3600.0, 0.0), None);
/// // A green of the whole cycle (λ = 1) only the random term is left of,
/// // less the correction: x = 0.2, 0.04 / (2 q 0.8) = 0.025/q s.
/// let q = 30.0 / 3600.0;
/// let d = webster_delay_s(1800.0, 1800.0, q, 150.0 / 3600.0).unwrap();
/// let expected = 0.04 / (2.0 * q * 0.8) - 0.65 * (1800.0 / (q * q)).cbrt() * 0.2f64.powf(7.0);
/// assert!((d - expected).abs() < 1e-9, "{d} {expected}");
/// ```
pub fn webster_delay_s(
    cycle_s: f64,
    green_s: f64,
    arrivals_per_s: f64,
    saturation_per_s: f64,
) -> Option<f64> {
    if arrivals_per_s <= 0.0 || cycle_s <= 0.0 || saturation_per_s <= 0.0 {
        return None;
    }
    let lambda = (green_s / cycle_s).clamp(0.0, 1.0);
    let x = arrivals_per_s / (lambda * saturation_per_s);
    if x.is_nan() || x >= 1.0 {
        return None;
    }
    let uniform = cycle_s * (1.0 - lambda).powi(2) / (2.0 * (1.0 - lambda * x));
    let random = x * x / (2.0 * arrivals_per_s * (1.0 - x));
    let correction =
        0.65 * (cycle_s / (arrivals_per_s * arrivals_per_s)).cbrt() * x.powf(2.0 + 5.0 * lambda);
    Some(uniform + random - correction)
}
