//! The hole estimator of the blocking area (`docs/models.md` §1.5.1): the
//! half ellipse behind the leader that its followers' positions make most
//! likely, with a blurred edge, a density left inside it and a crowd on
//! it, and the profile-likelihood interval of each semi-axis.

use super::Pair;
use crate::model::stats::normal_cdf_and_pdf;

/// The window of the hole estimate reaches this many times the estimate of
/// the round before astern and to each side; the hole is searched up to
/// half the window, so that a round may grow the estimate by half.
pub const HOLE_WINDOW: f64 = 3.0;
/// Most rounds of the hole estimate, each in a window set by the round
/// before; they stop once a round changes neither semi-axis.
const HOLE_ROUNDS: usize = 8;
/// Points on each axis of the coarse grid, and of each refinement.
const HOLE_GRID: usize = 9;
/// Refinements of the grid, each about the best point of the one before
/// (to ±2 steps: 4/9 of the span each time).
const HOLE_REFINEMENTS: usize = 6;

/// The parts of the follower density about a hole, in one window.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Density {
    /// SD of the position errors that blur the edge, leader lengths.
    sigma: f64,
    /// The density inside the hole, as a fraction of the one outside.
    eps: f64,
    /// The share of the followers that crowd on the edge (Fujii's peak at
    /// `r`), spread across it by the same errors.
    edge: f64,
}

/// The log-likelihood of a half-ellipse hole (`docs/models.md` §1.5.1) of
/// area `hole_area` and edge length `arc_length` in a window of area
/// `window_area`, for points at signed distances `d` from the edge
/// (positive outside). The density is a uniform part
/// `(1 − f) (ε + (1 − ε) Φ(d/σ)) / (A_W − (1 − ε) A_H)` (a hole whose edge
/// is blurred by position errors of SD `σ`, `ε` left inside) plus a crowd
/// on the edge `f φ(d/σ) / (σ P)`. The normalisations take the edge as
/// straight and sharp, which is exact to first order in `σ`.
fn hole_log_likelihood(
    d: &[f64],
    density: Density,
    hole_area: f64,
    arc_length: f64,
    window_area: f64,
) -> f64 {
    let Density { sigma, eps, edge } = density;
    let uniform = (1.0 - edge) / (window_area - (1.0 - eps) * hole_area);
    let crowd = if edge > 0.0 {
        edge / (sigma * arc_length)
    } else {
        0.0
    };
    // Beyond 8 σ of the edge Φ is 0 or 1 and φ is 0 to 1e-14: no need to
    // evaluate them.
    let (mut sum, mut inside, mut outside) = (0.0, 0usize, 0usize);
    for &d in d {
        if d <= -8.0 * sigma {
            inside += 1;
        } else if d >= 8.0 * sigma {
            outside += 1;
        } else {
            let z = d / sigma;
            let (cdf, pdf) = normal_cdf_and_pdf(z);
            sum += (uniform * (eps + (1.0 - eps) * cdf) + crowd * pdf).ln();
        }
    }
    sum + inside as f64 * (uniform * eps).ln() + outside as f64 * uniform.ln()
}

/// The length of the curved edge of the half ellipse `(r, s)`: half
/// Ramanujan's perimeter `π (3 (r + s) − √((3r + s)(r + 3s)))`.
fn half_arc_length(r: f64, s: f64) -> f64 {
    0.5 * std::f64::consts::PI * (3.0 * (r + s) - ((3.0 * r + s) * (r + 3.0 * s)).sqrt())
}

/// The signed distance (positive outside) from `(ξ, η)` to the edge of the
/// half ellipse `(r, s)`, to first order: `(ρ² − 1) / |∇ρ²|` with
/// `ρ² = ξ²/r² + η²/s²`.
fn edge_distance(xi: f64, eta: f64, r: f64, s: f64) -> f64 {
    let rho2 = (xi / r).powi(2) + (eta / s).powi(2);
    let grad = 2.0 * ((xi / (r * r)).powi(2) + (eta / (s * s)).powi(2)).sqrt();
    if grad > 0.0 {
        (rho2 - 1.0) / grad
    } else {
        -r.min(s)
    }
}

