//! The analytic blocking test (the engine's fast path) against parry2d
//! queries on two polygons that bracket the half ellipse
//! (`docs/simulator.md` §2), both ways, aligned and turned:
//!
//! - inside the **inscribed** polygon ⇒ inside the analytic area: an
//!   analytic area that is too small (bows get in) fails here;
//! - outside the **containing** polygon ⇒ outside the analytic area: one
//!   that is too large (ships held for nothing) fails here.

use fairway::blocking::rule::PlacedArea;
use fairway::blocking::shapes::{
    HALF_ELLIPSE_EDGES, containing_polygon_overshoot, half_ellipse_polygon,
    inscribed_half_ellipse_polygon, inscribed_polygon_shortfall, turned_bow_pose,
};
use fairway::model::frame::Heading;
use parry2d::math::Vector;
use parry2d::query::PointQuery;
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn analytic_test_is_bracketed_by_the_parry_polygons(
        r_m in 20.0f64..2000.0,
        s_over_r in 0.2f64..1.0,
        x_m in 0.0f64..20_000.0,
        y_m in 0.0f64..2000.0,
        heading_rad in prop_oneof![Just(0.0), -3.2f64..3.2],
        dxi in -1.2f64..0.2,
        deta in -1.2f64..1.2,
    ) {
        let s_m = s_over_r * r_m;
        let area = PlacedArea { x_m, y_m, r_m, s_m };
        let heading = Heading::from_rad(heading_rad);
        // A point given in the ship's frame (ξ, η), turned into the plane.
        let (xi, eta) = (dxi * r_m, deta * s_m);
        let (px, py) = (
            x_m + heading.cos * xi - heading.sin * eta,
            y_m + heading.sin * xi + heading.cos * eta,
        );
        let analytic = if heading_rad == 0.0 {
            area.contains(px, py)
        } else {
            area.contains_turned(px, py, heading)
        };
        // Shapes placed relative to the bow itself, so that f32 keeps precision.
        let pose = turned_bow_pose(x_m, y_m, heading_rad, x_m, y_m);
        let point = Vector::new((px - x_m) as f32, (py - y_m) as f32);
        let q = (dxi * dxi + deta * deta).sqrt();
        // Stay clear of the boundaries by the f32 resolution of the shapes.
        let clear = 1e-3;
        let inner = inscribed_half_ellipse_polygon(r_m, s_m, HALF_ELLIPSE_EDGES);
        if inner.contains_point(&pose, point) && dxi < -clear && q < 1.0 - clear {
            prop_assert!(analytic, "inside the inscribed polygon but not the area: ξ/r {dxi}, q {q}");
        }
        let outer = half_ellipse_polygon(r_m, s_m, HALF_ELLIPSE_EDGES);
        if !outer.contains_point(&pose, point) && (dxi > clear || q > 1.0 + clear) {
            prop_assert!(!analytic, "outside the containing polygon but in the area: ξ/r {dxi}, q {q}");
        }
        // The two polygons are tight: they differ from the ellipse only in
        // a sliver of known width, so the checks above cover most points.
        if q < inscribed_polygon_shortfall(HALF_ELLIPSE_EDGES) - clear && dxi < -clear {
            prop_assert!(inner.contains_point(&pose, point));
        }
        if q > containing_polygon_overshoot(HALF_ELLIPSE_EDGES) + clear {
            prop_assert!(!outer.contains_point(&pose, point));
        }
    }
}

/// The dangerous direction on a concrete case: an area with `s` a tenth
/// too small is caught by the inscribed polygon.
#[test]
fn an_area_too_small_is_caught_by_the_inscribed_polygon() {
    let (r_m, s_m) = (200.0, 110.0);
    let inner = inscribed_half_ellipse_polygon(r_m, s_m, HALF_ELLIPSE_EDGES);
    let pose = turned_bow_pose(0.0, 0.0, 0.0, 0.0, 0.0);
    // 0.95 s to port, just behind the bow: inside the true area.
    let (px, py) = (-5.0, 0.95 * s_m);
    assert!(inner.contains_point(&pose, Vector::new(px as f32, py as f32)));
    let right = PlacedArea {
        x_m: 0.0,
        y_m: 0.0,
        r_m,
        s_m,
    };
    let too_small = PlacedArea {
        s_m: 0.9 * s_m,
        ..right
    };
    assert!(right.contains(px, py));
    assert!(!too_small.contains(px, py));
}
