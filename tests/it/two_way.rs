//! Two-way traffic: each direction in its starboard half is the one-way run
//! of that half, the totals add up, opposing hulls keep the passing
//! distance (checked with parry in the plane), and bad settings are named.

use fairway::blocking::shapes::{hull_cuboid, turned_bow_pose};
use fairway::geometry::banks::Banks;
use fairway::geometry::waterway::Waterway;
use fairway::scenario::resolve::parse;
use fairway::scenario::{Direction, Scenario, UP_SEED_OFFSET};
use fairway::sim::engine::Simulation;
use fairway::sim::engine::plane::PlaneArea;
use fairway::sim::run::{RunOutput, RunSummary, run};

fn scenario_text(seed: u64, fairway: &str, traffic: &str, measure: &str) -> String {
    format!(
        r#"name = "two-way"
seed = {seed}
[fairway]
{fairway}
[traffic]
{traffic}
[fleet]
length = {{ kind = "lambda_uniform", lambda_min = 1.3, lambda_max = 1.7 }}
speed = {{ kind = "regression", residual_sd = 0.063 }}
[behaviour]
lateral_speed_mps = 0.3
[time]
dt_s = 2.0
warmup_h = 0.75
measure_h = 0.5
[measure]
{measure}
"#
    )
}

fn parsed(text: &str) -> Scenario {
    parse("two-way.toml", text).unwrap_or_else(|e| panic!("{e}"))
}

fn run_of(s: &Scenario) -> RunOutput {
    run(s, &mut |_, _| {})
}

/// The fields a direction's run shares with a one-way run of its half
/// (the wall time aside).
fn same_run(a: &RunSummary, b: &RunSummary, what: &str) {
    assert_eq!(a.crossings, b.crossings, "{what}");
    assert_eq!(a.flow_ships_per_h, b.flow_ships_per_h, "{what}");
    assert_eq!(a.headway_mean_s, b.headway_mean_s, "{what}");
    assert_eq!(a.density_per_km2, b.density_per_km2, "{what}");
    assert_eq!(a.space_mean_speed_kn, b.space_mean_speed_kn, "{what}");
    assert_eq!(a.ships_entered, b.ships_entered, "{what}");
    assert_eq!(a.theory, b.theory, "{what}");
    assert_eq!(a.gates, b.gates, "{what}");
}

#[test]
fn each_two_way_direction_is_the_one_way_run_of_its_half() {
    // 560 m wide, a 20 m separation zone and 40 m passing distance: each
    // half is 280 − 30 = 250 m. The gates and the region are asymmetric, so
    // that the up direction's mirrored ones are checked.
    let gates = "gate_chainage_m = [1000.0, 4000.0]\nregion_chainage_m = [500.0, 2000.0]";
    let whole = parsed(&scenario_text(
        11,
        "width_m = 560.0\nlength_m = 5000.0",
        "directions = \"two-way\"\nseparation_m = 20.0\npassing_distance_m = 40.0",
        gates,
    ));
    let out = run_of(&whole);
    let s = &out.summary;
    let down_alone = run_of(&parsed(&scenario_text(
        11,
        "width_m = 250.0\nlength_m = 5000.0",
        "",
        gates,
    )));
    // Up sails from chainage 5000: its gates are at 4000 and 1000 of its own
    // chainage, its region [3000, 4500]; its seed is offset.
    let up_alone = run_of(&parsed(&scenario_text(
        11u64.wrapping_add(UP_SEED_OFFSET),
        "width_m = 250.0\nlength_m = 5000.0",
        "",
        "gate_chainage_m = [4000.0, 1000.0]\nregion_chainage_m = [3000.0, 4500.0]",
    )));
    assert_eq!(s.directions.len(), 2);
    assert_eq!(
        (s.directions[0].direction, s.directions[1].direction),
        ("down", "up")
    );
    assert_eq!(s.directions[0].lane_width_m, 250.0);
    // A one-way run of a straight fairway lists its gates only with a gate
    // list; a direction always does.
    same_run(&s.directions[0].summary, &down_alone.summary, "down");
    same_run(&s.directions[1].summary, &up_alone.summary, "up");
    // Different seeds: the two directions are not copies of each other.
    assert_ne!(
        down_alone.summary.ships_entered, 0,
        "{:?}",
        down_alone.summary
    );
    assert_ne!(
        s.directions[0].summary.headway_mean_s,
        s.directions[1].summary.headway_mean_s
    );
    // Totals at the first gate, beside twice the theory of a half.
    let (d, u) = (&down_alone.summary, &up_alone.summary);
    assert_eq!(s.crossings, d.crossings + u.crossings);
    assert!((s.flow_ships_per_h - (d.flow_ships_per_h + u.flow_ships_per_h)).abs() < 1e-9);
    assert_eq!(s.theory.strip_ships_per_h, 2.0 * d.theory.strip_ships_per_h);
    assert_eq!(s.theory.strip_rows, 2 * d.theory.strip_rows);
    assert_eq!(s.theory.strip_packing_rs, d.theory.strip_packing_rs);
    assert_eq!(
        s.ratio_to_strip,
        s.flow_ships_per_h / s.theory.strip_ships_per_h
    );
    assert_eq!(s.ships_entered, d.ships_entered + u.ships_entered);
    // The region: both halves' bows over the whole 560 m × 1500 m.
    let bows = (d.density_per_km2 + u.density_per_km2) * 250.0 * 1500.0;
    assert!((s.density_per_km2 - bows / (560.0 * 1500.0)).abs() < 1e-9);
    // Each gate three times: down, up (at the same place), both.
    let at = |chainage_m: f64, direction: &str| {
        s.gates
            .iter()
            .find(|g| g.chainage_m == chainage_m && g.direction == direction)
            .unwrap_or_else(|| panic!("no {direction} gate at {chainage_m}: {:?}", s.gates))
            .clone()
    };
    assert_eq!(s.gates.len(), 6);
    assert_eq!(at(1000.0, "down").crossings, d.gates[0].crossings);
    assert_eq!(at(1000.0, "up").crossings, u.gates[1].crossings);
    assert_eq!(at(4000.0, "up").crossings, u.gates[0].crossings);
    let both = at(1000.0, "both");
    assert_eq!(both.crossings, d.gates[0].crossings + u.gates[1].crossings);
    assert_eq!(both.theory_ships_per_h, 2.0 * d.gates[0].theory_ships_per_h);
    assert_eq!(s.flow_ships_per_h, both.flow_ships_per_h);
}

