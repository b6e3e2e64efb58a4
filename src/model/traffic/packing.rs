//! Close packing of blocking areas (`docs/models.md` §1.6, Fujii eq. 7), and the
//! packing-number references of `docs/simulator.md` §5.
//!
//! Stretching the across-course axis by `r/s` turns every blocking area
//! into a half disc of radius `r`, so bows of one size must stay `r` apart:
//! hard discs of diameter `r`. The densest plane packing is hexagonal.
//!
//! # References
//! Fujii (`docs/models.md` References 1), §1.6, eq. 7.

use crate::model::traffic::blocking::BlockingArea;

/// Packing number `ρ r s` of the hexagonal packing: `2/√3 ≈ 1.1547` (eq. 7).
pub const HEX_PACKING_NUMBER: f64 = 1.154_700_538_379_251_5;

/// Packing number of lanes `s` wide with headway `r`: exactly 1 (Appendix IV).
pub const LANE_PACKING_NUMBER: f64 = 1.0;

/// Jamming coverage of random sequential adsorption of discs, `φ ≈ 0.547`.
pub const RSA_JAMMING_FRACTION: f64 = 0.547;

/// Packing number `ρ r s` of a disc packing covering fraction `phi`.
///
/// In the stretched plane a bow density `ρ` becomes `ρ s / r`, and each disc
/// has area `π r²/4`, so `φ = (π/4) ρ r s`. For the hexagonal packing,
/// `φ = π/(2√3)` gives `2/√3`; for RSA, `4 · 0.547/π = 0.6965`.
///
/// ```
/// use fairway::model::traffic::packing::{packing_number_from_fraction, RSA_JAMMING_FRACTION};
/// assert!((packing_number_from_fraction(RSA_JAMMING_FRACTION) - 0.6965).abs() < 1e-4);
/// ```
pub fn packing_number_from_fraction(phi: f64) -> f64 {
    4.0 * phi / std::f64::consts::PI
}

/// Largest bow density `ρ_max = 2 / (√3 r s)` (1/m²), Fujii eq. 7.
///
/// ```
/// use fairway::model::traffic::blocking::BlockingArea;
/// use fairway::model::traffic::packing::rho_max_per_m2;
/// // r = 200 m, s = 110 m: 2 / (1.7320508 · 22000) = 5.2486e-5 per m².
/// let area = BlockingArea { r_m: 200.0, s_m: 110.0 };
/// assert!((rho_max_per_m2(&area) - 5.2486e-5).abs() < 1e-9);
/// ```
pub fn rho_max_per_m2(area: &BlockingArea) -> f64 {
    HEX_PACKING_NUMBER / area.r_s_m2()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hex_number_is_two_over_root_three() {
        assert!((HEX_PACKING_NUMBER - 2.0 / 3f64.sqrt()).abs() < 1e-15);
        // And it is the packing number of the hexagonal fraction π/(2√3).
        let phi_hex = std::f64::consts::PI / (2.0 * 3f64.sqrt());
        assert!((packing_number_from_fraction(phi_hex) - HEX_PACKING_NUMBER).abs() < 1e-12);
    }

    #[test]
    fn rho_max_for_a_25_m_ship_by_hand() {
        // r = 201.40, s = 110.77: r s = 22309.5 m², ρ = 1.1547/22309.5 = 5.1758e-5 /m²
        // = 51.758 per km².
        let rho = rho_max_per_m2(&BlockingArea::fujii(25.0));
        assert!((rho * 1e6 - 51.758).abs() < 1e-3);
    }
}
