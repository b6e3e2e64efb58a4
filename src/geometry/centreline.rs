//! A fairway's centreline: straight legs joined by circular arcs
//! (`docs/simulator.md` §7).
//!
//! The user gives the corners of a polyline in a local metric frame (x east,
//! y north) and one bend radius `R`. Each corner that turns by `δ` is
//! rounded by an arc of radius `R` tangent to both legs; it starts
//! `t = R tan(|δ|/2)` before the corner and ends `t` after it, and is
//! `R |δ|` long. The path is then parametrised by its **chainage** `s`
//! (length along it from the first point) and a ship's place by `(s, n)`,
//! `n` the offset to port (left of the direction of increasing chainage).

use crate::model::frame::Heading;

/// Corners that turn by less than this (rad) are straight: no arc.
pub const STRAIGHT_TURN_RAD: f64 = 1e-12;
/// Two consecutive points closer than this (m) are the same point.
pub const REPEATED_POINT_M: f64 = 1e-3;
/// Most points a centreline may have (the self-intersection check is
/// quadratic in them).
pub const MAX_POINTS: usize = 10_000;

/// What is wrong with a centreline. Points and corners are numbered from 0
/// in the order given.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CentrelineError {
    /// Fewer than two points.
    #[error("needs at least two points, got {0}")]
    TooFewPoints(usize),
    /// More than [`MAX_POINTS`].
    #[error("has {0} points; at most {MAX_POINTS} are allowed")]
    TooManyPoints(usize),
    /// A coordinate that is not a finite number.
    #[error("point {0} is not finite")]
    NotFinite(usize),
    /// Two consecutive points at the same place.
    #[error("points {0} and {next} are the same point (closer than {REPEATED_POINT_M} m)", next = .0 + 1)]
    RepeatedPoint(usize),
    /// A corner that turns back on itself.
    #[error("corner {0} turns back by 180°")]
    Reversal(usize),
    /// Corners but no radius to round them with.
    #[error("corner {0} turns by {1:.2}°; give bend_radius_m to round the corners")]
    NoRadius(usize, f64),
    /// The arcs of a leg's two corners need more than its length.
    #[error(
        "has no room for the arc at corner {corner}: radius {radius_m} m turning {turn_deg:.2}° needs \
         {needed_m:.1} m of the leg from point {leg_start} to point {} ({leg_m:.1} m long{})",
        .leg_start + 1,
        if *.shared { ", shared with the next corner's arc" } else { "" }
    )]
    ArcDoesNotFit {
        /// The corner (its point number).
        corner: usize,
        /// The bend radius, m.
        radius_m: f64,
        /// The corner's turn, degrees.
        turn_deg: f64,
        /// The leg the arc runs along.
        leg_start: usize,
        /// What the arcs need of that leg, m.
        needed_m: f64,
        /// The leg's length, m.
        leg_m: f64,
        /// Whether the other end of the leg also has an arc.
        shared: bool,
    },
    /// Two legs that are not neighbours cross or touch.
    #[error("crosses itself: the leg from point {0} meets the leg from point {1}")]
    SelfIntersecting(usize, usize),
}

/// One piece of the path.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Piece {
    /// A straight leg from `start` along `heading`.
    Line { start: [f64; 2], heading: Heading },
    /// An arc of `radius_m` about `centre`, starting at heading `start_rad`
    /// and turning to port (`turn = +1`) or starboard (`−1`).
    Arc {
        centre: [f64; 2],
        radius_m: f64,
        start_rad: f64,
        turn: f64,
    },
}

/// A piece and where it lies along the path.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Placed {
    s0_m: f64,
    length_m: f64,
    piece: Piece,
}

/// A point of the path with its direction and curvature.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathPoint {
    /// Plane position, m.
    pub x_m: f64,
    /// Plane position, m.
    pub y_m: f64,
    /// Direction of increasing chainage, rad from +x towards +y.
    pub heading_rad: f64,
    /// Signed curvature, 1/m: positive where the path turns to port.
    pub curvature_per_m: f64,
}

