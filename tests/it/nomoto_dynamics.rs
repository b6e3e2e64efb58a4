//! `dynamics = "nomoto"` : ships are conserved and keep their bank
//! clearance, speed changes stay within the stopping-distance deceleration,
//! and intrusions are counted, not hidden: the engine's count equals an
//! independent brute-force count with areas turned by each ship's heading.

use crate::common::Case;
use fairway::scenario::resolve;
use fairway::sim::engine::Simulation;

fn nomoto(case: &Case) -> fairway::scenario::Scenario {
    let text = case
        .toml()
        .replace("[time]", "dynamics = \"nomoto\"\n\n[time]");
    resolve::parse("nomoto.toml", &text).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

#[test]
fn nomoto_runs_are_conserved_bounded_and_audited() {
    let case = Case {
        length_kind: r#"{ kind = "lambda_uniform", lambda_min = 1.2, lambda_max = 1.6 }"#.into(),
        speed: r#"{ kind = "regression", residual_sd = 0.063 }"#.into(),
        lateral_speed_mps: 0.5,
        length_m: 4000.0,
        warmup_h: 0.3,
        measure_h: 0.3,
        ..Case::fixed(600.0, "earliest")
    };
    let scenario = nomoto(&case);
    assert_eq!(scenario.dynamics, fairway::scenario::Dynamics::Nomoto);
    let dt = scenario.time.dt_s;
    let mut sim = Simulation::new(&scenario);
    let mut brute_force = 0u64;
    let mut previous: Vec<(u64, f64)> = Vec::new();
    let mut turned = false;
    for _ in 0..scenario.steps() {
        sim.step();
        let ships = sim.ships();
        let c = sim.counters();
        assert_eq!(c.entered, c.exited + ships.len() as u64);
        for a in ships {
            assert!(a.y_m >= a.y_min_m && a.y_m <= a.y_max_m);
            turned |= a.steering.heading_rad.abs() > 1e-4;
            if let Some((_, u)) = previous.iter().find(|(id, _)| *id == a.id) {
                let limit = a.steering.decel_mps2 * dt * (1.0 + 1e-9) + 1e-12;
                assert!(
                    (a.speed_mps - u).abs() <= limit,
                    "ship {} changed speed too fast",
                    a.id
                );
            }
            for b in ships {
                let heading = fairway::model::frame::Heading::from_rad(b.steering.heading_rad);
                if a.id != b.id && b.area().contains_turned(a.x_m, a.y_m, heading) {
                    brute_force += 1;
                }
            }
        }
        previous = ships.iter().map(|s| (s.id, s.speed_mps)).collect();
    }
    assert!(turned, "no ship ever steered");
    assert_eq!(sim.counters().intrusions, brute_force);
    assert_eq!(brute_force, 0);
    assert_eq!(sim.counters().clearance_violations, 0);
}

#[test]
fn kinematic_stays_the_default() {
    let scenario = Case::fixed(250.0, "earliest").scenario();
    assert_eq!(scenario.dynamics, fairway::scenario::Dynamics::Kinematic);
}

#[test]
fn nomoto_ships_steer_with_the_table2_fit_at_reference_length() {
    // 25 m ships: K′ 1.3311, T′ 0.4788 (docs/models.md §2.6), fitted once
    // at resolve; dimensional K = K′ V / L and T = T′ L / V at each ship's
    // own speed.
    let case = Case::fixed(600.0, "earliest");
    let scenario = nomoto(&case);
    let (k_prime, t_prime) = scenario.nomoto_indices;
    assert!((k_prime - 1.3311).abs() < 1e-4 && (t_prime - 0.4788).abs() < 1e-4);
    let kinematic = resolve::parse("kinematic.toml", &case.toml()).unwrap();
    assert_eq!(kinematic.nomoto_indices, (0.0, 1.0));
    let mut sim = Simulation::new(&scenario);
    for _ in 0..600 {
        sim.step();
    }
    let ship = &sim.ships()[0];
    let v = ship.desired_speed_mps;
    assert!((ship.steering.k_per_s - k_prime * v / 25.0).abs() < 1e-12);
    assert!((ship.steering.t_s - t_prime * 25.0 / v).abs() < 1e-9);
}

/// Runs a shipped scenario with the Nomoto dynamics and the given overrides.
fn nomoto_run(file: &str, sets: &[&str]) -> fairway::sim::run::RunSummary {
    let text = std::fs::read_to_string(file).unwrap();
    let mut all = vec!["behaviour.dynamics=\"nomoto\"".to_string()];
    all.extend(sets.iter().map(|s| s.to_string()));
    let text = fairway::scenario::overrides::apply(&text, &all).unwrap();
    let scenario = resolve::parse(file, &text).unwrap();
    fairway::sim::run::run(&scenario, &mut |_, _| {}).summary
}

#[test]
fn nomoto_ships_never_enter_an_area_steering_or_not() {
    // Each speed keeps the ship able to stay behind every area edge ahead
    // whatever the ships ahead do short of braking harder than they can,
    // and a turn is taken only if the escape from it (braking, heading
    // back to 0) keeps that and lets every ship behind do the same, so
    // bounded braking and turning cost flow (148.5, 111.0, 221.5 and 224
    // ships/h kinematic) but no intrusion. Crossings in the 2 h window,
    // pinned; the last case overtakes.
    let speed_sd = "fleet.speed={ kind = \"regression\", residual_sd = 0.063 }";
    let cases: [(&str, &[&str], u64); 4] = [
        ("scenarios/keihin-canal.toml", &[], 255),
        ("scenarios/keihin-canal.toml", &[speed_sd], 201),
        (
            "scenarios/fairway-1km-mixed.toml",
            &["behaviour.lateral_speed_mps=0"],
            383,
        ),
        ("scenarios/fairway-1km-mixed.toml", &[], 390),
    ];
    for (file, sets, crossings) in cases {
        let s = nomoto_run(file, sets);
        assert_eq!(s.intrusions, 0, "{file} {sets:?}");
        assert_eq!(s.clearance_violations + s.conservation_failures, 0);
        assert_eq!(s.crossings, crossings, "{file} {sets:?}");
    }
}

#[test]
fn a_lattice_start_keeps_sampled_ships_out_of_every_area() {
    // Each ship brakes at its own sampled rate: on the strip slots, at the
    // strip pitch, one that brakes less hard than the ship ahead could not
    // stay out of its area once that ship braked (368 intrusions on the
    // Keihin canal, 5505 at 1000 m wide, 873 two-way, 3601 at dt 0.1 s,
    // in this window, when they started there).
    let lattice = [
        "time.initial=\"lattice\"",
        "time.warmup_h=0.1",
        "time.measure_h=0.2",
    ];
    let cases: [(&str, &[&str]); 4] = [
        ("scenarios/keihin-canal.toml", &[]),
        ("scenarios/keihin-canal.toml", &["fairway.width_m=1000"]),
        ("scenarios/keihin-canal.toml", &["time.dt_s=0.1"]),
        ("scenarios/two-way.toml", &[]),
    ];
    for (file, sets) in cases {
        let all: Vec<&str> = lattice.iter().chain(sets).copied().collect();
        let s = nomoto_run(file, &all);
        assert_eq!(s.intrusions, 0, "{file} {sets:?}");
        assert_eq!(s.clearance_violations + s.conservation_failures, 0);
        assert!(s.crossings > 20, "{file} {sets:?}: {}", s.crossings);
    }
}

#[test]
fn a_nomoto_lattice_sets_followers_back_to_stop_behind_leaders() {
    // The Keihin canal's two rows lie 139.2 m apart, beyond s = 110.8 m,
    // so each ship's only leader is the one ahead in its row. Every ship
    // starts at its desired speed, far enough behind that leader's area
    // edge to stop behind it after a step, whichever of the two brakes as
    // hard as it can (`Pursuit::moved_safe_mps`, as for an entering ship);
    // at the strip pitch alone the second ship of the first row, braking
    // at 0.059 m/s² behind one braking at 0.103 m/s², could hold 3.26 m/s,
    // not its 4.31.
    use fairway::model::manoeuvring::safe_speed::Pursuit;
    let text = std::fs::read_to_string("scenarios/keihin-canal.toml").unwrap();
    let sets = ["behaviour.dynamics=\"nomoto\"", "time.initial=\"lattice\""].map(String::from);
    let text = fairway::scenario::overrides::apply(&text, &sets).unwrap();
    let scenario = resolve::parse("keihin.toml", &text).unwrap();
    let (pitch_m, dt_s) = (scenario.theory.strip.pitch_m, scenario.time.dt_s);
    let sim = Simulation::new(&scenario);
    let ships = sim.ships();
    assert!(ships.len() > 40, "{}", ships.len());
    let mut set_back = 0;
    for (k, f) in ships.iter().enumerate() {
        assert_eq!(f.speed_mps, f.desired_speed_mps, "ship {}", f.id);
        let Some(l) = ships[..k].iter().rev().find(|l| l.y_m == f.y_m) else {
            continue;
        };
        let gap_m = l.x_m - l.r_m - f.x_m;
        let room = Pursuit {
            gap_m,
            leader_speed_mps: l.speed_mps,
            leader_decel_mps2: l.steering.decel_mps2,
            decel_mps2: f.steering.decel_mps2,
            dt_s,
        };
        assert!(
            room.moved_safe_mps() >= f.speed_mps * (1.0 - 1e-9),
            "ship {} {gap_m} m behind ship {}",
            f.id,
            l.id
        );
        set_back += usize::from(l.x_m - f.x_m > pitch_m + 1.0);
    }
    // The sampled stopping distances set back about half the ships.
    assert!(set_back > ships.len() / 4, "{set_back} of {}", ships.len());
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(12))]
    #[test]
    fn random_nomoto_runs_have_no_intrusion_steering_or_not(
        seed in 0u64..1_000_000,
        // From 200 m: the widest reference ship drawn (λ up to 1.6, 39.8 m)
        // needs 2 × s/2 = 172 m to fit its band.
        width_m in 200.0..900.0f64,
        lambda_max in 1.3..2.0f64,
        speed_sd in 0.0..0.1f64,
        dt_s in 0.5..3.0f64,
        lateral_speed_mps in proptest::prop_oneof![proptest::strategy::Just(0.0), 0.1..1.5f64],
        // A lattice start of one size fills every slot at the strip pitch,
        // each ship with its own sampled braking; one of mixed sizes leaves
        // the slots of the larger ships empty.
        lattice_start in proptest::bool::ANY,
        one_size in proptest::bool::ANY,
    ) {
        let length_kind = if one_size {
            // The reference ship of the mixed fleet: the middle λ.
            let lpp_m = 10f64.powf(0.5 * (1.2 + lambda_max));
            format!("{{ kind = \"fixed\", lpp_m = {lpp_m} }}")
        } else {
            format!("{{ kind = \"lambda_uniform\", lambda_min = 1.2, lambda_max = {lambda_max} }}")
        };
        let case = Case {
            length_kind,
            speed: format!("{{ kind = \"regression\", residual_sd = {speed_sd} }}"),
            length_m: 3000.0,
            warmup_h: 0.2,
            measure_h: 0.2,
            dt_s,
            seed,
            lateral_speed_mps,
            ..Case::fixed(width_m, "earliest")
        };
        let text = case
            .toml()
            .replace("[time]", "dynamics = \"nomoto\"\n\n[time]");
        let text = if lattice_start {
            text.replace("[time]", "[time]\ninitial = \"lattice\"")
        } else {
            text
        };
        let scenario = resolve::parse("nomoto.toml", &text).unwrap();
        let mut sim = Simulation::new(&scenario);
        for _ in 0..scenario.steps() {
            sim.step();
        }
        let c = sim.counters();
        proptest::prop_assert!(c.entered > 5, "{c:?}");
        proptest::prop_assert_eq!(c.intrusions, 0);
        proptest::prop_assert_eq!(c.conservation_failures, 0);
    }
}

