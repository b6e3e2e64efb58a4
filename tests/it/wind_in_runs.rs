//! Wind as a condition of a run : drift is zero without wind and
//! grows with wind speed; ships' areas widen by their swept width; bad
//! `[wind]` keys are named.

use crate::common::Case;
use fairway::scenario::resolve;
use fairway::sim::engine::Simulation;

fn with_wind(
    case: &Case,
    wind: &str,
) -> Result<fairway::scenario::Scenario, fairway::scenario::ScenarioError> {
    resolve::parse("wind.toml", &format!("{}\n[wind]\n{wind}\n", case.toml()))
}

#[test]
fn drift_is_zero_without_wind_and_grows_with_it() {
    let case = Case::fixed(400.0, "earliest");
    let drift = |speed: f64| {
        with_wind(&case, &format!("speed_mps = {speed}\nfrom_deg = 90"))
            .unwrap()
            .reference
            .wind
            .unwrap()
            .drift_deg
    };
    assert_eq!(drift(0.0), 0.0);
    let (d10, d20, d30) = (drift(10.0), drift(20.0), drift(30.0));
    assert!(0.0 < d10 && d10 < d20 && d20 < d30, "{d10} {d20} {d30}");
    // A head wind pushes nothing sideways.
    let head = with_wind(&case, "speed_mps = 30\nfrom_deg = 0").unwrap();
    assert_eq!(head.reference.wind.unwrap().drift_deg, 0.0);
}

#[test]
fn ships_areas_widen_by_their_swept_width() {
    // Median particulars, so that each ship's depth is Table 2's for its
    // length and the drift can be worked out again below.
    let text = Case::fixed(400.0, "earliest")
        .toml()
        .replace("[fleet]\n", "[fleet]\nparticulars = \"median\"\n");
    let calm = resolve::parse("calm.toml", &text).unwrap();
    let windy = resolve::parse(
        "wind.toml",
        &format!("{text}\n[wind]\nspeed_mps = 30\nfrom_deg = 90\nship_type = \"ferry\"\n"),
    )
    .unwrap();
    let (mut a, mut b) = (Simulation::new(&calm), Simulation::new(&windy));
    for _ in 0..200 {
        a.step();
        b.step();
    }
    // Same seed, same particulars: each ship's s grows in the wind by its
    // own extra swept width, exactly, and its bank clearance (s/2 by
    // default) by half of it; r does not change.
    let wind = windy.wind.unwrap();
    for (x, y) in a.ships().iter().zip(b.ships()) {
        assert_eq!(x.id, y.id);
        assert_eq!(x.r_m, y.r_m);
        let hull = fairway::model::wind::drift::HullDimensions {
            lpp_m: x.lpp_m,
            loa_m: x.loa_m,
            breadth_m: x.breadth_m,
            depth_m: fairway::fleet::particulars::ShipParticulars::median(x.lpp_m).depth_m,
        };
        let extra = fairway::model::wind::drift::wind_effect(&wind, &hull, x.desired_speed_mps)
            .extra_width_m;
        assert!(extra > 1.0, "ship {}: extra {extra}", x.id);
        assert!(
            (y.s_m - x.s_m - extra).abs() < 1e-9,
            "ship {}: {} vs {} + {extra}",
            x.id,
            y.s_m,
            x.s_m
        );
        assert!(
            (y.y_min_m - x.y_min_m - extra / 2.0).abs() < 1e-9,
            "bank clearance widens by half"
        );
    }
    assert_eq!(b.counters().intrusions, 0);
}

#[test]
fn bad_wind_keys_are_named() {
    let case = Case::fixed(400.0, "earliest");
    let e = with_wind(&case, "speed_mps = -1\nfrom_deg = 90").unwrap_err();
    assert_eq!(e.key, "wind.speed_mps");
    let e = with_wind(
        &case,
        "speed_mps = 10\nfrom_deg = 90\nship_type = \"liner\"",
    )
    .unwrap_err();
    assert_eq!(e.key, "wind.ship_type");
    assert!(e.message.contains("use one of ferry"));
    let e = with_wind(&case, "speed_mps = 10").unwrap_err();
    assert!(e.message.contains("from_deg"), "{e}");
}