impl PathPoint {
    /// The plane position at offset `n_m` to port of this point.
    pub fn offset(&self, n_m: f64) -> [f64; 2] {
        let (sin, cos) = self.heading_rad.sin_cos();
        [self.x_m - n_m * sin, self.y_m + n_m * cos]
    }
}

/// A corner of the centreline as rounded.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Corner {
    /// The corner's point number.
    pub point: usize,
    /// Chainage where its arc starts, m.
    pub start_m: f64,
    /// Chainage where its arc ends, m.
    pub end_m: f64,
    /// Its turn, rad (positive to port).
    pub turn_rad: f64,
}

/// A centreline with its corners rounded.
#[derive(Debug, Clone, PartialEq)]
pub struct Centreline {
    pieces: Vec<Placed>,
    corners: Vec<Corner>,
    radius_m: Option<f64>,
    length_m: f64,
    /// Points given (the corners are numbered among them).
    point_count: usize,
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// Whether the closed segments `ab` and `cd` meet.
fn segments_meet(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let d1 = cross(sub(b, a), sub(c, a));
    let d2 = cross(sub(b, a), sub(d, a));
    let d3 = cross(sub(d, c), sub(a, c));
    let d4 = cross(sub(d, c), sub(b, c));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    let on = |p: [f64; 2], q: [f64; 2], r: [f64; 2], side: f64| {
        side == 0.0
            && r[0] >= p[0].min(q[0])
            && r[0] <= p[0].max(q[0])
            && r[1] >= p[1].min(q[1])
            && r[1] <= p[1].max(q[1])
    };
    on(a, b, c, d1) || on(a, b, d, d2) || on(c, d, a, d3) || on(c, d, b, d4)
}

impl Centreline {
    /// A straight centreline of `length_m` along +x from the origin: the
    /// straight fairway of the earlier scenarios.
    pub fn straight(length_m: f64) -> Self {
        Self {
            pieces: vec![Placed {
                s0_m: 0.0,
                length_m,
                piece: Piece::Line {
                    start: [0.0, 0.0],
                    heading: Heading::ALONG_X,
                },
            }],
            corners: Vec::new(),
            radius_m: None,
            length_m,
            point_count: 2,
        }
    }

