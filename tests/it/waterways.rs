//! Fairways that narrow and bend: the band, the plane rule and the flow
//! past a bottleneck.

use fairway::blocking::shapes::{
    HALF_ELLIPSE_EDGES, half_ellipse_polygon, inscribed_half_ellipse_polygon, turned_bow_pose,
};
use fairway::geometry::banks::Banks;
use fairway::geometry::centreline::Centreline;
use fairway::geometry::waterway::Waterway;
use fairway::geometry::width::WidthProfile;
use fairway::scenario::Scenario;
use fairway::scenario::resolve::parse;
use fairway::sim::engine::Simulation;
use fairway::sim::engine::plane::PlaneArea;
use parry2d::math::Vector;
use parry2d::query::PointQuery;
use proptest::prelude::*;

fn scenario(fairway: &str, time: &str) -> Scenario {
    let text = scenario_text(fairway, time);
    parse("waterway.toml", &text).unwrap_or_else(|e| panic!("{e}"))
}

fn scenario_text(fairway: &str, time: &str) -> String {
    format!(
        r#"name = "waterway"
seed = 7
[fairway]
{fairway}
[fleet]
length = {{ kind = "fixed", lpp_m = 25.0 }}
speed = {{ kind = "regression", residual_sd = 0.0 }}
[blocking]
speed_exponent = 0.0
[behaviour]
lateral_speed_mps = 0.5
[time]
{time}
"#
    )
}

/// Runs `steps` steps and checks, at every step, that every bow keeps its
/// clearance from the parry banks and no bow is inside another's area,
/// exhaustively over pairs: under the Nomoto dynamics in the plane (by the
/// analytic turned test), for kinematic ships along the track (each area
/// laid along the centreline behind its bow, `docs/simulator.md` §7.2).
fn run_checked(scenario: &Scenario, steps: u32) -> Simulation {
    let waterway = &scenario.waterway;
    let banks = Banks::new(waterway.centreline(), waterway.width());
    let mut sim = Simulation::new(scenario);
    for _ in 0..steps {
        sim.step();
        let ships = sim.ships();
        let areas: Vec<PlaneArea> = ships
            .iter()
            .map(|s| PlaneArea::by_rule(waterway, s, scenario.dynamics))
            .collect();
        for (i, s) in ships.iter().enumerate() {
            let (p, _) = waterway.plane(s.x_m, s.y_m);
            let d = banks.distance_m(p);
            // parry works in f32 about the origin: 1 cm at 10 km.
            assert!(
                d >= s.bank_clearance_m - 0.02,
                "ship {} at ({}, {}) is {d} m from a bank",
                s.id,
                s.x_m,
                s.y_m
            );
            for (j, a) in areas.iter().enumerate() {
                assert!(
                    i == j || !a.holds(&areas[i]),
                    "ship {} inside the area of ship {}: {:?} {:?}",
                    s.id,
                    ships[j].id,
                    s,
                    ships[j]
                );
            }
        }
    }
    assert_eq!(sim.counters().intrusions, 0);
    assert_eq!(sim.counters().clearance_violations, 0);
    assert_eq!(sim.counters().conservation_failures, 0);
    sim
}

#[test]
fn a_narrowing_is_passed_without_intrusions_or_grounding() {
    let s = scenario(
        "length_m = 6000.0\nwidth_profile = [[0.0, 1000.0], [1500.0, 1000.0], [2000.0, 250.0]]",
        "dt_s = 1.0\nwarmup_h = 0.5\nmeasure_h = 0.5",
    );
    assert_eq!(s.fairway.width_m, 250.0);
    let sim = run_checked(&s, 3000);
    assert!(sim.counters().exited > 20, "{:?}", sim.counters());
}

#[test]
fn ships_held_at_a_taper_stop_inside_their_band_at_2_s_steps() {
    // Shifting across at only 0.05 m/s, ships from the wide part cannot
    // merge in time: the bank bound holds them at the taper, one step of
    // 2 s looked ahead (v dt, not v or v/dt).
    let text = scenario_text(
        "length_m = 6000.0\nwidth_profile = [[0.0, 1000.0], [1500.0, 1000.0], [2000.0, 250.0]]",
        "dt_s = 2.0\nwarmup_h = 0.5\nmeasure_h = 0.5",
    )
    .replace("lateral_speed_mps = 0.5", "lateral_speed_mps = 0.05");
    let s = parse("waterway.toml", &text).unwrap_or_else(|e| panic!("{e}"));
    let sim = run_checked(&s, 1500);
    assert!(sim.counters().entered > 20, "{:?}", sim.counters());
}