/// The hull of a ship of a direction's scenario as a parry cuboid in the
/// plane, about `origin` (f32 precision).
fn hull(
    w: &Waterway,
    s: &fairway::fleet::ship::Ship,
    origin: [f64; 2],
) -> (parry2d::math::Pose, parry2d::shape::Cuboid) {
    let (p, h) = w.plane(s.x_m, s.y_m);
    let (cuboid, back_m) = hull_cuboid(s.loa_m, s.breadth_m);
    let centre = [p[0] + back_m * h.cos, p[1] + back_m * h.sin];
    (
        turned_bow_pose(
            centre[0],
            centre[1],
            h.sin.atan2(h.cos),
            origin[0],
            origin[1],
        ),
        cuboid,
    )
}

#[test]
fn opposing_hulls_keep_passing_distance_in_bend_and_narrowing() {
    // A bend to port, then a narrowing from 900 m to 600 m: a 30 m
    // separation zone and a 60 m passing distance.
    let whole = parsed(&scenario_text(
        3,
        "centreline_m = [[0.0, 0.0], [5000.0, 0.0], [9000.0, 3000.0], [14000.0, 3000.0]]\n\
         bend_radius_m = 3000.0\n\
         width_profile = [[0.0, 900.0], [7000.0, 900.0], [8000.0, 600.0]]",
        "directions = \"two-way\"\nseparation_m = 30.0\npassing_distance_m = 60.0",
        "gate_chainage_m = 6000.0",
    ));
    let parts: Vec<(Direction, Scenario)> = whole.directions();
    let banks = Banks::new(whole.waterway.centreline(), whole.waterway.width());
    let mut sims: Vec<Simulation> = parts.iter().map(|(_, s)| Simulation::new(s)).collect();
    let mut closest_m = f64::INFINITY;
    for step in 0..4000 {
        for sim in &mut sims {
            sim.step();
        }
        if step % 10 != 0 {
            continue;
        }
        // Within each direction: no bow in another's area (along the track,
        // the kinematic rule), and every bow its clearance from the banks.
        for ((_, scenario), sim) in parts.iter().zip(&sims) {
            let w = &scenario.waterway;
            let areas: Vec<PlaneArea> = sim
                .ships()
                .iter()
                .map(|s| PlaneArea::by_rule(w, s, scenario.dynamics))
                .collect();
            for (i, s) in sim.ships().iter().enumerate() {
                let (p, _) = w.plane(s.x_m, s.y_m);
                assert!(banks.distance_m(p) >= s.bank_clearance_m - 0.02, "{s:?}");
                assert!(
                    areas
                        .iter()
                        .enumerate()
                        .all(|(j, a)| i == j || !a.holds(&areas[i])),
                    "{s:?} in another's area"
                );
            }
        }
        // Across directions: every pair of opposing hulls near each other.
        let (down_w, up_w) = (&parts[0].1.waterway, &parts[1].1.waterway);
        for a in sims[0].ships() {
            let (pa, _) = down_w.plane(a.x_m, a.y_m);
            for b in sims[1].ships() {
                let (pb, _) = up_w.plane(b.x_m, b.y_m);
                if (pa[0] - pb[0]).hypot(pa[1] - pb[1]) > a.loa_m + b.loa_m + 200.0 {
                    continue;
                }
                let (pose_a, hull_a) = hull(down_w, a, pa);
                let (pose_b, hull_b) = hull(up_w, b, pa);
                let d = parry2d::query::distance(&pose_a, &hull_a, &pose_b, &hull_b)
                    .unwrap()
                    .distance as f64;
                closest_m = closest_m.min(d);
                // Each hull keeps its clearance (at least s/2, far more than
                // half a breadth) from its divider, 45 m off the centreline.
                assert!(d >= 90.0 - 0.02, "down {a:?} and up {b:?} pass {d} m apart");
            }
        }
    }
    for sim in &sims {
        assert_eq!(sim.counters().intrusions, 0);
        assert_eq!(sim.counters().clearance_violations, 0);
        assert_eq!(sim.counters().conservation_failures, 0);
        assert!(sim.counters().exited > 20, "{:?}", sim.counters());
    }
    // They do meet: the closest pair is within a few s of the minimum.
    assert!(
        closest_m < 200.0,
        "the directions never came close: {closest_m}"
    );
}

