//! The extra width a hull sweeps in a bend (`docs/simulator.md` §7.3).
//!
//! A ship turning steadily on a path of radius `R` has its bow and its stern
//! on the path and its hull along the chord between them. The chord of
//! length `L` lies inside the circle; its midpoint is the sagitta
//! `e = R − √(R² − (L/2)²)` towards the centre. So the band the hull sweeps
//! is `e` wider than its breadth, on the inner side of the bend. For `L ≪ R`,
//! `√(R² − L²/4) ≈ R − L²/(8R)`, so `e ≈ L²/(8R)`.

/// The hull's sagitta `e` in a bend of radius `radius_m`, m: how much further
/// towards the centre of the bend the middle of the hull lies than its bow
/// and stern. `None` when the hull is as long as the diameter or longer.
///
/// ```
/// use fairway::geometry::bend::hull_sagitta_m;
/// // L = 200 m on R = 1000 m: 1000 − √(1000² − 100²) = 5.0126 m,
/// // against L²/(8R) = 5 m.
/// let e = hull_sagitta_m(200.0, 1000.0).unwrap();
/// assert!((e - 5.012_562_9).abs() < 1e-6);
/// ```
pub fn hull_sagitta_m(length_m: f64, radius_m: f64) -> Option<f64> {
    let half_m = 0.5 * length_m;
    (half_m < radius_m).then(|| {
        // R − √(R² − h²) written as h² / (R + √(R² − h²)): no cancellation
        // for a short hull on a wide bend.
        half_m * half_m / (radius_m + (radius_m * radius_m - half_m * half_m).sqrt())
    })
}

/// The small-angle form `L²/(8R)`, m.
pub fn hull_sagitta_approx_m(length_m: f64, radius_m: f64) -> f64 {
    length_m * length_m / (8.0 * radius_m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sagitta_by_hand_and_its_small_angle_form() {
        // L = 2R: no chord of that length fits inside.
        assert_eq!(hull_sagitta_m(200.0, 100.0), None);
        // L = R √2 (a quarter circle): e = R (1 − 1/√2).
        let e = hull_sagitta_m(100.0 * 2f64.sqrt(), 100.0).unwrap();
        assert!((e - 100.0 * (1.0 - std::f64::consts::FRAC_1_SQRT_2)).abs() < 1e-9);
        // L = 25 m on R = 2500 m: 156.25 / (2500 + √(2500² − 156.25)) = 0.031 250 195 31 m,
        // L²/(8R) = 0.031 25 m: a relative difference of L²/(16R²) = 6.25e-6.
        assert!((hull_sagitta_m(25.0, 2500.0).unwrap() - 0.031_250_195_31).abs() < 1e-11);
        assert_eq!(hull_sagitta_approx_m(25.0, 2500.0), 0.031_25);
        // The relative error of L²/(8R) is about L²/(16 R²).
        let (l, r) = (300.0, 1000.0);
        let rel = hull_sagitta_approx_m(l, r) / hull_sagitta_m(l, r).unwrap() - 1.0;
        assert!((rel + l * l / (16.0 * r * r)).abs() < 1e-3, "{rel}");
    }
}