#[test]
fn a_bend_is_sailed_without_intrusions_or_grounding() {
    // 2 km east, then a 90° turn to port on R = 1500 m, then north.
    let s = scenario(
        "width_m = 250.0\ncentreline_m = [[0.0, 0.0], [3500.0, 0.0], [3500.0, 3500.0]]\nbend_radius_m = 1500.0",
        "dt_s = 1.0\nwarmup_h = 0.5\nmeasure_h = 0.5",
    );
    let sim = run_checked(&s, 3000);
    assert!(sim.counters().exited > 20, "{:?}", sim.counters());
}

/// A fairway that runs 3 km east, then turns by `turn_deg` on `radius_m`.
fn bend(radius_m: f64, turn_deg: f64, width_m: f64) -> Waterway {
    let t = turn_deg.to_radians();
    let c = Centreline::new(
        &[
            [0.0, 0.0],
            [6000.0, 0.0],
            [6000.0 + 6000.0 * t.cos(), 6000.0 * t.sin()],
        ],
        Some(radius_m),
    )
    .unwrap();
    Waterway::new(c, WidthProfile::constant(width_m))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// The plane test of the engine in a bend against parry's polygons
    /// placed at the same bow and heading, both ways: inside the inscribed
    /// polygon is inside the area (an area too small fails), outside the
    /// containing one is outside it (one too large fails).
    #[test]
    fn the_plane_rule_in_a_bend_is_bracketed_by_parry(
        radius_m in 800.0f64..5000.0,
        turn_deg in prop_oneof![-90.0f64..-10.0, 10.0f64..90.0],
        r_m in 50.0f64..400.0,
        s_over_r in 0.2f64..1.0,
        x_m in 4000.0f64..9000.0,
        y_m in 20.0f64..480.0,
        dx_m in -500.0f64..50.0,
        dy_m in -300.0f64..300.0,
    ) {
        let w = bend(radius_m, turn_deg, 500.0);
        let s_m = s_over_r * r_m;
        let leader = PlaneArea::at(&w, x_m, y_m, r_m, s_m);
        let bow = PlaneArea::at(&w, x_m + dx_m, (y_m + dy_m).clamp(0.0, 500.0), r_m, s_m);
        let holds = leader.holds(&bow);
        let (lx, ly) = (leader.area.x_m, leader.area.y_m);
        let heading_rad = leader.heading.sin.atan2(leader.heading.cos);
        let pose = turned_bow_pose(lx, ly, heading_rad, lx, ly);
        let point = Vector::new((bow.area.x_m - lx) as f32, (bow.area.y_m - ly) as f32);
        let (xi, eta) = leader.heading.to_bow_frame(bow.area.x_m - lx, bow.area.y_m - ly);
        let q = ((xi / r_m).powi(2) + (eta / s_m).powi(2)).sqrt();
        let clear = 1e-3;
        let inner = inscribed_half_ellipse_polygon(r_m, s_m, HALF_ELLIPSE_EDGES);
        if inner.contains_point(&pose, point) && xi < -clear * r_m && q < 1.0 - clear {
            prop_assert!(holds, "inside the inscribed polygon but not held: ξ {xi}, q {q}");
        }
        let outer = half_ellipse_polygon(r_m, s_m, HALF_ELLIPSE_EDGES);
        if !outer.contains_point(&pose, point) && (xi > clear * r_m || q > 1.0 + clear) {
            prop_assert!(!holds, "outside the containing polygon but held: ξ {xi}, q {q}");
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(6))]

    /// Random bends: zero intrusions along the track, no bow nearer a bank
    /// (in the plane) than its clearance, every ship accounted for.
    #[test]
    fn bends_keep_the_rule_and_the_banks(
        radius_m in 800.0f64..3000.0,
        turn_deg in prop_oneof![-80.0f64..-15.0, 15.0f64..80.0],
        width_m in 200.0f64..500.0,
    ) {
        let t = turn_deg.to_radians();
        let fairway = format!(
            "width_m = {width_m}\ncentreline_m = [[0.0, 0.0], [6000.0, 0.0], [{}, {}]]\nbend_radius_m = {radius_m}",
            6000.0 + 3000.0 * t.cos(),
            3000.0 * t.sin()
        );
        let s = scenario(&fairway, "dt_s = 1.0\nwarmup_h = 0.5\nmeasure_h = 0.5");
        let sim = run_checked(&s, 3000);
        prop_assert!(sim.counters().exited > 5, "{:?}", sim.counters());
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(8))]

    /// Random bends under the Nomoto dynamics, mixed lengths, speed scatter,
    /// steering or not: zero intrusions in the plane (each area turned to
    /// the tangent and the ship's own heading), no bow nearer a bank than
    /// its clearance, every ship accounted for; a move the plane rule cuts
    /// back is counted, and a hard stop is one of those.
    #[test]
    fn nomoto_bends_keep_the_rule_and_the_banks(
        seed in 0u64..1_000_000,
        radius_m in 800.0f64..3000.0,
        turn_deg in prop_oneof![-80.0f64..-15.0, 15.0f64..80.0],
        width_m in 250.0f64..500.0,
        lambda_max in 1.3f64..1.7,
        speed_sd in 0.0f64..0.1,
        dt_s in 0.5f64..2.5,
        lateral_speed_mps in prop_oneof![Just(0.0), 0.1f64..1.0],
    ) {
        let t = turn_deg.to_radians();
        let fairway = format!(
            "width_m = {width_m}\ncentreline_m = [[0.0, 0.0], [4000.0, 0.0], [{}, {}]]\nbend_radius_m = {radius_m}",
            4000.0 + 2500.0 * t.cos(),
            2500.0 * t.sin()
        );
        let text = scenario_text(&fairway, &format!("dt_s = {dt_s}\nwarmup_h = 0.3\nmeasure_h = 0.3"))
            .replace("seed = 7", &format!("seed = {seed}"))
            .replace(
                "length = { kind = \"fixed\", lpp_m = 25.0 }",
                &format!("length = {{ kind = \"lambda_uniform\", lambda_min = 1.2, lambda_max = {lambda_max} }}"),
            )
            .replace("residual_sd = 0.0", &format!("residual_sd = {speed_sd}"))
            .replace(
                "lateral_speed_mps = 0.5",
                &format!("lateral_speed_mps = {lateral_speed_mps}\ndynamics = \"nomoto\""),
            );
        let s = parse("waterway.toml", &text).unwrap_or_else(|e| panic!("{e}"));
        let steps = (0.6 * 3600.0 / dt_s) as u32;
        let sim = run_checked(&s, steps);
        let c = sim.counters();
        // Ships have sailed through the bend: one has left, or the front
        // ship's whole hull is past the last arc. Slow ships of the speed
        // scatter may take more than the run to leave at 6.5 km (in a seed
        // kept below, the front ship was 258 m short of the end after 0.6 h).
        let centreline = s.waterway.centreline();
        let through = sim
            .ships()
            .first()
            .is_some_and(|f| !centreline.bends_within(f.x_m - f.loa_m, centreline.length_m()));
        prop_assert!(c.entered > 10 && (c.exited > 0 || through), "{c:?}");
        prop_assert!(c.hard_stops <= c.cutbacks, "{c:?}");
    }
}