    /// The path through `points`, each corner rounded with `radius_m`.
    ///
    /// ```
    /// use fairway::geometry::centreline::Centreline;
    /// // A right-angle bend rounded with R = 100 m: each leg gives up
    /// // t = R tan 45° = 100 m and the arc is π/2 · 100 = 157.08 m long.
    /// let c = Centreline::new(&[[0.0, 0.0], [1000.0, 0.0], [1000.0, 1000.0]], Some(100.0))?;
    /// assert!((c.length_m() - (900.0 + 900.0 + 157.0796)).abs() < 1e-3);
    /// // Half way round the arc: 45° heading, on the arc's midpoint.
    /// let mid = c.at(900.0 + 78.5398);
    /// assert!((mid.heading_rad.to_degrees() - 45.0).abs() < 1e-3);
    /// assert!((mid.curvature_per_m - 0.01).abs() < 1e-12);
    /// # Ok::<(), fairway::geometry::centreline::CentrelineError>(())
    /// ```
    pub fn new(points: &[[f64; 2]], radius_m: Option<f64>) -> Result<Self, CentrelineError> {
        let n = points.len();
        if n < 2 {
            return Err(CentrelineError::TooFewPoints(n));
        }
        if n > MAX_POINTS {
            return Err(CentrelineError::TooManyPoints(n));
        }
        if let Some(i) = points
            .iter()
            .position(|p| !p[0].is_finite() || !p[1].is_finite())
        {
            return Err(CentrelineError::NotFinite(i));
        }
        let legs: Vec<[f64; 2]> = points.windows(2).map(|w| sub(w[1], w[0])).collect();
        let lengths: Vec<f64> = legs.iter().map(|d| d[0].hypot(d[1])).collect();
        if let Some(i) = lengths.iter().position(|&l| l < REPEATED_POINT_M) {
            return Err(CentrelineError::RepeatedPoint(i));
        }
        // Turn and tangent length at each point (0 at the two ends).
        let mut turns = vec![0.0; n];
        let mut tangents_m = vec![0.0; n];
        for i in 1..n - 1 {
            let (a, b) = (legs[i - 1], legs[i]);
            let turn = cross(a, b).atan2(dot(a, b));
            if turn.abs() < STRAIGHT_TURN_RAD {
                continue;
            }
            if std::f64::consts::PI - turn.abs() < 1e-9 {
                return Err(CentrelineError::Reversal(i));
            }
            let Some(radius_m) = radius_m else {
                return Err(CentrelineError::NoRadius(i, turn.to_degrees()));
            };
            turns[i] = turn;
            tangents_m[i] = radius_m * (0.5 * turn.abs()).tan();
        }
        for i in 0..n - 1 {
            let needed_m = tangents_m[i] + tangents_m[i + 1];
            if needed_m > lengths[i] {
                let corner = if tangents_m[i + 1] > 0.0 { i + 1 } else { i };
                return Err(CentrelineError::ArcDoesNotFit {
                    corner,
                    radius_m: radius_m.unwrap_or(0.0),
                    turn_deg: turns[corner].to_degrees(),
                    leg_start: i,
                    needed_m,
                    leg_m: lengths[i],
                    shared: tangents_m[i] > 0.0 && tangents_m[i + 1] > 0.0,
                });
            }
        }
        for i in 0..n - 1 {
            for j in i + 2..n - 1 {
                if segments_meet(points[i], points[i + 1], points[j], points[j + 1]) {
                    return Err(CentrelineError::SelfIntersecting(i, j));
                }
            }
        }
        let mut pieces = Vec::new();
        let mut corners = Vec::new();
        let mut s_m = 0.0;
        for i in 0..n - 1 {
            let heading_rad = legs[i][1].atan2(legs[i][0]);
            let heading = Heading {
                cos: legs[i][0] / lengths[i],
                sin: legs[i][1] / lengths[i],
            };
            let start = [
                points[i][0] + tangents_m[i] * heading.cos,
                points[i][1] + tangents_m[i] * heading.sin,
            ];
            let line_m = lengths[i] - tangents_m[i] - tangents_m[i + 1];
            if line_m > 0.0 {
                pieces.push(Placed {
                    s0_m: s_m,
                    length_m: line_m,
                    piece: Piece::Line { start, heading },
                });
                s_m += line_m;
            }
            if let (Some(radius_m), true) = (radius_m, tangents_m[i + 1] > 0.0) {
                let turn = turns[i + 1].signum();
                let arc_start = [
                    start[0] + line_m * heading.cos,
                    start[1] + line_m * heading.sin,
                ];
                let arc_m = radius_m * turns[i + 1].abs();
                pieces.push(Placed {
                    s0_m: s_m,
                    length_m: arc_m,
                    piece: Piece::Arc {
                        centre: [
                            arc_start[0] - turn * radius_m * heading.sin,
                            arc_start[1] + turn * radius_m * heading.cos,
                        ],
                        radius_m,
                        start_rad: heading_rad,
                        turn,
                    },
                });
                corners.push(Corner {
                    point: i + 1,
                    start_m: s_m,
                    end_m: s_m + arc_m,
                    turn_rad: turns[i + 1],
                });
                s_m += arc_m;
            }
        }
        Ok(Self {
            pieces,
            radius_m: if corners.is_empty() { None } else { radius_m },
            corners,
            length_m: s_m,
            point_count: n,
        })
    }

    /// The same path sailed the other way: chainage `s` becomes `L − s`,
    /// the offset to port `n` becomes `−n`, every arc turns the other way
    /// about the same centre, and corner `i` of `n` points becomes corner
    /// `n − 1 − i`.
    pub fn reversed(&self) -> Self {
        let l = self.length_m;
        let pieces = self
            .pieces
            .iter()
            .rev()
            .map(|p| {
                let piece = match p.piece {
                    Piece::Line { start, heading } => Piece::Line {
                        start: [
                            start[0] + p.length_m * heading.cos,
                            start[1] + p.length_m * heading.sin,
                        ],
                        heading: Heading {
                            cos: -heading.cos,
                            sin: -heading.sin,
                        },
                    },
                    Piece::Arc {
                        centre,
                        radius_m,
                        start_rad,
                        turn,
                    } => Piece::Arc {
                        centre,
                        radius_m,
                        start_rad: start_rad + turn * p.length_m / radius_m + std::f64::consts::PI,
                        turn: -turn,
                    },
                };
                Placed {
                    s0_m: l - p.s0_m - p.length_m,
                    length_m: p.length_m,
                    piece,
                }
            })
            .collect();
        let corners = self
            .corners
            .iter()
            .rev()
            .map(|c| Corner {
                point: self.point_count - 1 - c.point,
                start_m: l - c.end_m,
                end_m: l - c.start_m,
                turn_rad: -c.turn_rad,
            })
            .collect();
        Self {
            pieces,
            corners,
            radius_m: self.radius_m,
            length_m: l,
            point_count: self.point_count,
        }
    }

