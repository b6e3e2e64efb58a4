//! `fairway rudder` and `fairway manoeuvre`: JSON contracts, the checks the
//! issue names, and clear errors.

use crate::common::{fairway, json, number};

#[test]
fn rudder_json_has_every_rule() {
    let v = json(&[
        "rudder",
        "--lpp",
        "100",
        "--beam",
        "15",
        "--draught",
        "6",
        "--cb",
        "0.7",
        "--json",
    ]);
    // DNV: (1 + 25·0.0225)/100 = 0.015625.
    assert!((number(&v, "/dnv") - 0.015_625).abs() < 1e-12);
    // By hand in model::rudder: stability 0.0157840 (γ 0.5), turning 0.0143934.
    assert!((number(&v, "/murahashi_yamada/stability") - 0.015_784_0).abs() < 1e-6);
    assert!((number(&v, "/murahashi_yamada/turning") - 0.014_393_4).abs() < 1e-6);
    assert!((number(&v, "/murahashi_yamada/required") - 0.015_784_0).abs() < 1e-6);
    assert!(v["nk"].is_null(), "NK needs its inputs");
    let with_nk = json(&[
        "rudder",
        "--lpp",
        "150",
        "--beam",
        "22",
        "--draught",
        "9",
        "--cb",
        "0.7",
        "--speed-kn",
        "16",
        "--propeller-diameter",
        "5.5",
        "--rudder-height",
        "7",
        "--aspect-ratio",
        "1.6",
        "--json",
    ]);
    assert!(number(&with_nk, "/nk") > 0.0);
}

#[test]
fn manoeuvre_json_reports_the_turning_circle() {
    let v = json(&[
        "manoeuvre",
        "--lpp",
        "100",
        "--k-prime",
        "2",
        "--t-prime",
        "1.5",
        "--json",
    ]);
    for key in ["/advance_m", "/transfer_m", "/tactical_diameter_m"] {
        assert!(number(&v, key) > 0.0, "{key}");
    }
    // Steady radius against the analytic V/(K δ) = L/(K′ δ) = 81.851 m.
    assert!((number(&v, "/analytic_radius_m") - 81.851).abs() < 1e-3);
    assert!((number(&v, "/steady_radius_m") / number(&v, "/analytic_radius_m") - 1.0).abs() < 1e-4);
    assert!(number(&v, "/zigzag/first_overshoot_deg") > 0.0);
    // Defaults are the least-squares fit to D_A, D_t and D_T (docs/models.md
    // §2.6): at 100 m 0.951, 1.124 and 0.930 of Table 2; D_p is not fitted.
    let d = json(&["manoeuvre", "--lpp", "100", "--json"]);
    for (key, ratio) in [
        ("advance_m", 0.9511),
        ("transfer_m", 1.1235),
        ("tactical_diameter_m", 0.9303),
    ] {
        let got = number(&d, &format!("/{key}")) / number(&d, &format!("/table2/{key}"));
        assert!((got - ratio).abs() < 1e-4, "{key}: {got}");
    }
    let radius = number(&d, "/analytic_radius_m") / number(&d, "/table2/turning_radius_m");
    assert!((radius - 0.4791).abs() < 1e-4, "{radius}");
}

#[test]
fn bad_designer_input_is_a_clear_error() {
    let cases: [(&[&str], &str); 6] = [
        (
            &[
                "rudder",
                "--lpp",
                "-1",
                "--beam",
                "15",
                "--draught",
                "6",
                "--cb",
                "0.7",
            ],
            "greater than 0",
        ),
        (
            &[
                "rudder",
                "--lpp",
                "100",
                "--beam",
                "15",
                "--draught",
                "6",
                "--cb",
                "1.5",
            ],
            "--cb must be from 0.3 to 1, got 1.5",
        ),
        (
            &[
                "rudder",
                "--lpp",
                "100",
                "--beam",
                "15",
                "--draught",
                "6",
                "--cb",
                "0.7",
                "--speed-kn",
                "15",
            ],
            "needs all of",
        ),
        (
            &["manoeuvre", "--lpp", "100", "--k-prime", "2"],
            "give both --k-prime and --t-prime",
        ),
        (
            &["manoeuvre", "--lpp", "100", "--rudder-deg", "60"],
            "--rudder-deg must be from 1 to 45 °, got 60",
        ),
        (&["manoeuvre", "--lpp", "abc"], "is not a number"),
    ];
    for (args, needle) in cases {
        let out = fairway(args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(needle), "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked"));
    }
}

#[test]
fn headway_study_reports_each_length_next_to_eq14_15_and_r() {
    let v = json(&["headway", "--lpp", "25,100", "--samples", "60", "--json"]);
    let rows = v.as_array().expect("one row per length");
    assert_eq!(rows.len(), 2);
    // Eq. 14/15 and r for 25 m, by hand elsewhere: 51.638, 80.137, 201.40 m.
    assert!((number(&rows[0], "/eq14_turn_m") - 51.638).abs() < 1e-3);
    assert!((number(&rows[0], "/eq15_stop_m") - 80.137).abs() < 1e-3);
    assert!((number(&rows[0], "/r_m") - 201.40).abs() < 0.01);
    for row in rows {
        // No headway is shorter than the leader's length overall.
        assert!(number(row, "/governing/q50_m") >= 0.9 * number(row, "/lpp_m"));
        assert!(number(row, "/governing/q977_m") >= number(row, "/governing/q50_m"));
    }
    let bad = fairway(&["headway", "--samples", "0"]);
    assert_eq!(bad.status.code(), Some(2));
}