/// A fairway 600 m wide with a 60° bend to port of radius `radius_m`, for
/// fixed ships of `lpp_m`, under `dynamics`.
fn bend_text(lpp_m: f64, radius_m: f64, dynamics: &str) -> String {
    format!(
        "name = \"bend\"\nseed = 3\n[fairway]\nwidth_m = 600.0\n\
         centreline_m = [[0.0, 0.0], [5000.0, 0.0], [7500.0, 4330.127]]\nbend_radius_m = {radius_m}\n\
         [fleet]\nlength = {{ kind = \"fixed\", lpp_m = {lpp_m} }}\n\
         speed = {{ kind = \"regression\", residual_sd = 0.0 }}\n[blocking]\nspeed_exponent = 0.0\n\
         [behaviour]\ndynamics = \"{dynamics}\"\n[time]\ndt_s = 2.0\nwarmup_h = 0.2\nmeasure_h = 0.2\n"
    )
}

#[test]
fn nomoto_refuses_a_bend_its_autopilot_takes_hard_over() {
    // 100 m ships on an inner bank of 700 − 300 = 400 m: Table 2's D_p
    // (the kinematic check) allows it, but following it the autopilot puts
    // the rudder hard over (35°; `fairway manoeuvre --lpp 100
    // --bend-radius-m 400 --turn-deg 60`).
    let kinematic = resolve::parse("bend.toml", &bend_text(100.0, 700.0, "kinematic"));
    assert!(kinematic.is_ok(), "{kinematic:?}");
    let e = resolve::parse("bend.toml", &bend_text(100.0, 700.0, "nomoto")).unwrap_err();
    assert_eq!(e.key, "fairway.bend_radius_m");
    let text = e.to_string();
    assert!(
        text.contains("hard over (35°)") && text.contains("400.0 m"),
        "{text}"
    );
    // On an inner bank of 1300 m it steers with rudder to spare.
    assert!(resolve::parse("bend.toml", &bend_text(100.0, 1600.0, "nomoto")).is_ok());
    // A fairway that narrows is sailed under the Nomoto dynamics too.
    let narrowing = std::fs::read_to_string("scenarios/narrowing.toml").unwrap();
    let text = fairway::scenario::overrides::apply(
        &narrowing,
        &["behaviour.dynamics=\"nomoto\"".to_string()],
    )
    .unwrap();
    assert!(resolve::parse("narrowing.toml", &text).is_ok());
}

