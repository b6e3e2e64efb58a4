//! The analytic blocking test (the engine's fast path) against the parry
//! query on the containing polygon (`docs/simulator.md` §2).

use fairway::blocking::rule::PlacedArea;
use fairway::blocking::shapes::{
    HALF_ELLIPSE_EDGES, bow_pose, containing_polygon_overshoot, half_ellipse_polygon,
};
use parry2d::math::Vector;
use parry2d::query::PointQuery;
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// Inside the ellipse ⇒ inside the parry polygon (the polygon never lets
    /// a bow in); inside the polygon ⇒ inside the ellipse scaled by the
    /// polygon's overshoot (they differ only in that thin sliver).
    #[test]
    fn analytic_test_agrees_with_parry(
        r_m in 20.0f64..2000.0,
        s_over_r in 0.2f64..1.0,
        x_m in 0.0f64..20_000.0,
        y_m in 0.0f64..2000.0,
        dx in -1.2f64..0.2,
        dy in -1.2f64..1.2,
    ) {
        let s_m = s_over_r * r_m;
        let area = PlacedArea { x_m, y_m, r_m, s_m };
        let (px, py) = (x_m + dx * r_m, y_m + dy * s_m);
        let polygon = half_ellipse_polygon(r_m, s_m, HALF_ELLIPSE_EDGES);
        // Place the shape relative to the bow itself so that f32 keeps precision.
        let pose = bow_pose(x_m, y_m, x_m, y_m);
        let point = Vector::new((px - x_m) as f32, (py - y_m) as f32);
        let in_parry = polygon.contains_point(&pose, point);
        let q = (dx * dx + dy * dy).sqrt();
        // Stay clear of the boundaries by the f32 resolution of the polygon.
        let clear = 1e-4;
        if area.contains(px, py) && q < 1.0 - clear && dx < -clear {
            prop_assert!(in_parry, "inside the ellipse but not the polygon");
        }
        let overshoot = containing_polygon_overshoot(HALF_ELLIPSE_EDGES);
        if in_parry {
            prop_assert!(dx <= clear && q <= overshoot + clear,
                "in the polygon but beyond the overshoot: dx {dx}, q {q}");
        }
        if !in_parry && dx < -clear {
            prop_assert!(!area.contains(px, py) || q > 1.0 - clear,
                "outside the polygon but inside the ellipse");
        }
    }
}
