use super::*;
use crate::model::manoeuvring::manoeuvre::default_indices;
use crate::scenario::{MeasureSpec, Scenario, ScenarioError, ScheduledArrival};

/// A 5 km by 250 m fairway of 25 m ships, 1 h warm-up and a 2 h window,
/// with `extra` appended (later tables and keys).
fn scenario_text(extra: &str) -> String {
    format!(
        r#"name = "unit"
seed = 1

[fairway]
width_m = 250.0
length_m = 5000.0

[fleet]
length = {{ kind = "fixed", lpp_m = 25.0 }}

[demand]
kind = "saturated"

[time]
dt_s = 1.0
warmup_h = 1.0
measure_h = 2.0
{extra}"#
    )
}

fn resolved(extra: &str) -> Scenario {
    parse("unit.toml", &scenario_text(extra)).unwrap()
}

fn refused(extra: &str) -> ScenarioError {
    parse("unit.toml", &scenario_text(extra)).unwrap_err()
}

/// The 1-based line of the first line of `text` that starts with `start`.
fn line_of(text: &str, start: &str) -> usize {
    1 + text.lines().position(|l| l.starts_with(start)).unwrap()
}

#[test]
fn measurement_defaults_sit_at_the_fairway_s_fractions() {
    // Gate at L/2, region over the middle half [L/4, 3L/4], window from
    // the end of the warm-up (1 h = 3 600 s) for 2 h (to 10 800 s);
    // sections of the time series a twentieth of the fairway.
    let s = resolved("");
    assert_eq!(
        s.measure,
        MeasureSpec {
            gate_x_m: 2500.0,
            region_x0_m: 1250.0,
            region_x1_m: 3750.0,
            window_start_s: 3600.0,
            window_end_s: 10_800.0,
            relative_sample_s: 60.0,
            interval_s: 300.0,
            stall_after_s: 300.0,
            section_m: 250.0,
        }
    );
    assert!(s.gates_m.is_empty());
}

#[test]
fn the_default_interval_grows_to_keep_the_series_bounded() {
    // 5 000 h + 5 000 h = 3.6·10⁷ s in at most 10⁵ intervals: 360 s, above
    // the 300 s default.
    let text = scenario_text("")
        .replace("dt_s = 1.0", "dt_s = 10.0")
        .replace("warmup_h = 1.0", "warmup_h = 5000.0")
        .replace("measure_h = 2.0", "measure_h = 5000.0");
    let s = parse("unit.toml", &text).unwrap();
    assert_eq!(s.measure.interval_s, 360.0);
}

#[test]
fn a_run_of_more_steps_than_the_limit_names_dt() {
    // 20 000 h at 0.05 s: 1.44·10⁹ steps, more than 10⁹.
    let text = scenario_text("")
        .replace("dt_s = 1.0", "dt_s = 0.05")
        .replace("warmup_h = 1.0", "warmup_h = 10000.0")
        .replace("measure_h = 2.0", "measure_h = 10000.0");
    let e = parse("unit.toml", &text).unwrap_err();
    assert_eq!(e.key, "time.dt_s");
    assert_eq!(e.line, line_of(&text, "dt_s"));
    assert!(e.message.starts_with("1.440e9 steps"), "{}", e.message);
}

#[test]
fn the_first_of_several_gates_is_the_flow_gate() {
    let s = resolved("\n[measure]\ngate_chainage_m = [4000.0, 1000.0]\n");
    assert_eq!(s.gates_m, vec![4000.0, 1000.0]);
    assert_eq!(s.measure.gate_x_m, 4000.0);
}

#[test]
fn a_gate_given_twice_is_refused_on_the_second_key() {
    let extra = "\n[measure]\ngate_x_m = 1000.0\ngate_chainage_m = 2000.0\n";
    let e = refused(extra);
    assert_eq!(e.key, "measure.gate_chainage_m");
    assert_eq!(e.line, line_of(&scenario_text(extra), "gate_chainage_m"));
}

#[test]
fn a_gate_at_the_end_of_the_fairway_is_refused() {
    let e = refused("\n[measure]\ngate_x_m = 5000.0\n");
    assert_eq!(e.key, "measure.gate_x_m");
    assert!(e.message.contains("0 < x < 5000"), "{}", e.message);
}

#[test]
fn a_region_out_of_order_is_refused() {
    let e = refused("\n[measure]\nregion_x_m = [3000.0, 2000.0]\n");
    assert_eq!(e.key, "measure.region_x_m");
    assert!(e.message.contains("got [3000, 2000]"), "{}", e.message);
}

#[test]
fn ships_shift_across_by_default_only_where_the_fairway_narrows() {
    assert_eq!(resolved("").lateral_speed_mps, 0.0);
    let narrowing = scenario_text("").replace(
        "width_m = 250.0",
        "width_profile = [[0.0, 400.0], [2000.0, 400.0], [3000.0, 250.0]]",
    );
    let s = parse("unit.toml", &narrowing).unwrap();
    assert_eq!(s.lateral_speed_mps, DEFAULT_MERGE_LATERAL_SPEED_MPS);
}

