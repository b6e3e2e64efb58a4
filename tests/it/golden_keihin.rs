//! Value stability: the shipped Keihin scenario's `summary.json` (without
//! `wall_s`, the one value that is not reproducible) and `gates.csv`,
//! pinned byte for byte. Any change to a number is a visible diff; accept a
//! deliberate one with `cargo insta review`.

use crate::common::fairway_in;

#[test]
fn keihin_outputs_are_pinned() {
    let dir = tempfile::tempdir().unwrap();
    let out = fairway_in(dir.path(), &["run", "--out", "keihin"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let read = |name: &str| std::fs::read_to_string(dir.path().join("keihin").join(name)).unwrap();
    let mut summary: serde_json::Value = serde_json::from_str(&read("summary.json")).unwrap();
    let wall_s = summary.as_object_mut().unwrap().remove("wall_s");
    assert!(wall_s.is_some_and(|w| w.as_f64().is_some_and(|s| s > 0.0)));
    insta::assert_snapshot!(
        "keihin_summary",
        serde_json::to_string_pretty(&summary).unwrap()
    );
    insta::assert_snapshot!("keihin_gates", read("gates.csv"));
}