    /// Length along the path, m.
    pub fn length_m(&self) -> f64 {
        self.length_m
    }

    /// The rounded corners, in order.
    pub fn corners(&self) -> &[Corner] {
        &self.corners
    }

    /// The bend radius, if the path has a bend.
    pub fn bend_radius_m(&self) -> Option<f64> {
        self.radius_m
    }

    /// Whether the path is one straight line.
    pub fn is_straight(&self) -> bool {
        self.corners.is_empty()
    }

    fn piece_at(&self, s_m: f64) -> &Placed {
        let i = self.pieces.partition_point(|p| p.s0_m <= s_m);
        &self.pieces[i.saturating_sub(1)]
    }

    /// The path at chainage `s_m`; beyond either end the end pieces are
    /// continued (straight, or along their arc).
    pub fn at(&self, s_m: f64) -> PathPoint {
        let placed = self.piece_at(s_m);
        let u_m = s_m - placed.s0_m;
        match placed.piece {
            Piece::Line { start, heading } => PathPoint {
                x_m: start[0] + u_m * heading.cos,
                y_m: start[1] + u_m * heading.sin,
                heading_rad: heading.sin.atan2(heading.cos),
                curvature_per_m: 0.0,
            },
            Piece::Arc {
                centre,
                radius_m,
                start_rad,
                turn,
            } => {
                let heading_rad = start_rad + turn * u_m / radius_m;
                // The centre lies at `turn · R` to port of the path.
                let (sin, cos) = heading_rad.sin_cos();
                PathPoint {
                    x_m: centre[0] + turn * radius_m * sin,
                    y_m: centre[1] - turn * radius_m * cos,
                    heading_rad,
                    curvature_per_m: turn / radius_m,
                }
            }
        }
    }

    /// Plane position of the place `(s_m, n_m)`: chainage and offset to port.
    pub fn to_plane(&self, s_m: f64, n_m: f64) -> [f64; 2] {
        self.at(s_m).offset(n_m)
    }

    /// Whether any arc touches the chainage interval `[a_m, b_m]`: where
    /// none does, the stretch is one straight leg and the engine's
    /// coordinates are the plane's up to a rigid motion.
    pub fn bends_within(&self, a_m: f64, b_m: f64) -> bool {
        self.corners
            .iter()
            .any(|c| c.start_m <= b_m && c.end_m >= a_m)
    }

    /// The largest |curvature| met on the chainage interval `[a_m, b_m]`, 1/m.
    pub fn max_curvature_per_m(&self, a_m: f64, b_m: f64) -> f64 {
        // Strictly inside: a section that only touches an arc's end is straight.
        let bend = self
            .corners
            .iter()
            .any(|c| c.start_m < b_m && c.end_m > a_m);
        match (bend, self.radius_m) {
            (true, Some(r)) => 1.0 / r,
            _ => 0.0,
        }
    }

    /// Chainages along the path at most `step_m` apart, with every piece's
    /// ends, from 0 to the length.
    pub fn sample(&self, step_m: f64) -> Vec<f64> {
        let mut out = Vec::new();
        for p in &self.pieces {
            let k = (p.length_m / step_m).ceil().max(1.0) as usize;
            for j in 0..k {
                out.push(p.s0_m + p.length_m * j as f64 / k as f64);
            }
        }
        out.push(self.length_m);
        out
    }
}

#[cfg(test)]
mod tests;
