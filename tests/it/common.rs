//! Helpers shared by the engine tests: scenarios written as TOML text, so
//! that every test also goes through parsing and validation.

use fairway::scenario::{Scenario, resolve};

/// Parameters of a test scenario.
#[derive(Debug, Clone)]
pub struct Case {
    pub width_m: f64,
    pub length_m: f64,
    pub length_kind: String,
    pub speed: String,
    pub policy: &'static str,
    pub lateral_speed_mps: f64,
    pub dt_s: f64,
    pub warmup_h: f64,
    pub measure_h: f64,
    pub demand: String,
    pub seed: u64,
    pub bank_clearance: String,
}

impl Case {
    /// 25 m ships at the regression speed, no residual, no overtaking.
    pub fn fixed(width_m: f64, policy: &'static str) -> Self {
        Self {
            width_m,
            length_m: 5000.0,
            length_kind: r#"{ kind = "fixed", lpp_m = 25.0 }"#.into(),
            speed: r#"{ kind = "regression", residual_sd = 0.0 }"#.into(),
            policy,
            lateral_speed_mps: 0.0,
            dt_s: 1.0,
            warmup_h: 1.0,
            measure_h: 2.0,
            demand: r#"kind = "saturated""#.into(),
            seed: 1,
            bank_clearance: String::new(),
        }
    }

    pub fn toml(&self) -> String {
        format!(
            r#"name = "test"
seed = {seed}

[fairway]
width_m = {width}
length_m = {length}
{bank}

[fleet]
length = {length_kind}
speed = {speed}

[demand]
{demand}

[entry]
policy = "{policy}"

[behaviour]
lateral_speed_mps = {lateral}

[time]
dt_s = {dt}
warmup_h = {warmup}
measure_h = {measure}
"#,
            seed = self.seed,
            width = self.width_m,
            length = self.length_m,
            bank = self.bank_clearance,
            length_kind = self.length_kind,
            speed = self.speed,
            demand = self.demand,
            policy = self.policy,
            lateral = self.lateral_speed_mps,
            dt = self.dt_s,
            warmup = self.warmup_h,
            measure = self.measure_h,
        )
    }

    pub fn scenario(&self) -> Scenario {
        resolve::parse("test.toml", &self.toml()).unwrap_or_else(|e| panic!("{e}\n{}", self.toml()))
    }
}

/// Runs the `fairway` binary.
pub fn fairway(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_fairway"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// Runs the binary, which must succeed.
pub fn fairway_ok(args: &[&str]) -> std::process::Output {
    let out = fairway(args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// Runs the binary, which must succeed, and parses its JSON.
pub fn json(args: &[&str]) -> serde_json::Value {
    serde_json::from_slice(&fairway_ok(args).stdout).expect("valid JSON")
}

/// The number at JSON `path`, which must exist.
pub fn number(value: &serde_json::Value, path: &str) -> f64 {
    value
        .pointer(path)
        .and_then(serde_json::Value::as_f64)
        .unwrap_or_else(|| panic!("missing number at {path} in {value}"))
}

/// Runs the `fairway` binary with `dir` as its working folder.
pub fn fairway_in(dir: &std::path::Path, args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_fairway"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the binary runs")
}
