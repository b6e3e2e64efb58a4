//! `fairway observe` : track CSV and run-folder input, JSON
//! contract, density map and heatmap files, and malformed input refused with
//! its line number.

use crate::common::{fairway, number};

#[test]
fn a_run_folder_gives_pairs_and_estimates_in_the_contract() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let out = fairway(&[
        "run",
        "--set",
        "fairway.width_m=600",
        "--set",
        "fairway.length_m=8000",
        "--set",
        "entry.policy=\"random\"",
        "--set",
        "behaviour.lateral_speed_mps=0.2",
        "--set",
        "time.measure_h=0.5",
        "--set",
        "measure.relative_sample_s=30",
        "--out",
        run.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let maps = dir.path().join("maps");
    let out = fairway(&[
        "observe",
        run.to_str().unwrap(),
        "--out",
        maps.to_str().unwrap(),
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(number(&v, "/pairs") > 1000.0);
    for key in [
        "/r_m/estimate",
        "/r_m/ci_low",
        "/r_m/ci_high",
        "/s_m/estimate",
        "/s_m/ci_low",
        "/s_m/ci_high",
    ] {
        number(&v, key);
    }
    // The default Keihin ship: r = 201.4 m, s = 110.8 m; within 3 %.
    assert!((number(&v, "/r_m/estimate") / 201.40 - 1.0).abs() < 0.03);
    assert!((number(&v, "/s_m/estimate") / 110.77 - 1.0).abs() < 0.03);
    for file in ["density.csv", "heatmap.svg", "heatmap.png"] {
        assert!(maps.join(file).is_file(), "{file}");
    }
    // Observation effort: pair samples per hour over the 0.5 h window.
    let rate = number(&v, "/effort/pairs_per_h");
    assert!((number(&v, "/effort/hours_for_100") - 100.0 / rate).abs() < 1e-9);
    let density = std::fs::read_to_string(maps.join("density.csv")).unwrap();
    assert!(density.starts_with("xi_lpp,eta_lpp,count,mark\n"));
    assert!(density.contains(",high"), "the crowded boundary is marked");
    // Length classes: all ships are 25 m, so 30–40 m keeps nothing.
    let none = fairway(&["observe", run.to_str().unwrap(), "--lpp-class", "30:40"]);
    assert_eq!(none.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&none.stderr).contains("no follower–leader pairs"));
    let bad = fairway(&["observe", run.to_str().unwrap(), "--lpp-class", "40:30"]);
    assert!(String::from_utf8_lossy(&bad.stderr).contains("MIN must not exceed MAX"));
}

#[test]
fn track_csv_input_and_its_errors() {
    let dir = tempfile::tempdir().unwrap();
    let good = dir.path().join("tracks.csv");
    std::fs::write(&good, "t_s,ship_id,x_m,y_m,heading_deg,lpp_m,speed_kn\n0,1,1000,0,90,25,8\n0,2,980,-150,90,25,8\n").unwrap();
    let out = fairway(&["observe", good.to_str().unwrap(), "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(number(&v, "/pairs"), 1.0);
    assert!(v["r_m"].is_null(), "one pair estimates nothing: {v}");
    let bad = dir.path().join("bad.csv");
    std::fs::write(
        &bad,
        "t_s,ship_id,x_m,y_m,heading_deg,lpp_m,speed_kn\n0,1,0,0,0,25,8\n0,2,0,x,0,25,8\n",
    )
    .unwrap();
    let out = fairway(&["observe", bad.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("bad.csv:3:"), "{stderr}");
}
