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
    let case = Case::fixed(400.0, "earliest");
    let calm = case.scenario();
    let windy = with_wind(
        &case,
        "speed_mps = 30\nfrom_deg = 90\nship_type = \"ferry\"",
    )
    .unwrap();
    let (mut a, mut b) = (Simulation::new(&calm), Simulation::new(&windy));
    for _ in 0..200 {
        a.step();
        b.step();
    }
    // Same seed, same particulars: each ship's s grows in the wind, r does not.
    for (x, y) in a.ships().iter().zip(b.ships()) {
        assert_eq!(x.id, y.id);
        assert_eq!(x.r_m, y.r_m);
        assert!(y.s_m > x.s_m, "ship {}: {} vs {}", x.id, y.s_m, x.s_m);
        assert!(y.y_min_m > x.y_min_m, "bank clearance widens too");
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