/// The shipped narrowing: nothing crosses a bank or enters an area, and the
/// flow past it stays below the narrow section's packing bound (Oler's, at
/// 250 m) and above half its strip packing, whether ships enter where the
/// water leads through (148.5 ships/h against a strip capacity of 153.9)
/// or anywhere across the entrance and merge (77.0: the merge model is
/// cautious); a ratio above 1 at the bound would be a broken rule.
#[test]
fn the_flow_past_a_narrowing_stays_below_the_narrow_bound() {
    let text = std::fs::read_to_string("scenarios/narrowing.toml").unwrap();
    for band in ["through", "entrance"] {
        let sets = [format!("entry.band=\"{band}\"")];
        let text = fairway::scenario::overrides::apply(&text, &sets).unwrap();
        let s = parse("scenarios/narrowing.toml", &text).unwrap();
        assert_eq!(s.fairway.width_m, 250.0, "the theory is the bottleneck's");
        let out = fairway::sim::run::run(&s, &mut |_, _| {});
        let summary = &out.summary;
        assert_eq!(summary.intrusions, 0);
        assert_eq!(summary.clearance_violations, 0);
        assert!(summary.stalls.is_empty(), "{band}: {:?}", summary.stalls);
        let strip = s.theory.strip.ships_per_h;
        let oler = s.theory.strip.upper_bound_ships_per_h;
        assert!(
            summary.flow_ships_per_h <= oler,
            "{band}: {} > {oler}",
            summary.flow_ships_per_h
        );
        assert!(
            summary.flow_ships_per_h >= 0.5 * strip,
            "{band}: {} < half of {strip}",
            summary.flow_ships_per_h
        );
    }
}