/// Fewest points the pilot needs on each axis.
const PILOT_POINTS: usize = 5;

/// The pilot `(r, s)` in leader lengths, a first scale only: the 5 %
/// quantile of `|ξ|` of the followers more behind than beside their leader
/// (`|ξ| ≥ |η|`), and of `|η|` of the others.
fn pilot(points: &[(f64, f64)]) -> Option<(f64, f64)> {
    let quantile = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        (v.len() >= PILOT_POINTS).then(|| v[v.len() / 20])
    };
    let behind = points
        .iter()
        .filter(|(xi, eta)| xi.abs() >= eta.abs())
        .map(|(xi, _)| -xi);
    let beside = points
        .iter()
        .filter(|(xi, eta)| xi.abs() < eta.abs())
        .map(|(_, eta)| eta.abs());
    Some((quantile(behind.collect())?, quantile(beside.collect())?))
}

/// Blurs of the hole's edge tried, in leader lengths (SD of the position
/// errors).
const HOLE_BLURS: [f64; 6] = [0.01, 0.02, 0.05, 0.1, 0.2, 0.4];
/// Densities left inside the hole tried (intruders, errors the blur does
/// not explain).
const HOLE_EPS: [f64; 4] = [1e-4, 0.01, 0.05, 0.2];
/// Shares of the followers crowding on the edge tried.
const HOLE_EDGE: [f64; 6] = [0.0, 0.1, 0.2, 0.4, 0.6, 0.8];
/// Rounds of coordinate ascent in one window: `(r, s)` on grids with the
/// blur and `ε` held, then the blur and `ε` with `(r, s)` held.
const HOLE_ASCENTS: usize = 3;

/// The density the search starts from: a nearly sharp edge, nearly empty
/// inside, no crowd.
const START_DENSITY: Density = Density {
    sigma: HOLE_BLURS[0],
    eps: HOLE_EPS[0],
    edge: 0.0,
};

/// A hole and the density about it.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Hole {
    r: f64,
    s: f64,
    density: Density,
}

/// The followers in one window and the likelihood of a hole among them.
struct Window {
    points: Vec<(f64, f64)>,
    area: f64,
    /// The largest semi-axes searched (half the window).
    r_max: f64,
    s_max: f64,
    /// Scratch: the points' edge distances.
    d: Vec<f64>,
}

impl Window {
    fn new(points: &[(f64, f64)], w_r: f64, w_s: f64) -> Self {
        let points: Vec<(f64, f64)> = points
            .iter()
            .copied()
            .filter(|(xi, eta)| *xi >= -w_r && eta.abs() <= w_s)
            .collect();
        Self {
            d: vec![0.0; points.len()],
            points,
            area: 2.0 * w_r * w_s,
            r_max: 0.5 * w_r,
            s_max: 0.5 * w_s,
        }
    }

    fn log_l(&mut self, h: Hole) -> f64 {
        for (d, (xi, eta)) in self.d.iter_mut().zip(&self.points) {
            *d = edge_distance(*xi, *eta, h.r, h.s);
        }
        let hole_area = 0.5 * std::f64::consts::PI * h.r * h.s;
        hole_log_likelihood(
            &self.d,
            h.density,
            hole_area,
            half_arc_length(h.r, h.s),
            self.area,
        )
    }

