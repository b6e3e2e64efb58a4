//! Resolved values of a scenario: keys that scale what the engine uses.

use fairway::scenario::resolve::parse;
use fairway::scenario::{DEFAULT_SCENARIO_TOML, overrides};

#[test]
fn r_scale_scales_the_blocking_area() {
    let scaled = overrides::apply(DEFAULT_SCENARIO_TOML, &["blocking.r_scale=1.3".into()]).unwrap();
    let base = parse("k.toml", DEFAULT_SCENARIO_TOML)
        .unwrap()
        .reference
        .area;
    let big = parse("k.toml", &scaled).unwrap().reference.area;
    assert!((big.r_m / base.r_m - 1.3).abs() < 1e-12);
    assert!((big.s_m / base.s_m - 1.3).abs() < 1e-12);
    let bad = overrides::apply(DEFAULT_SCENARIO_TOML, &["blocking.r_scale=0".into()]).unwrap();
    assert_eq!(parse("k.toml", &bad).unwrap_err().key, "blocking.r_scale");
}