/// Every bad path names its key and says what is wrong.
#[test]
fn bad_paths_name_the_key_and_the_fault() {
    let base = "width_m = 250.0\nlength_m = 5000.0";
    let cases: [(&str, &str, &str); 12] = [
        (
            "width_m = 250.0\ncentreline_m = [[0.0, 0.0]]",
            "fairway.centreline_m",
            "at least two points",
        ),
        (
            "width_m = 250.0\ncentreline_m = [[0.0, 0.0], [4000.0, 0.0], [4000.0, 0.0]]",
            "fairway.centreline_m",
            "points 1 and 2 are the same point",
        ),
        (
            "width_m = 250.0\ncentreline_m = [[0.0, 0.0], [4000.0, 0.0], [4000.0, 4000.0], [2000.0, -100.0]]\nbend_radius_m = 500.0",
            "fairway.centreline_m",
            "crosses itself",
        ),
        (
            "width_m = 250.0\ncentreline_m = [[0.0, 0.0], [4000.0, 0.0], [4000.0, 4000.0]]",
            "fairway.bend_radius_m",
            "give bend_radius_m",
        ),
        (
            "width_m = 250.0\ncentreline_m = [[0.0, 0.0], [4000.0, 0.0], [4000.0, 4000.0]]\nbend_radius_m = 5000.0",
            "fairway.bend_radius_m",
            "no room for the arc at corner 1",
        ),
        (
            "width_m = 250.0\ncentreline_m = [[0.0, 0.0], [4000.0, 0.0], [4000.0, 4000.0]]\nbend_radius_m = 150.0",
            "fairway.bend_radius_m",
            "tighter than the steady turning radius",
        ),
        (
            "width_m = 250.0\ncentreline_m = [[0.0, 0.0], [400.0, 0.0], [4000.0, 4000.0]]\nbend_radius_m = 600.0",
            "fairway.centreline_m",
            "straight leg",
        ),
        (
            "length_m = 5000.0\nwidth_profile = [[0.0, 500.0], [2000.0, 250.0], [2000.0, 300.0]]",
            "fairway.width_profile",
            "does not increase",
        ),
        (
            "length_m = 5000.0\nwidth_profile = [[0.0, 500.0], [6000.0, 250.0]]",
            "fairway.width_profile",
            "runs past the centreline",
        ),
        (
            "length_m = 5000.0\nwidth_profile = [[0.0, 500.0], [2000.0, 100.0]]",
            "fairway.width_profile",
            "below a single lane",
        ),
        (
            "width_m = 250.0\ncentreline_m = [[0.0, 0.0], [4000.0, 0.0]]\nlength_m = 4000.0",
            "fairway.length_m",
            "not both",
        ),
        (
            &format!("{base}\nbend_radius_m = 500.0"),
            "fairway.bend_radius_m",
            "none is given",
        ),
    ];
    for (fairway, key, fault) in cases {
        let text = format!(
            "name = \"p\"\nseed = 1\n[fairway]\n{fairway}\n[fleet]\nlength = {{ kind = \"fixed\", lpp_m = 25.0 }}\n\
             speed = {{ kind = \"regression\", residual_sd = 0.0 }}\n[blocking]\nspeed_exponent = 0.0\n\
             [time]\ndt_s = 1.0\nwarmup_h = 0.5\nmeasure_h = 0.5\n"
        );
        let e = parse("p.toml", &text).unwrap_err();
        assert_eq!(e.key, key, "{e}");
        assert!(e.message.contains(fault), "{fault:?} not in: {e}");
        assert!(e.line >= 4, "{e}");
    }
    // What the engine does not do yet on such a fairway is refused.
    let narrowing = std::fs::read_to_string("scenarios/narrowing.toml").unwrap();
    let nomoto_merging = fairway::scenario::overrides::apply(
        &narrowing,
        &[
            "behaviour.dynamics=\"nomoto\"".to_string(),
            "entry.band=\"entrance\"".to_string(),
        ],
    )
    .unwrap();
    let e = parse("narrowing.toml", &nomoto_merging).unwrap_err();
    assert_eq!(e.key, "entry.band", "{e}");
    assert!(e.message.contains("no merging"), "{e}");
    for (set, key) in [
        ("time.initial=\"lattice\"", "time.initial"),
        ("entry.policy=\"lattice\"", "entry.policy"),
    ] {
        let text = fairway::scenario::overrides::apply(&narrowing, &[set.to_string()]).unwrap();
        let e = parse("narrowing.toml", &text).unwrap_err();
        assert_eq!(e.key, key, "{e}");
    }
}