    /// The best `(r, s)` with the blur and `ε` of `h` held, on grids over
    /// `[r_lo, r_hi] × [s_lo, s_hi]` refined about their best point.
    fn best_axes(
        &mut self,
        h: Hole,
        (mut r_lo, mut r_hi): (f64, f64),
        (mut s_lo, mut s_hi): (f64, f64),
    ) -> Hole {
        let mut best = (self.log_l(h), h);
        for _ in 0..=HOLE_REFINEMENTS {
            let (dr, ds) = (
                (r_hi - r_lo) / HOLE_GRID as f64,
                (s_hi - s_lo) / HOLE_GRID as f64,
            );
            // A range of one value (a profile) is tried once.
            let steps = |d: f64| {
                if d > 0.0 {
                    1..=HOLE_GRID
                } else {
                    HOLE_GRID..=HOLE_GRID
                }
            };
            for i in steps(dr) {
                for j in steps(ds) {
                    let trial = Hole {
                        r: r_lo + i as f64 * dr,
                        s: s_lo + j as f64 * ds,
                        ..h
                    };
                    let l = self.log_l(trial);
                    if l > best.0 {
                        best = (l, trial);
                    }
                }
            }
            let b = best.1;
            (r_lo, r_hi) = ((b.r - 2.0 * dr).max(0.0), (b.r + 2.0 * dr).min(self.r_max));
            (s_lo, s_hi) = ((b.s - 2.0 * ds).max(0.0), (b.s + 2.0 * ds).min(self.s_max));
        }
        best.1
    }

    /// The most likely density about the hole of `h`.
    fn best_blur(&mut self, h: Hole) -> Hole {
        let mut best = (f64::NEG_INFINITY, h);
        for sigma in HOLE_BLURS {
            for eps in HOLE_EPS {
                for edge in HOLE_EDGE {
                    let trial = Hole {
                        density: Density { sigma, eps, edge },
                        ..h
                    };
                    let l = self.log_l(trial);
                    if l > best.0 {
                        best = (l, trial);
                    }
                }
            }
        }
        best.1
    }

    /// The most likely hole, from `start`: the axes searched over the whole
    /// window when `wide`, else within a quarter of `start`'s.
    fn most_likely(&mut self, start: Hole, wide: bool) -> Option<Hole> {
        if self.points.len() < PILOT_POINTS {
            return None;
        }
        let mut h = start;
        for ascent in 0..HOLE_ASCENTS {
            let (r_range, s_range) = if wide && ascent == 0 {
                ((0.0, self.r_max), (0.0, self.s_max))
            } else {
                (
                    (0.75 * h.r, (1.25 * h.r).min(self.r_max)),
                    (0.75 * h.s, (1.25 * h.s).min(self.s_max)),
                )
            };
            h = self.best_axes(h, r_range, s_range);
            h = self.best_blur(h);
        }
        Some(h)
    }
}

/// `(r, s)` of the most likely hole among followers `points` (`(ξ, η)` in
/// leader lengths, `ξ < 0`) in the window `[−w_r, 0) × [−w_s, w_s]`.
#[cfg(test)]
fn most_likely_hole(points: &[(f64, f64)], w_r: f64, w_s: f64) -> Option<(f64, f64)> {
    let start = Hole {
        r: 0.25 * w_r,
        s: 0.25 * w_s,
        density: START_DENSITY,
    };
    Window::new(points, w_r, w_s)
        .most_likely(start, true)
        .map(|h| (h.r, h.s))
}

/// The points of `pairs` in leader lengths, behind the leader.
fn points_in_lengths(pairs: &[Pair]) -> Vec<(f64, f64)> {
    pairs
        .iter()
        .filter(|p| p.xi_m < 0.0)
        .map(|p| (p.xi_m / p.leader_lpp_m, p.eta_m / p.leader_lpp_m))
        .collect()
}

