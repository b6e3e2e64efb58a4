//! Blocking areas and hulls as `parry2d` shapes (`docs/simulator.md` §2).
//!
//! parry has no ellipse, so the half ellipse is a convex polygon that
//! **contains** it: its edges are tangent to the ellipse, and it lies inside
//! the ellipse scaled by `1/cos(π/(2n))`. A polygon that contained less
//! could let a bow in. The hull is a rectangle `LOA × B` behind the bow.
//! Shapes are built in the ship's bow frame (ξ ahead, η to port), in f32 as
//! parry2d uses; callers place them with a [`Pose`] relative to a nearby
//! origin so that f32 keeps millimetre precision.

use parry2d::math::{Pose, Vector};
use parry2d::shape::{ConvexPolygon, Cuboid};

/// Tangent edges on the curved side of a half-ellipse polygon.
pub const HALF_ELLIPSE_EDGES: usize = 24;

/// How far the containing polygon reaches beyond the ellipse, as a factor
/// on both semi-axes: `1 / cos(π / (2n))` for `n` tangent edges.
pub fn containing_polygon_overshoot(edges: usize) -> f64 {
    1.0 / (std::f64::consts::PI / (2.0 * edges as f64)).cos()
}

/// A convex polygon that contains the half ellipse
/// `{ξ ≤ 0, (ξ/r)² + (η/s)² ≤ 1}` and is tangent to it on `edges` edges.
///
/// The unit half disc `ξ ≤ 0` is circumscribed by tangents at angles
/// `θ_k = 90° + k·180°/n`; consecutive tangents meet at radius
/// `1/cos(90°/n)`, midway between the tangent points. Scaling by `(r, s)`
/// maps tangents of the disc to tangents of the ellipse.
pub fn half_ellipse_polygon(r_m: f64, s_m: f64, edges: usize) -> ConvexPolygon {
    let half_step = std::f64::consts::PI / (2.0 * edges as f64);
    let radius = containing_polygon_overshoot(edges);
    let mut points = Vec::with_capacity(edges + 2);
    // Counter-clockwise: from the port end of the bow line, round the back,
    // to the starboard end.
    points.push(Vector::new(0.0, s_m as f32));
    for k in 0..edges {
        let theta = std::f64::consts::FRAC_PI_2 + (2 * k + 1) as f64 * half_step;
        points.push(Vector::new(
            (r_m * radius * theta.cos()) as f32,
            (s_m * radius * theta.sin()) as f32,
        ));
    }
    points.push(Vector::new(0.0, -s_m as f32));
    ConvexPolygon::from_convex_polyline(points).expect("a half-ellipse polygon is convex")
}

/// A convex polygon inscribed in the same half ellipse: its vertices lie on
/// the ellipse, so every point inside it is inside the area. The reference
/// for the dangerous direction (an analytic area too small lets bows in).
pub fn inscribed_half_ellipse_polygon(r_m: f64, s_m: f64, edges: usize) -> ConvexPolygon {
    let step = std::f64::consts::PI / edges as f64;
    let points = (0..=edges)
        .map(|k| {
            let theta = std::f64::consts::FRAC_PI_2 + k as f64 * step;
            Vector::new((r_m * theta.cos()) as f32, (s_m * theta.sin()) as f32)
        })
        .collect();
    ConvexPolygon::from_convex_polyline(points).expect("an inscribed polygon is convex")
}

/// How far inside the ellipse the inscribed polygon may fall, as a factor on
/// both semi-axes: `cos(π / (2n))` for `n` chords.
pub fn inscribed_polygon_shortfall(edges: usize) -> f64 {
    (std::f64::consts::PI / (2.0 * edges as f64)).cos()
}

/// The hull rectangle `LOA × B`, as a cuboid centred `LOA/2` behind the bow.
/// Returns the shape and its centre's offset from the bow along ξ.
pub fn hull_cuboid(loa_m: f64, breadth_m: f64) -> (Cuboid, f64) {
    (
        Cuboid::new(Vector::new((loa_m / 2.0) as f32, (breadth_m / 2.0) as f32)),
        -loa_m / 2.0,
    )
}

/// The pose of a bow at `(x_m, y_m)`, heading along +x, relative to an
/// origin `(origin_x_m, origin_y_m)` near the query (f32 precision).
pub fn bow_pose(x_m: f64, y_m: f64, origin_x_m: f64, origin_y_m: f64) -> Pose {
    turned_bow_pose(x_m, y_m, 0.0, origin_x_m, origin_y_m)
}

/// The same with the ship heading `heading_rad` from `+x` towards `+y`.
pub fn turned_bow_pose(
    x_m: f64,
    y_m: f64,
    heading_rad: f64,
    origin_x_m: f64,
    origin_y_m: f64,
) -> Pose {
    Pose::new(
        Vector::new((x_m - origin_x_m) as f32, (y_m - origin_y_m) as f32),
        heading_rad as f32,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use parry2d::query::PointQuery;

    #[test]
    fn overshoot_by_hand() {
        // n = 24: 1/cos(3.75°) = 1.002146.
        assert!((containing_polygon_overshoot(24) - 1.002_146).abs() < 1e-6);
    }

    #[test]
    fn the_inscribed_polygon_falls_short_by_the_stated_factor() {
        // n = 4 chords of the unit half disc subtend 45° each: their
        // midpoints lie at cos 22.5° = 0.923 880.
        assert!((inscribed_polygon_shortfall(4) - 0.923_879_53).abs() < 1e-8);
        // And on the polygon itself: the midpoint of its first chord.
        let inner = inscribed_half_ellipse_polygon(1.0, 1.0, 4);
        let p = inner.points();
        let (mx, my) = ((p[1].x + p[2].x) / 2.0, (p[1].y + p[2].y) / 2.0);
        let radius = f64::from(mx.hypot(my));
        assert!(
            (radius - inscribed_polygon_shortfall(4)).abs() < 1e-6,
            "{radius}"
        );
    }

    #[test]
    fn polygon_contains_the_ellipse_boundary() {
        let (r_m, s_m) = (200.0, 110.0);
        let poly = half_ellipse_polygon(r_m, s_m, HALF_ELLIPSE_EDGES);
        let pose = Pose::identity();
        for k in 0..=360 {
            // Points just inside the boundary of the half ellipse.
            let t = std::f64::consts::FRAC_PI_2 + std::f64::consts::PI * k as f64 / 360.0;
            let p = Vector::new(
                (0.9999 * r_m * t.cos()) as f32,
                (0.9999 * s_m * t.sin()) as f32,
            );
            assert!(poly.contains_point(&pose, p), "{p:?}");
        }
    }

    #[test]
    fn hull_sits_behind_the_bow() {
        let (hull, centre_xi_m) = hull_cuboid(27.8, 6.0);
        let pose = bow_pose(1000.0 + centre_xi_m, 50.0, 1000.0, 50.0);
        assert!(hull.contains_point(&pose, Vector::new(-1.0, 0.0)));
        assert!(hull.contains_point(&pose, Vector::new(-27.0, 2.9)));
        assert!(!hull.contains_point(&pose, Vector::new(0.5, 0.0)));
        assert!(!hull.contains_point(&pose, Vector::new(-10.0, 3.1)));
    }
}