/// Gates by chainage: the first is the run's gate; a second at the same
/// place counts the same crossings; on the straight fairway the list
/// changes no number of the run.
#[test]
fn gates_by_chainage_count_like_the_gate() {
    let base = scenario(
        "width_m = 250.0\nlength_m = 5000.0",
        "dt_s = 1.0\nwarmup_h = 0.5\nmeasure_h = 0.5",
    );
    let listed = {
        let text = "name = \"g\"\nseed = 7\n[fairway]\nwidth_m = 250.0\nlength_m = 5000.0\n[fleet]\n\
             length = { kind = \"fixed\", lpp_m = 25.0 }\nspeed = { kind = \"regression\", residual_sd = 0.0 }\n\
             [blocking]\nspeed_exponent = 0.0\n[behaviour]\nlateral_speed_mps = 0.5\n[time]\ndt_s = 1.0\n\
             warmup_h = 0.5\nmeasure_h = 0.5\n[measure]\ngate_chainage_m = [2500.0, 2500.0, 4000.0]\n";
        parse("g.toml", text).unwrap()
    };
    assert_eq!(listed.measure.gate_x_m, 2500.0);
    let a = fairway::sim::run::run(&base, &mut |_, _| {}).summary;
    let b = fairway::sim::run::run(&listed, &mut |_, _| {}).summary;
    assert_eq!(a.flow_ships_per_h, b.flow_ships_per_h);
    assert_eq!(a.crossings, b.crossings);
    // Every run lists its gates, a straight one without a gate list its one.
    assert_eq!(a.gates.len(), 1);
    assert_eq!(
        (a.gates[0].chainage_m, a.gates[0].crossings),
        (2500.0, a.crossings)
    );
    assert_eq!(b.gates.len(), 3);
    assert_eq!(b.gates[0].crossings, b.crossings);
    assert_eq!(b.gates[1].crossings, b.crossings);
    assert!(b.gates[2].crossings > 0 && b.gates[2].crossings <= b.crossings + 20);
    assert_eq!(b.gates[2].theory_ships_per_h, base.theory.strip.ships_per_h);
    for (measure, key, fault) in [
        (
            "gate_x_m = 100.0\ngate_chainage_m = 200.0",
            "measure.gate_chainage_m",
            "not both",
        ),
        (
            "gate_chainage_m = [100.0, 6000.0]",
            "measure.gate_chainage_m",
            "inside the fairway",
        ),
        (
            "gate_chainage_m = []",
            "measure.gate_chainage_m",
            "1 to 100 gates",
        ),
        (
            "region_x_m = [0.0, 10.0]\nregion_chainage_m = [0.0, 10.0]",
            "measure.region_chainage_m",
            "not both",
        ),
        (
            "region_chainage_m = [10.0, 0.0]",
            "measure.region_chainage_m",
            "0 ≤ x0 < x1",
        ),
    ] {
        let text = format!(
            "name = \"g\"\nseed = 7\n[fairway]\nwidth_m = 250.0\nlength_m = 5000.0\n[fleet]\n\
             length = {{ kind = \"fixed\", lpp_m = 25.0 }}\n[time]\ndt_s = 1.0\nwarmup_h = 0.5\n\
             measure_h = 0.5\n[measure]\n{measure}\n"
        );
        let e = parse("g.toml", &text).unwrap_err();
        assert_eq!(e.key, key, "{e}");
        assert!(e.message.contains(fault), "{fault:?} not in {e}");
    }
}

/// The shipped GeoJSON approach: projected within 0.1 %, and its bend,
/// taper and narrow reach sailed with the rule and the banks kept.
#[test]
fn the_geojson_approach_keeps_the_rule_and_the_banks() {
    let path = std::path::Path::new("scenarios/approach.toml");
    let (s, _) = fairway::scenario::load(Some(path), &[]).unwrap_or_else(|e| panic!("{e}"));
    let source = s
        .path
        .as_ref()
        .unwrap()
        .centreline_geojson
        .as_ref()
        .unwrap();
    assert!(source.projection.max_length_error < 1e-3);
    // The projected polyline is as long as its geodesic legs, to 1e-5.
    let points = &source.projection.points_m;
    let plane_m: f64 = points
        .windows(2)
        .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
        .sum();
    assert!((plane_m / source.projection.geodesic_length_m - 1.0).abs() < 1e-5);
    let sim = run_checked(&s, 4500);
    assert!(sim.counters().exited > 30, "{:?}", sim.counters());
}

