use super::*;

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn a_straight_line_maps_chainage_and_offset_to_x_and_y() {
    let c = Centreline::straight(5000.0);
    assert_eq!(c.to_plane(1234.5, 67.25), [1234.5, 67.25]);
    assert!(c.is_straight());
    assert_eq!(c.length_m(), 5000.0);
}

#[test]
fn a_right_angle_to_starboard_is_rounded_by_hand() {
    // East 1000 m, then south 1000 m, R = 200 m: t = 200 m, arc 314.159 m,
    // centre at (800, −200).
    let c = Centreline::new(&[[0.0, 0.0], [1000.0, 0.0], [1000.0, -1000.0]], Some(200.0)).unwrap();
    let arc_m = std::f64::consts::FRAC_PI_2 * 200.0;
    assert!(close(c.length_m(), 800.0 + arc_m + 800.0, 1e-9));
    let start = c.at(800.0);
    assert!(close(start.x_m, 800.0, 1e-9) && close(start.y_m, 0.0, 1e-9));
    let mid = c.at(800.0 + 0.5 * arc_m);
    // 45° round the arc from the top of a circle about (800, −200).
    let h = 200.0 * std::f64::consts::FRAC_1_SQRT_2;
    assert!(close(mid.x_m, 800.0 + h, 1e-9) && close(mid.y_m, -200.0 + h, 1e-9));
    assert!(close(mid.heading_rad, -std::f64::consts::FRAC_PI_4, 1e-12));
    assert!(close(mid.curvature_per_m, -1.0 / 200.0, 1e-15));
    let end = c.at(c.length_m());
    assert!(close(end.x_m, 1000.0, 1e-9) && close(end.y_m, -1000.0, 1e-9));
    // Port of a ship heading −45° is north-east.
    let p = mid.offset(10.0);
    assert!(close(p[0], mid.x_m + 10.0 * h / 200.0, 1e-9));
    assert!(close(p[1], mid.y_m + 10.0 * h / 200.0, 1e-9));
    assert_eq!(c.corners().len(), 1);
    assert!(close(c.corners()[0].start_m, 800.0, 1e-9));
    assert!(close(c.corners()[0].end_m, 800.0 + arc_m, 1e-9));
}

#[test]
fn the_path_is_continuous_across_piece_ends() {
    let c = Centreline::new(
        &[
            [0.0, 0.0],
            [4000.0, 0.0],
            [7000.0, 2000.0],
            [9000.0, 1000.0],
        ],
        Some(1500.0),
    )
    .unwrap();
    for corner in c.corners() {
        for s in [corner.start_m, corner.end_m] {
            let (a, b) = (c.at(s - 1e-6), c.at(s + 1e-6));
            assert!(close(a.x_m, b.x_m, 1e-5) && close(a.y_m, b.y_m, 1e-5));
            assert!(close(a.heading_rad, b.heading_rad, 1e-8));
        }
    }
    // The path length is the legs less 2t plus the arcs, corner by corner.
    let legs = 4000.0 + 2000f64.hypot(3000.0) + 1000f64.hypot(2000.0);
    let mut expected = legs;
    for corner in c.corners() {
        let d = corner.turn_rad.abs();
        expected += 1500.0 * d - 2.0 * 1500.0 * (0.5 * d).tan();
    }
    assert!(close(c.length_m(), expected, 1e-6));
    assert!(c.corners()[0].turn_rad > 0.0 && c.corners()[1].turn_rad < 0.0);
}

#[test]
fn bad_centrelines_name_the_point_or_corner() {
    use CentrelineError::*;
    assert_eq!(Centreline::new(&[[0.0, 0.0]], None), Err(TooFewPoints(1)));
    assert_eq!(
        Centreline::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 0.0]], None),
        Err(RepeatedPoint(1))
    );
    assert_eq!(
        Centreline::new(&[[0.0, 0.0], [100.0, 0.0], [50.0, 0.0]], Some(10.0)),
        Err(Reversal(1))
    );
    assert!(matches!(
        Centreline::new(&[[0.0, 0.0], [100.0, 0.0], [100.0, 100.0]], None),
        Err(NoRadius(1, d)) if close(d, 90.0, 1e-9)
    ));
    // t = 200 m on a 150 m leg.
    let e = Centreline::new(&[[0.0, 0.0], [150.0, 0.0], [150.0, 500.0]], Some(200.0)).unwrap_err();
    assert!(
        matches!(
            e,
            ArcDoesNotFit {
                corner: 1,
                leg_start: 0,
                shared: false,
                ..
            }
        ),
        "{e:?}"
    );
    assert!(e.to_string().contains("corner 1"), "{e}");
    // A figure of four points that crosses itself.
    assert_eq!(
        Centreline::new(
            &[[0.0, 0.0], [100.0, 0.0], [100.0, 100.0], [50.0, -50.0]],
            Some(1.0)
        ),
        Err(SelfIntersecting(0, 2))
    );
    assert_eq!(
        Centreline::new(&[[0.0, 0.0], [f64::NAN, 0.0]], None),
        Err(NotFinite(1))
    );
}

#[test]
fn bends_are_found_in_a_stretch_and_touching_ones_are_straight() {
    let c = Centreline::new(&[[0.0, 0.0], [1000.0, 0.0], [1000.0, -1000.0]], Some(200.0)).unwrap();
    // The arc runs from 800 to 800 + 100π.
    assert!(c.bends_within(700.0, 800.0));
    assert!(!c.bends_within(0.0, 799.0));
    assert!(c.bends_within(1000.0, 1200.0));
    assert!(!c.bends_within(1115.0, 1400.0));
    assert_eq!(c.max_curvature_per_m(0.0, 800.0), 0.0);
    assert_eq!(c.max_curvature_per_m(0.0, 801.0), 1.0 / 200.0);
}

#[test]
fn collinear_points_need_no_radius() {
    let c = Centreline::new(&[[0.0, 0.0], [10.0, 10.0], [20.0, 20.0]], None).unwrap();
    assert!(c.is_straight());
    assert!(close(c.length_m(), 20.0 * 2f64.sqrt(), 1e-9));
    assert_eq!(c.max_curvature_per_m(0.0, 100.0), 0.0);
}
