//! `fairway wind`: the JSON list contract, CSV, the
//! plot, and clear errors.

use crate::common::{fairway, json, number};

#[test]
fn json_is_a_list_of_angle_and_coefficients() {
    let v = json(&[
        "wind",
        "--ship-type",
        "tug",
        "--method",
        "ueda-absmax",
        "--angles",
        "0:180:30",
        "--json",
    ]);
    let rows = v.as_array().expect("a list");
    assert_eq!(rows.len(), 7);
    // Tug, absolute-max, 90°: C_Y = 1.019 − 0.076 − 0.021 = 0.922 (by hand in model::wind).
    assert_eq!(number(&rows[3], "/angle_deg"), 90.0);
    assert!((number(&rows[3], "/cy") - 0.922).abs() < 1e-9);
    for key in ["/cx", "/cn"] {
        number(&rows[0], key);
    }
}

#[test]
fn every_method_runs_and_the_plot_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let plot = dir.path().join("wind.svg");
    for method in ["isherwood", "ueda-absmax", "ueda-se0", "standard"] {
        let out = fairway(&[
            "wind",
            "--ship-type",
            "cargo-aft-ballast",
            "--method",
            method,
            "--se",
            "plus",
            "--csv",
            "--plot",
            plot.to_str().unwrap(),
        ]);
        assert!(
            out.status.success(),
            "{method}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(text.starts_with("angle_deg,cx,cy,cn\n"), "{text}");
        assert_eq!(text.lines().count(), 20);
    }
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(svg.contains("<svg") && svg.contains("technical standard"));
}

#[test]
fn bad_wind_input_is_a_clear_error() {
    let cases: [(&[&str], &str); 3] = [
        (
            &["wind", "--ship-type", "liner"],
            "is not a ship type; use one of ferry",
        ),
        (
            &["wind", "--ship-type", "tug", "--angles", "10:0:5"],
            "need START ≤ END and STEP > 0",
        ),
        (
            &["wind", "--ship-type", "tug", "--method", "fourier"],
            "invalid value 'fourier'",
        ),
    ];
    for (args, needle) in cases {
        let out = fairway(args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(needle), "{args:?}: {stderr}");
    }
}

#[test]
fn the_se_flag_adds_or_subtracts_isherwoods_band() {
    // At 0° the SE of C_X is 0.086 (Table 3): ± 1.96 SE = ± 0.16856.
    let cx = |se: &str| {
        let v = json(&[
            "wind",
            "--ship-type",
            "tug",
            "--method",
            "isherwood",
            "--se",
            se,
            "--angles",
            "0",
            "--json",
        ]);
        number(&v, "/0/cx")
    };
    let zero = cx("zero");
    assert!(
        (cx("plus") - zero - 0.168_56).abs() < 1e-12,
        "{}",
        cx("plus")
    );
    assert!((zero - cx("minus") - 0.168_56).abs() < 1e-12);
    let absmax = cx("absmax");
    assert!(absmax == cx("plus") || absmax == cx("minus"));
    assert!(absmax.abs() >= cx("plus").abs().max(cx("minus").abs()) - 1e-12);
}