/// Bad GeoJSON is refused naming the key and the file.
#[test]
fn bad_geojson_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, body: &str| std::fs::write(dir.path().join(name), body).unwrap();
    write(
        "point.geojson",
        r#"{"type": "Point", "coordinates": [1.0, 2.0]}"#,
    );
    write(
        "metres.geojson",
        r#"{"type": "LineString", "coordinates": [[500000.0, 6100000.0], [501000.0, 6100000.0]]}"#,
    );
    write(
        "empty.geojson",
        r#"{"type": "LineString", "coordinates": []}"#,
    );
    for (file, fault) in [
        ("point.geojson", "not a LineString"),
        ("metres.geojson", "not longitude and latitude"),
        ("empty.geojson", "no coordinates"),
        ("missing.geojson", "cannot read"),
    ] {
        let text = format!(
            "name = \"g\"\nseed = 1\n[fairway]\nwidth_m = 250.0\ncentreline_geojson = \"{file}\"\n[fleet]\n\
             length = {{ kind = \"fixed\", lpp_m = 25.0 }}\n[time]\ndt_s = 1.0\nwarmup_h = 0.5\nmeasure_h = 0.5\n"
        );
        let source = dir.path().join("g.toml");
        let source = source.to_str().unwrap();
        let files = fairway::scenario::SideFiles::beside(source, &text);
        let e = fairway::scenario::resolve::parse_with(source, &text, &files).unwrap_err();
        assert_eq!(e.key, "fairway.centreline_geojson", "{e}");
        assert!(e.message.contains(fault), "{fault:?} not in {e}");
        assert!(e.message.contains(file), "{e}");
    }
}