fn refused(text: &str, needles: &[&str]) {
    let e = parse("two-way.toml", text)
        .expect_err("refused")
        .to_string();
    for needle in needles {
        assert!(e.contains(needle), "no `{needle}` in: {e}");
    }
}

#[test]
fn bad_two_way_settings_name_their_key() {
    let straight = "width_m = 500.0\nlength_m = 5000.0";
    // Separation and passing distance that leave a half too narrow.
    refused(
        &scenario_text(
            1,
            straight,
            "directions = \"two-way\"\nseparation_m = 100.0\npassing_distance_m = 150.0",
            "",
        ),
        &[
            "two-way.toml:",
            "traffic.passing_distance_m",
            "separation of 100 m and a passing distance of 150 m leave each direction 125.0 m",
        ],
    );
    refused(
        &scenario_text(
            1,
            straight,
            "directions = \"two-way\"\nseparation_m = 600.0",
            "",
        ),
        &["traffic.separation_m", "leave each direction -50.0 m"],
    );
    // Distances without two-way.
    refused(
        &scenario_text(1, straight, "separation_m = 10.0", ""),
        &["traffic.separation_m", "two-way traffic only"],
    );
    refused(
        &scenario_text(1, straight, "directions = \"both\"", ""),
        &["directions", "one-way", "two-way"],
    );
    refused(
        &scenario_text(
            1,
            straight,
            "directions = \"two-way\"\npassing_distance_m = -5.0",
            "",
        ),
        &["traffic.passing_distance_m", "-5"],
    );
    // The up direction enters at the far end: its bend must leave a
    // straight leg there too (one-way, the same path is fine).
    let near_end = "width_m = 600.0\ncentreline_m = [[0.0, 0.0], [8000.0, 0.0], [8300.0, 300.0]]\nbend_radius_m = 400.0";
    parse("two-way.toml", &scenario_text(1, near_end, "", "")).unwrap_or_else(|e| panic!("{e}"));
    refused(
        &scenario_text(1, near_end, "directions = \"two-way\"", ""),
        &[
            "fairway.centreline_m",
            "the last bend (corner 1)",
            "up entrance",
        ],
    );
}

#[test]
fn the_two_way_snapshot_draws_both_directions_and_the_divider() {
    let whole = parsed(&scenario_text(
        5,
        "width_m = 560.0\nlength_m = 5000.0",
        "directions = \"two-way\"\nseparation_m = 20.0\npassing_distance_m = 40.0",
        "gate_chainage_m = 2500.0",
    ));
    let out = run_of(&whole);
    let (x0_m, x1_m) = fairway::report::snapshot_svg::snapshot_window_m(&whole);
    let svg = fairway::report::snapshot_svg::render_two_way_snapshot(
        &whole,
        &out.directions,
        &[],
        x0_m,
        x1_m,
    );
    // The divider zone: two dotted lines 30 m either side of the centre.
    assert_eq!(svg.matches(r##"stroke="#8e44ad""##).count(), 2, "{svg}");
    // Areas open behind each bow: to −x going down (sweep 0), to +x going up.
    let down = svg.matches(" 0 0 0 ").count();
    let up = svg.matches(" 0 0 1 ").count();
    assert!(down > 10 && up > 10, "{down} down and {up} up areas");
    assert!(svg.contains("two-way"));
}
