//! The `fairway capacity` command: its JSON contract, lists, and errors
//! .

use crate::common::{fairway, json, number};

#[test]
fn json_has_the_contract_fields() {
    let v = json(&["capacity", "--lpp", "25", "--width", "250", "--json"]);
    for path in [
        "/lpp_m",
        "/width_m",
        "/bank_clearance_m",
        "/r_m",
        "/s_m",
        "/speed_kn",
        "/eq10/ships_per_h",
        "/eq10/low_ships_per_h",
        "/eq10/high_ships_per_h",
        "/strip/ships_per_h",
        "/strip/rows",
        "/strip/spacing_m",
        "/strip/packing_rs",
        "/lanes/ships_per_h",
        "/lanes/lanes",
        "/hex/density_per_km2",
        "/min_headway/turn_m",
        "/min_headway/stop_m",
    ] {
        number(&v, path);
    }
    // Keihin canal values, by hand in `theory::tests::keihin_canal_by_hand`.
    assert!((number(&v, "/eq10/ships_per_h") - 201.94).abs() < 0.01);
    assert!((number(&v, "/strip/ships_per_h") - 153.89).abs() < 0.01);
    assert_eq!(number(&v, "/strip/rows"), 2.0);
    assert_eq!(number(&v, "/lanes/lanes"), 2.0);
}

#[test]
fn lists_give_one_case_per_combination() {
    let v = json(&[
        "capacity",
        "--lpp",
        "12.5,25,50",
        "--width",
        "250,1000",
        "--json",
    ]);
    let cases = v.as_array().expect("an array for lists");
    assert_eq!(cases.len(), 6);
    assert_eq!(number(&cases[5], "/lpp_m"), 50.0);
    assert_eq!(number(&cases[5], "/width_m"), 1000.0);
}

#[test]
fn bank_clearance_and_speed_are_used() {
    let v = json(&[
        "capacity",
        "--lpp",
        "25",
        "--width",
        "250",
        "--bank-clearance",
        "10",
        "--speed-kn",
        "6",
        "--json",
    ]);
    assert_eq!(number(&v, "/bank_clearance_m"), 10.0);
    assert_eq!(number(&v, "/speed_kn"), 6.0);
    // Band (250 − 20)/0.55 = 418.2 stretched m for d = 201.4: three rows fit.
    assert_eq!(number(&v, "/strip/rows"), 3.0);
}

#[test]
fn table_output_lists_each_theory() {
    let out = fairway(&["capacity", "--lpp", "25", "--width", "250"]);
    assert!(out.status.success());
    insta::assert_snapshot!(
        "keihin_capacity_table",
        String::from_utf8(out.stdout).unwrap()
    );
}

fn assert_rejected(args: &[&str], needle: &str) {
    let out = fairway(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(stderr.contains(needle), "{args:?}: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(out.stdout.is_empty(), "nothing half-written on error");
}

#[test]
fn bad_arguments_are_clear_errors() {
    assert_rejected(
        &["capacity", "--lpp", "-3", "--width", "250"],
        "must be greater than 0",
    );
    assert_rejected(
        &["capacity", "--lpp", "0", "--width", "250"],
        "must be greater than 0",
    );
    assert_rejected(
        &["capacity", "--lpp", "abc", "--width", "250"],
        "is not a number",
    );
    assert_rejected(
        &["capacity", "--lpp", "25", "--width", "inf"],
        "not a finite number",
    );
    assert_rejected(
        &["capacity", "--lpp", "25", "--width", "100"],
        "below a single lane",
    );
    assert_rejected(
        &[
            "capacity",
            "--lpp",
            "25",
            "--width",
            "250",
            "--bank-clearance",
            "-1",
        ],
        "must be 0 or more",
    );
    assert_rejected(&["capacity", "--width", "250"], "--lpp");
}