#[test]
fn the_nomoto_indices_are_those_of_the_reference_ship() {
    // Kinematic runs carry no indices (K' = 0, T' = 1); Nomoto runs those
    // of the reference length (25 m).
    assert_eq!(resolved("").nomoto_indices, (0.0, 1.0));
    let s = resolved("\n[behaviour]\ndynamics = \"nomoto\"\n");
    assert_eq!(s.nomoto_indices, default_indices(25.0));
}

#[test]
fn a_name_that_would_leave_the_output_folder_is_refused() {
    for name in ["../up", "a/b", ".hidden", "  "] {
        let text = scenario_text("").replace("name = \"unit\"", &format!("name = \"{name}\""));
        let e = parse("unit.toml", &text).unwrap_err();
        assert_eq!((e.key.as_str(), e.line), ("name", 1), "{name}");
    }
}

#[test]
fn a_side_file_is_refused_without_the_loader() {
    // `parse` reads nothing: a scenario naming a side file is refused
    // with that file's key.
    let text = scenario_text("").replace(
        "kind = \"saturated\"",
        "kind = \"schedule\"\nfile = \"arrivals.csv\"",
    );
    let e = parse("unit.toml", &text).unwrap_err();
    assert_eq!(e.key, "demand.file");
}

#[test]
fn a_schedule_is_read_row_by_row_with_its_line_in_errors() {
    let fleet = resolved("").fleet;
    let rows = demand::schedule(
        "a.csv",
        b"arrival_s,lpp_m,speed_kn\n0,25,\n30.5,25,8\n",
        &fleet,
    );
    assert_eq!(
        rows.unwrap(),
        vec![
            ScheduledArrival {
                arrival_s: 0.0,
                lpp_m: 25.0,
                speed_kn: None
            },
            ScheduledArrival {
                arrival_s: 30.5,
                lpp_m: 25.0,
                speed_kn: Some(8.0)
            },
        ]
    );
    // Out of order on the file's third line; a length outside the fleet's
    // fixed 25 m on its second.
    let e = demand::schedule("a.csv", b"arrival_s,lpp_m\n10,25\n5,25\n", &fleet).unwrap_err();
    assert!(
        e.starts_with("a.csv:3: `arrival_s`: 5 s comes before"),
        "{e}"
    );
    let e = demand::schedule("a.csv", b"arrival_s,lpp_m\n0,30\n", &fleet).unwrap_err();
    assert!(e.starts_with("a.csv:2: `lpp_m`: 30 m lies outside"), "{e}");
}

#[test]
fn a_gate_and_a_region_inside_the_fairway_are_taken() {
    // The region may end at the fairway's end (x1 ≤ L); the gate lies
    // strictly inside it.
    let s = resolved("\n[measure]\ngate_x_m = 1000.0\nregion_x_m = [0.0, 5000.0]\n");
    assert_eq!(s.measure.gate_x_m, 1000.0);
    assert_eq!(
        (s.measure.region_x0_m, s.measure.region_x1_m),
        (0.0, 5000.0)
    );
}

#[test]
fn an_interval_that_makes_too_many_rows_is_refused() {
    // 1 h + 30 h = 111 600 s at 1 s: 111 600 intervals, more than 10⁵;
    // at 2 s, 55 800 are taken.
    let long = |interval: &str| {
        scenario_text(&format!("\n[measure]\ninterval_s = {interval}\n"))
            .replace("measure_h = 2.0", "measure_h = 30.0")
    };
    let e = parse("unit.toml", &long("1.0")).unwrap_err();
    assert_eq!(e.key, "measure.interval_s");
    assert!(
        e.message.starts_with("gives 111600 intervals"),
        "{}",
        e.message
    );
    assert_eq!(
        parse("unit.toml", &long("2.0")).unwrap().measure.interval_s,
        2.0
    );
}

#[test]
fn sections_of_the_time_series_are_bounded_in_number_and_cells() {
    // 5 m sections of the 5 km fairway: 1 000, the most allowed; 4.99 m
    // gives 1 003. Over 3 h at 300 s intervals (36), 1 000 sections are
    // 36 000 cells; at 1 s intervals 10 800 × 1 000 = 1.08e7, too many.
    assert_eq!(
        resolved("\n[measure]\nsection_m = 5.0\n").measure.section_m,
        5.0
    );
    let extra = "\n[measure]\nsection_m = 4.99\n";
    let e = refused(extra);
    assert_eq!(e.key, "measure.section_m");
    assert_eq!(e.line, line_of(&scenario_text(extra), "section_m"));
    assert!(e.message.contains("1003 sections"), "{}", e.message);
    let e = refused("\n[measure]\ninterval_s = 1.0\nsection_m = 5.0\n");
    assert!(e.message.contains("10800000 cells"), "{}", e.message);
    assert_eq!(
        refused("\n[measure]\nsection_m = 0.5\n").key,
        "measure.section_m"
    );
}
