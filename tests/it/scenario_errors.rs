//! Bad scenarios: every error names the file, line/column and key, and
//! nothing is run or written (`docs/simulator.md` §6).

use std::process::Command;

use fairway::scenario::resolve::parse;
use fairway::scenario::{DEFAULT_SCENARIO_TOML, overrides};

fn keihin_with(old: &str, new: &str) -> String {
    assert!(DEFAULT_SCENARIO_TOML.contains(old), "{old}");
    DEFAULT_SCENARIO_TOML.replacen(old, new, 1)
}

fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).expect(needle) + 1
}

#[test]
fn the_shipped_scenarios_are_valid() {
    // Every file in scenarios/, and every grid point of the sweeps (each is
    // validated as a scenario when the sweep loads).
    let mut seen = 0;
    for entry in std::fs::read_dir("scenarios").unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let name = path.display().to_string();
        let text = std::fs::read_to_string(&path).unwrap();
        fairway::scenario::load(Some(&path), &[]).unwrap_or_else(|e| panic!("{e}"));
        if text.contains("[sweep]") {
            fairway::sweep::grid::Sweep::load(&name, &text).unwrap_or_else(|e| panic!("{e}"));
        }
        seen += 1;
    }
    assert!(seen >= 12, "{seen} scenarios");
}

#[test]
fn unknown_keys_are_rejected_with_their_line() {
    let text = keihin_with("width_m = 250.0", "width_m = 250.0\nwidht_m = 3.0");
    let e = parse("k.toml", &text).unwrap_err();
    assert_eq!(e.source_name, "k.toml");
    assert_eq!(e.line, line_of(&text, "widht_m"));
    assert_eq!(e.key, "fairway.widht_m");
    assert!(e.message.contains("unknown field"), "{e}");
}

#[test]
fn bad_values_name_their_key() {
    let cases = [
        (
            "width_m = 250.0",
            "width_m = -250.0",
            "fairway.width_m",
            "must be above 0 and at most 100000 m, got -250",
        ),
        (
            "dt_s = 1.0",
            "dt_s = 0.0",
            "time.dt_s",
            "must be above 0 and at most 3600 s, got 0",
        ),
        (
            "dt_s = 1.0",
            "dt_s = 200.0",
            "time.dt_s",
            "half the smallest blocking area",
        ),
        (
            "policy = \"earliest\"",
            "policy = \"nearest\"",
            "entry.policy",
            "unknown variant",
        ),
        (
            "width_m = 250.0",
            "width_m = 100.0",
            "fairway.width_m",
            "below a single lane",
        ),
        (
            "lpp_m = 25.0 }",
            "lpp_m = 0.0 }",
            "fleet.length.lpp_m",
            "lpp_m must be a finite number > 0",
        ),
        (
            "lpp_m = 25.0 }",
            "lpp_m = 600.0 }",
            "fleet.length",
            "every length must be from 1 to 500 m",
        ),
        (
            "lateral_speed_mps = 0.0",
            "lateral_speed_mps = -1.0",
            "behaviour.lateral_speed_mps",
            "must be from 0 to 20 m/s, got -1",
        ),
        (
            "seed = 20261213",
            "seed = -4",
            "seed",
            "from 0 to 18446744073709551615",
        ),
    ];
    for (old, new, key, needle) in cases {
        let text = keihin_with(old, new);
        let e = parse("k.toml", &text).unwrap_err();
        assert_eq!(e.key, key, "{new}: {e}");
        assert_eq!(
            e.line,
            line_of(&text, new.split('=').next().unwrap().trim()),
            "{new}: {e}"
        );
        assert!(e.to_string().contains(needle), "{new}: {e}");
        assert!(
            e.to_string().starts_with(&format!("k.toml:{}:", e.line)),
            "{e}"
        );
    }
}

#[test]
fn overrides_are_validated_like_the_file() {
    let edited = overrides::apply(DEFAULT_SCENARIO_TOML, &["fairway.width_m=-3".into()]).unwrap();
    let e = parse("k.toml with --set", &edited).unwrap_err();
    assert_eq!(e.key, "fairway.width_m");
    let ok = overrides::apply(DEFAULT_SCENARIO_TOML, &["fairway.width_m=400".into()]).unwrap();
    assert_eq!(parse("k.toml", &ok).unwrap().fairway.width_m, 400.0);
}

#[test]
fn the_cli_writes_nothing_on_error() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("bad.toml");
    std::fs::write(
        &scenario,
        keihin_with("measure_h = 2.0", "measure_h = 2.0\nspeed = 3"),
    )
    .unwrap();
    let out_dir = dir.path().join("out");
    let output = Command::new(env!("CARGO_BIN_EXE_fairway"))
        .arg("run")
        .arg(&scenario)
        .arg("--out")
        .arg(&out_dir)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("bad.toml:"), "{stderr}");
    assert!(stderr.contains("`time.speed`"), "{stderr}");
    assert!(!out_dir.exists());
    assert!(output.stdout.is_empty());

    let missing = Command::new(env!("CARGO_BIN_EXE_fairway"))
        .args(["run", "no/such/file.toml"])
        .output()
        .unwrap();
    assert_eq!(missing.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&missing.stderr).contains("cannot read scenario no/such/file.toml")
    );

    let bad_set = Command::new(env!("CARGO_BIN_EXE_fairway"))
        .args(["run", "--set", "fairway.width_m=-1", "--out"])
        .arg(&out_dir)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&bad_set.stderr);
    assert_eq!(bad_set.status.code(), Some(2));
    // The message points at the override, not at a line of the file.
    assert!(
        stderr.contains("(built in): --set fairway.width_m=-1: `fairway.width_m`"),
        "{stderr}"
    );
    assert!(!out_dir.exists());
}
