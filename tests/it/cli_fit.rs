//! `fairway fit`: the speed–length regression of a run's own fleet comes
//! back as eq. 4 within its interval, its `[fleet]` block runs, and AIS
//! input gives the contract's fields.

use fairway::scenario::{DEFAULT_SCENARIO_TOML, resolve};

use crate::common::{fairway, fairway_ok, json, number};

#[test]
fn a_runs_fleet_is_fitted_back_and_its_block_runs() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let scenario = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/fairway-1km-mixed.toml"
    );
    fairway_ok(&[
        "run",
        scenario,
        "--set",
        "time.measure_h=0.5",
        "--out",
        run.to_str().unwrap(),
    ]);
    let fitted = dir.path().join("fit");
    let v = json(&[
        "fit",
        run.to_str().unwrap(),
        "--json",
        "--out",
        fitted.to_str().unwrap(),
    ]);
    // The run draws speeds from eq. 4 with SD 0.063: the interval holds
    // 0.288, and the SD comes back within 15 % (n is several hundred).
    let (lo, hi) = (
        number(&v, "/speed_regression/slope_ci_low"),
        number(&v, "/speed_regression/slope_ci_high"),
    );
    assert!(lo < 0.288 && 0.288 < hi, "{lo}–{hi}");
    assert!(hi - lo < 0.1, "{lo}–{hi}");
    assert!(
        (number(&v, "/speed_regression/sd") / 0.063 - 1.0).abs() < 0.15,
        "{v}"
    );
    let n = number(&v, "/speed_regression/n");
    assert_eq!(n, number(&v, "/ships"));
    assert!(n > 300.0, "{n}");
    let block = std::fs::read_to_string(fitted.join("fleet.toml")).unwrap();
    assert_eq!(block, v["fleet_toml"].as_str().unwrap());
    // The block replaces the default scenario's [fleet]; the run accepts it.
    let mut doc: toml_edit::DocumentMut = DEFAULT_SCENARIO_TOML.parse().unwrap();
    let fleet: toml_edit::DocumentMut = block.parse().unwrap();
    doc["fleet"] = fleet["fleet"].clone();
    doc["fairway"]["width_m"] = toml_edit::value(1000.0);
    let scenario = resolve::parse("fitted", &doc.to_string()).unwrap();
    let theory_kn = scenario.reference.speed_kn;
    // The reference length's fitted speed, not eq. 4's own.
    let lambda = scenario.reference.lpp_m.log10();
    let a = number(&v, "/speed_regression/slope");
    let b = number(&v, "/speed_regression/intercept");
    // The block rounds both to 6 decimals.
    assert!((theory_kn / 10f64.powf(b + a * lambda) - 1.0).abs() < 1e-5);
    assert!(
        (theory_kn / fairway::model::traffic::speed::regression_speed_kn(scenario.reference.lpp_m)
            - 1.0)
            .abs()
            > 1e-4
    );
}

#[test]
fn ais_input_gives_the_contract_fields_and_two_ships_too_few() {
    let dir = tempfile::tempdir().unwrap();
    // Four ships of 20, 50, 100 and 200 m LOA, each moving north at a
    // steady speed with three reports 10 s apart.
    let mut text = String::from("MMSI,BaseDateTime,LAT,LON,SOG,COG,Heading,VesselType,Length\n");
    for (k, (loa, sog)) in [(20.0, 7.0), (50.0, 9.0), (100.0, 11.5), (200.0, 14.0)]
        .iter()
        .enumerate()
    {
        for i in 0..3 {
            let lat = 55.0 + 0.0001 * i as f64;
            text += &format!(
                "{},2024-05-01T10:00:{:02},{lat:.6},{:.4},{sog},0,0,70,{loa}\n",
                211_000_000 + k,
                10 * i,
                12.0 + 0.01 * k as f64
            );
        }
    }
    let path = dir.path().join("four.csv");
    std::fs::write(&path, text).unwrap();
    let v = json(&["fit", path.to_str().unwrap(), "--json"]);
    for key in [
        "slope",
        "intercept",
        "sd",
        "n",
        "slope_ci_low",
        "slope_ci_high",
    ] {
        assert!(v["speed_regression"].get(key).is_some(), "{key}: {v}");
    }
    assert_eq!(v["ships"], 4);
    assert!(
        v["fleet_toml"]
            .as_str()
            .unwrap()
            .starts_with("# Fitted by `fairway fit` to 4 ships")
    );
    // The DMA fixture holds two ships with a length: too few, and said so.
    let fixture = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/ais/dma-2024.csv"
    );
    let out = fairway(&["fit", fixture]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("2 ships with a length and a speed: a fit needs at least 3"),
        "{err}"
    );
}