/// The most likely hole (`docs/models.md` §1.5.1) and the window it was
/// found in: followers are taken as uniform near the leader, except inside
/// the half ellipse, where their density is a fraction `ε` of it (0 for a
/// rule kept exactly; fitted, so that a few intruders do not shrink the
/// area), and a share of them crowding on its edge; position errors blur
/// both. The window is [`HOLE_WINDOW`] times the estimate of the round
/// before (the first from [`pilot`]), for at most [`HOLE_ROUNDS`] rounds.
fn most_likely_hole_of(points: &[(f64, f64)]) -> Option<(Hole, Window)> {
    let (r, s) = pilot(points)?;
    let mut h = Hole {
        r,
        s,
        density: START_DENSITY,
    };
    let mut window = Window::new(points, HOLE_WINDOW * h.r, HOLE_WINDOW * h.s);
    for round in 0..HOLE_ROUNDS {
        let next = window.most_likely(h, round == 0)?;
        let settled = (next.r / h.r - 1.0).abs() < 1e-3 && (next.s / h.s - 1.0).abs() < 1e-3;
        h = next;
        if settled {
            break;
        }
        window = Window::new(points, HOLE_WINDOW * h.r, HOLE_WINDOW * h.s);
    }
    Some((h, window))
}

/// `(r, s)` in leader lengths by the maximum likelihood of a hole
/// ([`most_likely_hole_of`]).
pub fn hole_in_lengths(pairs: &[Pair]) -> Option<(f64, f64)> {
    most_likely_hole_of(&points_in_lengths(pairs)).map(|(h, _)| (h.r, h.s))
}

/// An estimate and the ends of its interval, `(estimate, low, high)`.
pub type Ranged = (f64, f64, f64);

/// Half the χ² quantile of one degree of freedom at 95 % (3.841/2): how far
/// the profile log-likelihood may fall inside the interval.
const PROFILE_DROP: f64 = 0.5 * 3.841_458_820_694_124;
/// The profile's first step from the estimate, as a fraction of it.
const PROFILE_FIRST_STEP: f64 = 0.001;
/// Its last step (the first doubled nine times).
const PROFILE_LAST_STEP: f64 = 0.512;
/// Halvings of the bracket around each end.
const PROFILE_BISECTIONS: usize = 20;

/// `((r, lo, hi), (s, lo, hi))` in leader lengths: the most likely hole and
/// the 95 % profile-likelihood interval of each semi-axis, with the other
/// semi-axis at its most likely value for each trial value and the density
/// held at the estimate's. Each end is bracketed by steps doubling from
/// 0.1 % out to 51.2 %, then found by [`PROFILE_BISECTIONS`] halvings; an
/// end beyond the last step is that step.
pub fn hole_with_intervals(pairs: &[Pair]) -> Option<(Ranged, Ranged)> {
    let (h, mut window) = most_likely_hole_of(&points_in_lengths(pairs))?;
    let best = window.log_l(h);
    let mut profile = |along_r: bool| {
        let value = if along_r { h.r } else { h.s };
        // How far the log-likelihood falls with the axis at `value (1 + f)`.
        let mut fall = |f: f64| {
            let trial = value * (1.0 + f);
            let (r_range, s_range, fixed) = if along_r {
                let s_range = (0.75 * h.s, (1.25 * h.s).min(window.s_max));
                ((trial, trial), s_range, Hole { r: trial, ..h })
            } else {
                let r_range = (0.75 * h.r, (1.25 * h.r).min(window.r_max));
                (r_range, (trial, trial), Hole { s: trial, ..h })
            };
            let at = window.best_axes(fixed, r_range, s_range);
            best - window.log_l(at)
        };
        let mut ends = [value, value];
        for (end, sign) in ends.iter_mut().zip([-1.0, 1.0]) {
            let (mut inside, mut outside) = (0.0, None);
            let mut f = PROFILE_FIRST_STEP;
            while f <= PROFILE_LAST_STEP {
                if fall(sign * f) > PROFILE_DROP {
                    outside = Some(f);
                    break;
                }
                inside = f;
                f *= 2.0;
            }
            if let Some(mut out) = outside {
                for _ in 0..PROFILE_BISECTIONS {
                    let mid = 0.5 * (inside + out);
                    if fall(sign * mid) > PROFILE_DROP {
                        out = mid;
                    } else {
                        inside = mid;
                    }
                }
            }
            *end = value * (1.0 + sign * inside);
        }
        (value, ends[0], ends[1])
    };
    let r = profile(true);
    let s = profile(false);
    Some((r, s))
}

#[cfg(test)]
mod tests;
