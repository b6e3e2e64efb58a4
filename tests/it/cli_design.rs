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
fn manoeuvre_follows_a_bend_and_poorer_turners_sweep_wider() {
    // Without --bend-radius-m the JSON has no `bend`.
    assert!(
        json(&["manoeuvre", "--lpp", "100", "--json"])
            .pointer("/bend")
            .is_none()
    );
    let bend = |lpp: &str, turn: &str| {
        json(&[
            "manoeuvre",
            "--lpp",
            lpp,
            "--bend-radius-m",
            "1000",
            "--turn-deg",
            turn,
            "--json",
        ])
    };
    let v = bend("100", "30");
    // The steady rudder L / (K′ ρ) with the fitted K′ 1.6321 (docs/models.md
    // §2.6): 100 / (1.6321 · 1000) rad = 3.51°; the lag distance T′ L.
    assert!(
        (number(&v, "/bend/steady_rudder_deg") - (100.0_f64 / (1.6321 * 1000.0)).to_degrees())
            .abs()
            < 0.01
    );
    assert!((number(&v, "/bend/lag_distance_m") - 243.5).abs() < 0.1);
    let (port, starboard) = (number(&v, "/bend/port_m"), number(&v, "/bend/starboard_m"));
    assert!((number(&v, "/bend/swept_m") - (port + starboard)).abs() < 1e-12);
    // A turn to port runs wide to starboard at the entry; 9.3 m in all.
    assert!(
        starboard > port && (port + starboard - 9.34).abs() < 0.01,
        "{port} {starboard}"
    );
    assert_eq!(
        v.pointer("/bend/hard_over"),
        Some(&serde_json::Value::Bool(false))
    );
    // The same bend to starboard is its mirror.
    let m = bend("100", "-30");
    assert_eq!(number(&m, "/bend/port_m"), starboard);
    assert_eq!(number(&m, "/bend/starboard_m"), port);
    // 25 m sweeps a centimetre or so; 200 m puts the rudder hard over.
    assert!(number(&bend("25", "30"), "/bend/swept_m") < 0.1);
    let big = bend("200", "30");
    assert!(number(&big, "/bend/swept_m") > 45.0);
    assert_eq!(
        big.pointer("/bend/hard_over"),
        Some(&serde_json::Value::Bool(true))
    );
    assert!((number(&big, "/bend/max_rudder_deg") - 35.0).abs() < 1e-6);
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
    // Defaults are the minimax fit to D_A, D_t and D_T (docs/models.md
    // §2.6): at 100 m 0.915, 1.093 and 0.915 of Table 2, each within 10 %;
    // D_p is not fitted.
    let d = json(&["manoeuvre", "--lpp", "100", "--json"]);
    for (key, ratio) in [
        ("advance_m", 0.9147),
        ("transfer_m", 1.0932),
        ("tactical_diameter_m", 0.9147),
    ] {
        let got = number(&d, &format!("/{key}")) / number(&d, &format!("/table2/{key}"));
        assert!((got - ratio).abs() < 1e-4, "{key}: {got}");
    }
    let radius = number(&d, "/analytic_radius_m") / number(&d, "/table2/turning_radius_m");
    assert!((radius - 0.5144).abs() < 1e-4, "{radius}");
}

#[test]
fn bad_designer_input_is_a_clear_error() {
    let cases: [(&[&str], &str); 7] = [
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
        (
            &[
                "manoeuvre",
                "--lpp",
                "100",
                "--bend-radius-m",
                "1000",
                "--turn-deg",
                "200",
            ],
            "--turn-deg must be from -179 to 179 °, got 200",
        ),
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