/// The snapshot of a curved fairway draws the whole of it in the plane:
/// both banks, every ship turned to its heading, every gate.
#[test]
fn the_snapshot_draws_the_curved_fairway() {
    let path = std::path::Path::new("scenarios/approach.toml");
    let (s, _) = fairway::scenario::load(Some(path), &[]).unwrap();
    let mut sim = Simulation::new(&s);
    for _ in 0..2500 {
        sim.step();
    }
    let svg = fairway::report::snapshot_svg::render_snapshot(&s, sim.ships(), &[], 0.0, 1.0);
    assert_eq!(svg.matches("<g transform=").count(), sim.ships().len());
    assert_eq!(
        svg.matches("<polyline").count(),
        5,
        "two banks, the centreline, two clearance lines"
    );
    assert_eq!(
        svg.matches(r##"stroke="#c0392b""##).count(),
        s.gates_m.len()
    );
    // Ships past the bend are drawn turned by its 42° (SVG turns clockwise).
    let turned = sim
        .ships()
        .iter()
        .filter(|sh| sh.x_m > s.waterway.centreline().corners()[0].end_m)
        .count();
    assert!(turned > 0);
    let rotations: Vec<f64> = svg
        .split("rotate(")
        .skip(1)
        .map(|t| t.split(')').next().unwrap().parse().unwrap())
        .collect();
    let last_deg = (s.waterway.centreline().at(0.0).heading_rad
        + s.waterway.centreline().corners()[0].turn_rad)
        .to_degrees();
    assert!((last_deg - 42.0).abs() < 2.0, "{last_deg}");
    assert_eq!(
        rotations
            .iter()
            .filter(|r| (**r + last_deg).abs() < 0.01)
            .count(),
        turned
    );
    assert!(svg.ends_with("</svg>\n"));
}

/// A sweep over the bend radius plots capacity against `R/r`, with no
/// intrusion or clearance violation in any run.
#[test]
fn a_bend_radius_sweep_plots_capacity_against_r_over_r() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string("scenarios/bend-study.toml")
        .unwrap()
        .replace("replicates = 4", "replicates = 2")
        .replace("warmup_h = 1.5", "warmup_h = 1.0")
        .replace("measure_h = 2.0", "measure_h = 0.5")
        .replace(
            "[403.0, 604.0, 1007.0, 2014.0, 4028.0, 10070.0]",
            "[403.0, 4028.0]",
        );
    std::fs::write(dir.path().join("bend.toml"), text).unwrap();
    let out = crate::common::fairway_in(dir.path(), &["sweep", "bend.toml", "--out", "s"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let svg = std::fs::read_to_string(dir.path().join("s/capacity_vs_bend_radius.svg")).unwrap();
    assert!(svg.contains("Capacity against bend radius"));
    assert!(dir.path().join("s/capacity_vs_bend_radius.png").exists());
    let runs = std::fs::read_to_string(dir.path().join("s/runs.csv")).unwrap();
    let header: Vec<&str> = runs.lines().next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (i, c) = (col("intrusions"), col("clearance_violations"));
    let (d, h) = (col("behaviour.dynamics"), col("hard_stops"));
    let rows: Vec<Vec<&str>> = runs
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    // Two radii × two dynamics × two replicates.
    assert_eq!(rows.len(), 8);
    assert!(rows.iter().all(|r| r[i] == "0" && r[c] == "0"));
    // Hard stops only where the Nomoto ships are cut back, and some at R = 2r.
    assert!(
        rows.iter()
            .filter(|r| r[d] == "kinematic")
            .all(|r| r[h] == "0")
    );
    assert!(rows.iter().any(|r| r[d] == "nomoto" && r[h] != "0"));
}

/// 100 m kinematic ships in the tightest bend of `bend-study-100m.toml`
/// (30° on R = 1 000 m, 800 m wide): with areas along the track no
/// arrangement locks (the plane's rigid areas did, 18.5 ships/h and then
/// none), and the bend carries what the same fairway carries at R =
/// 20 000 m, seed by seed, but for the sagitta's width (1.25 m a bank).
#[test]
fn a_tight_bend_never_locks_and_carries_the_gentle_bend_s_flow() {
    let text = std::fs::read_to_string("tests/fixtures/tight-bend.toml").unwrap();
    for seed in [1u64, 2, 3] {
        let flows: Vec<f64> = [1000.0, 20000.0]
            .iter()
            .map(|radius_m| {
                let sets = [
                    format!("seed={seed}"),
                    format!("fairway.bend_radius_m={radius_m}"),
                ];
                let text = fairway::scenario::overrides::apply(&text, &sets).unwrap();
                let s = parse("tight-bend.toml", &text).unwrap_or_else(|e| panic!("{e}"));
                let out = fairway::sim::run::run(&s, &mut |_, _| {});
                let summary = &out.summary;
                assert!(
                    summary.stalls.is_empty(),
                    "R {radius_m}: {:?}",
                    summary.stalls
                );
                assert_eq!((summary.intrusions, summary.clearance_violations), (0, 0));
                summary.flow_ships_per_h
            })
            .collect();
        assert!(flows[0] >= 0.9 * flows[1], "seed {seed}: {flows:?}");
        assert!(flows[1] > 35.0, "seed {seed}: {flows:?}");
    }
}

/// `text` with `sets` applied, parsed.
fn with_sets(text: &str, sets: &[String]) -> Scenario {
    let text = fairway::scenario::overrides::apply(text, sets).unwrap();
    parse("set.toml", &text).unwrap_or_else(|e| panic!("{e}"))
}

/// The issue's narrowing (1 km to 250 m over the 3 km from 3 to 6 km, gate
/// 2 km past the taper) and the shipped one, each against the straight
/// 250 m fairway of the Keihin canal under the same Poisson arrivals: at
/// 0.8 of the narrow section's strip capacity the mean delay (wait at the
/// entrance plus delay in the fairway against a free transit) is within
/// 25 % of the straight fairway's; at 1.2 of it the bottleneck discharges
/// at least 0.85 of it.
#[test]
fn under_random_demand_a_narrowing_delays_like_its_narrow_section() {
    let long_taper = std::fs::read_to_string("scenarios/capacity-drop.toml")
        .unwrap()
        .replace(
            "kind = \"profile\"\nrates = [[0.0, 92.3], [1.0, 184.7]]",
            "kind = \"saturated\"",
        );
    let short_taper = std::fs::read_to_string("scenarios/narrowing.toml").unwrap();
    let straight = std::fs::read_to_string("scenarios/keihin-canal.toml").unwrap();
    let delay = |text: &str, seed: u64, ships_per_h: f64| {
        let s = with_sets(
            text,
            &[
                format!("seed={seed}"),
                "demand.kind=\"poisson\"".into(),
                format!("demand.ships_per_h={ships_per_h}"),
                "time.warmup_h=1.0".into(),
                "time.measure_h=4.0".into(),
            ],
        );
        let strip = s.theory.strip.ships_per_h;
        let out = fairway::sim::run::run(&s, &mut |_, _| {});
        let los = out.summary.level_of_service.unwrap();
        assert_eq!(out.summary.intrusions, 0);
        (los.wait_mean_s + los.delay_mean_s, strip, out.summary)
    };
    for seed in [11u64, 12] {
        for narrowing in [&long_taper, &short_taper] {
            let (_, strip, _) = delay(narrowing, seed, 10.0);
            let (got, _, _) = delay(narrowing, seed, 0.8 * strip);
            let (want, _, _) = delay(&straight, seed, 0.8 * strip);
            assert!(
                (got - want).abs() <= 0.25 * want,
                "seed {seed}: {got:.1} s against {want:.1} s straight"
            );
            let (_, _, summary) = delay(narrowing, seed, 1.2 * strip);
            let discharge = summary.bottleneck.unwrap().discharge_ships_per_h.unwrap();
            assert!(
                discharge >= 0.85 * strip,
                "seed {seed}: {discharge} of {strip}"
            );
        }
    }
}

/// `narrowing.toml` in a 15 m/s wind from 60° flows at least 0.85 of its
/// calm flow (before ships planned for the narrowing only 13 entered, and
/// none passed), and the Nomoto dynamics sail it without an intrusion or a
/// stall.
#[test]
fn a_narrowing_flows_in_a_strong_wind_and_under_the_nomoto_dynamics() {
    let text = std::fs::read_to_string("scenarios/narrowing.toml").unwrap();
    let flow = |sets: &[String]| {
        let out = fairway::sim::run::run(&with_sets(&text, sets), &mut |_, _| {});
        let s = out.summary;
        assert_eq!((s.intrusions, s.clearance_violations), (0, 0), "{sets:?}");
        assert!(s.stalls.is_empty(), "{sets:?}: {:?}", s.stalls);
        s.flow_ships_per_h
    };
    let calm = flow(&[]);
    let windy = flow(&["wind.speed_mps=15.0".into(), "wind.from_deg=60.0".into()]);
    assert!(windy >= 0.85 * calm, "{windy} in the wind, {calm} calm");
    let nomoto = flow(&["behaviour.dynamics=\"nomoto\"".into()]);
    // Finite braking costs what it costs on a straight fairway (127.5
    // ships/h on the Keihin canal against 148.5 kinematic).
    assert!(
        nomoto >= 0.8 * calm,
        "{nomoto} under Nomoto, {calm} kinematic"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(8))]

    /// Random width profiles (a wide entrance narrowing over a random taper,
    /// then widening again or not), kinematic ships entering where the
    /// water leads through or anywhere across the entrance, and Nomoto
    /// ships: zero intrusions, no bow nearer a bank than its clearance,
    /// every ship accounted for, and ships past the narrowing.
    #[test]
    fn narrowings_keep_the_rule_and_the_banks(
        seed in 0u64..1_000_000,
        wide_m in 400.0f64..1200.0,
        narrow_over_wide in 0.3f64..0.8,
        taper_start_m in 500.0f64..2000.0,
        taper_m in 100.0f64..2500.0,
        widens_again in any::<bool>(),
        lambda_max in 1.3f64..1.6,
        dynamics in prop_oneof![Just("kinematic"), Just("nomoto")],
        through in any::<bool>(),
    ) {
        let narrow_m = (narrow_over_wide * wide_m).max(250.0);
        let end_m = taper_start_m + taper_m;
        let last = if widens_again {
            format!(", [{}, {narrow_m}], [{}, {wide_m}]", end_m + 1500.0, end_m + 2000.0)
        } else {
            String::new()
        };
        let fairway = format!(
            "length_m = {}\nwidth_profile = [[0.0, {wide_m}], [{taper_start_m}, {wide_m}], [{end_m}, {narrow_m}]{last}]",
            end_m + 3000.0
        );
        let band = if through || dynamics == "nomoto" { "through" } else { "entrance" };
        let text = scenario_text(&fairway, "dt_s = 1.0\nwarmup_h = 0.4\nmeasure_h = 0.4")
            .replace("seed = 7", &format!("seed = {seed}"))
            .replace(
                "length = { kind = \"fixed\", lpp_m = 25.0 }",
                &format!("length = {{ kind = \"lambda_uniform\", lambda_min = 1.2, lambda_max = {lambda_max} }}"),
            )
            .replace("residual_sd = 0.0", "residual_sd = 0.05")
            .replace(
                "lateral_speed_mps = 0.5",
                &format!("lateral_speed_mps = 0.5\ndynamics = \"{dynamics}\"\n[entry]\nband = \"{band}\""),
            );
        let s = parse("waterway.toml", &text).unwrap_or_else(|e| panic!("{e}\n{text}"));
        let sim = run_checked(&s, 2880);
        let c = sim.counters();
        let past = sim.records().iter().filter(|r| r.gate_s.is_finite()).count();
        prop_assert!(c.entered > 10 && past > 0, "{c:?}, {past} past the gate");
    }
}
