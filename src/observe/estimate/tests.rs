use super::*;

#[test]
fn fit_recovers_an_exact_ellipse() {
    // Points on ξ²/8² + η²/4.4² = 1, s known.
    let points: Vec<(f64, f64)> = (0..9)
        .map(|k| {
            let eta = -4.0 + k as f64;
            (-8.0 * (1.0 - (eta / 4.4f64).powi(2)).sqrt(), eta)
        })
        .collect();
    let r = fit_r(&points, 4.4).unwrap();
    assert!((r - 8.0).abs() < 1e-9, "{r}");
}
