//! Density and space-mean speed in a region, averaged over the window.

use serde::Serialize;

use crate::fleet::ship::Ship;
use crate::model::units::{M2_PER_KM2, SECONDS_PER_HOUR, kn_to_mps, mps_to_kn};

/// Running sums over region samples.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct RegionSums {
    /// Samples taken.
    pub samples: u64,
    /// Sum over samples of the bows inside.
    pub bows: f64,
    /// Sum over samples of `Σ r_i s_i` of the bows inside, m².
    pub r_s_m2: f64,
    /// Sum over samples of `Σ u_i` of the bows inside, m/s.
    pub speed_mps: f64,
}

impl RegionSums {
    /// Adds one sample of the ships whose bow is in `[x0_m, x1_m]`.
    pub fn sample(&mut self, ships: &[Ship], x0_m: f64, x1_m: f64) {
        self.samples += 1;
        for s in ships.iter().filter(|s| (x0_m..=x1_m).contains(&s.x_m)) {
            self.add_ship(s);
        }
    }

    /// Adds the ships of `other` to this sample (not its sample count).
    pub fn add(&mut self, other: &RegionSums) {
        self.bows += other.bows;
        self.r_s_m2 += other.r_s_m2;
        self.speed_mps += other.speed_mps;
    }

    /// Adds one ship to the sample being taken (the caller counts the
    /// sample and picks the ships in the region).
    pub fn add_ship(&mut self, s: &Ship) {
        self.bows += 1.0;
        self.r_s_m2 += s.r_m * s.s_m;
        self.speed_mps += s.speed_mps;
    }
}

/// `k W v`, ships/h: the flow the fundamental relation `q = k v` gives for
/// a bow density of `density_per_km2` across `width_m` at a space-mean
/// speed of `speed_kn` (`docs/simulator.md` §5, the check on `q = k v`).
///
/// ```
/// // 40 per km² × 250 m × 8 kn (4.1156 m/s) = 0.041156 ships/s = 148.16 /h.
/// let q = fairway::sim::measure::region::kv_ships_per_h(40.0, 250.0, 8.0);
/// assert!((q - 148.16).abs() < 0.01);
/// ```
pub fn kv_ships_per_h(density_per_km2: f64, width_m: f64, speed_kn: f64) -> f64 {
    density_per_km2 / M2_PER_KM2 * width_m * kn_to_mps(speed_kn) * SECONDS_PER_HOUR
}

/// Averages over the window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RegionStats {
    /// Mean bow density, per km².
    pub density_per_km2: f64,
    /// Mean packing number `Σ r_i s_i / area` (= `ρ r s` for one size).
    pub packing_rs: f64,
    /// Space-mean speed, kn.
    pub space_mean_speed_kn: f64,
}

impl RegionSums {
    /// The window averages for a region of `area_m2`.
    pub fn stats(&self, area_m2: f64) -> RegionStats {
        let samples = self.samples.max(1) as f64;
        RegionStats {
            density_per_km2: self.bows / samples / area_m2 * M2_PER_KM2,
            packing_rs: self.r_s_m2 / samples / area_m2,
            space_mean_speed_kn: if self.bows > 0.0 {
                mps_to_kn(self.speed_mps / self.bows)
            } else {
                f64::NAN
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sample_sums_the_bows_in_the_region_only() {
        // Region [50, 200] m; bows at 100 m (3 m/s) and 150 m (5 m/s) in it,
        // 300 m out. Each area is 200 × 100 m.
        let ships = [
            Ship::for_tests(0, 300.0, 1.0),
            Ship::for_tests(1, 150.0, 5.0),
            Ship::for_tests(2, 100.0, 3.0),
        ];
        let mut sums = RegionSums::default();
        sums.sample(&ships, 50.0, 200.0);
        sums.sample(&ships[..2], 50.0, 200.0);
        assert_eq!(sums.samples, 2);
        assert_eq!(sums.bows, 3.0);
        assert_eq!(sums.r_s_m2, 3.0 * 20_000.0);
        assert_eq!(sums.speed_mps, 5.0 + 3.0 + 5.0);
    }

    #[test]
    fn window_averages_by_hand() {
        // 3 bows over 2 samples in 0.5 km² (500 000 m²): 1.5 bows a sample,
        // 3 per km²; Σ r s = 60 000 m² over 2 samples and 500 000 m²: 0.06;
        // speed 13 m/s over 3 bows = 4.3333 m/s = 8.4233 kn.
        let sums = RegionSums {
            samples: 2,
            bows: 3.0,
            r_s_m2: 60_000.0,
            speed_mps: 13.0,
        };
        let stats = sums.stats(500_000.0);
        assert!((stats.density_per_km2 - 3.0).abs() < 1e-12);
        assert!((stats.packing_rs - 0.06).abs() < 1e-15);
        assert!((stats.space_mean_speed_kn - 8.42333).abs() < 1e-4);
        // No bow in the region: no speed, and no division by zero samples.
        let empty = RegionSums::default().stats(500_000.0);
        assert_eq!(empty.density_per_km2, 0.0);
        assert!(empty.space_mean_speed_kn.is_nan());
    }
}