#[test]
fn nomoto_bends_widen_area_and_clearance_by_autopilot_sweep() {
    use fairway::model::manoeuvring::path_following::{Autopilot, track_bend};
    let kinematic = resolve::parse("bend.toml", &bend_text(100.0, 1600.0, "kinematic")).unwrap();
    let nomoto = resolve::parse("bend.toml", &bend_text(100.0, 1600.0, "nomoto")).unwrap();
    use rand::SeedableRng;
    let rng = || rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let a = kinematic.factory().spawn(0, &mut rng());
    let b = nomoto.factory().spawn(0, &mut rng());
    // The sweep of this ship's K–T response through the 60° bend on the
    // inner bank's radius, 1600 − 300 = 1300 m.
    let bends = nomoto.steered_bends();
    assert_eq!(bends.len(), 1);
    assert!((bends[0].radius_m - 1300.0).abs() < 1e-9);
    assert!((bends[0].turn_rad - 60f64.to_radians()).abs() < 1e-6);
    assert!(kinematic.steered_bends().is_empty());
    let track = track_bend(
        &fairway::model::manoeuvring::nomoto::FirstOrder {
            k_per_s: b.steering.k_per_s,
            t_s: b.steering.t_s,
        },
        b.desired_speed_mps,
        &bends[0],
        &Autopilot::standard(),
    );
    assert!(
        track.swept_m() > 1.0 && track.starboard_m > track.port_m,
        "{track:?}"
    );
    assert!((b.s_m - a.s_m - track.swept_m()).abs() < 1e-9);
    let offset_m = track.port_m.max(track.starboard_m);
    assert!((b.bank_clearance_m - a.bank_clearance_m - offset_m).abs() < 1e-9);
    assert!((b.y_min_m - a.y_min_m - offset_m).abs() < 1e-9);
    assert_eq!(
        (a.r_m, a.lpp_m, a.desired_speed_mps),
        (b.r_m, b.lpp_m, b.desired_speed_mps)
    );
}
