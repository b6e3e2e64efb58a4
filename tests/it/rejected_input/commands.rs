//! Command-line flags: the design tools (`capacity`, `headway`,
//! `manoeuvre`, `rudder`, `wind`) refuse what would print NaN, infinity or
//! negative geometry and models outside their range, each flag named with
//! its range; `sweep --threads` and a scenario path have bounds; a closed
//! pipe ends the output quietly.

use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};

use super::{prints_no_impossible_number, refused};

#[test]
fn design_tools_refuse_what_would_print_nan_inf_or_negatives() {
    refused(
        &["manoeuvre", "--lpp", "100", "--speed-kn", "0.01"],
        &["--speed-kn", "0.5 to 60 kn"],
    );
    refused(
        &["manoeuvre", "--lpp", "100", "--rudder-deg", "0.001"],
        &["--rudder-deg"],
    );
    refused(
        &[
            "manoeuvre",
            "--lpp",
            "100",
            "--k-prime",
            "1e6",
            "--t-prime",
            "1",
        ],
        &["--k-prime", "1e6"],
    );
    refused(
        &[
            "rudder",
            "--lpp",
            "1e-300",
            "--beam",
            "16",
            "--draught",
            "6",
            "--cb",
            "0.7",
        ],
        &["--lpp", "1e-300"],
    );
    refused(
        &["capacity", "--lpp", "25", "--width", "1e300"],
        &["width_m"],
    );
    refused(
        &["wind", "--ship-type", "tug", "--angles", "0:180:1e-9"],
        &["--angles", "at most 100000"],
    );
    refused(&["headway", "--samples", "100000000"], &["--samples"]);
}

#[test]
fn a_closed_pipe_ends_quietly() {
    let dir = tempfile::tempdir().unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_fairway"))
        .args(["wind", "--ship-type", "tug", "--angles", "0:180:0.01"])
        .current_dir(dir.path())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    // The reader is gone: the rest of the table meets a closed pipe.
    let out = child.wait_with_output().unwrap();
    assert!(first.starts_with("tug"), "{first}");
    assert!(out.status.success(), "{:?}", out.status);
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn design_tools_refuse_excess_rudder_and_out_of_range_models() {
    refused(
        &["headway", "--lpp", "1"],
        &[
            "--lpp 1",
            "eq. 14 gives a headway of -0.5 m",
            "at least 11.7 m",
        ],
    );
    refused(
        &["headway", "--lpp", "25,11"],
        &["--lpp 11", "shorter than the ship itself"],
    );
    refused(
        &["manoeuvre", "--lpp", "25", "--bend-radius-m", "1"],
        &["steady rudder of 1076.1°", "limit of 35°", "30.8 m"],
    );
    refused(
        &[
            "manoeuvre",
            "--lpp",
            "25",
            "--bend-radius-m",
            "1000",
            "--turn-deg",
            "0",
        ],
        &["--turn-deg 0 is a straight lane"],
    );
    refused(
        &[
            "rudder",
            "--lpp",
            "1",
            "--beam",
            "100",
            "--draught",
            "50",
            "--cb",
            "0.7",
        ],
        &["--lpp / --beam", "from 3 to 12", "0.01"],
    );
    refused(
        &[
            "rudder",
            "--lpp",
            "140",
            "--beam",
            "20",
            "--draught",
            "1",
            "--cb",
            "0.7",
        ],
        &["--beam / --draught", "from 1.5 to 6", "got 20"],
    );
    let stdout =
        prints_no_impossible_number(&["manoeuvre", "--lpp", "25", "--bend-radius-m", "31"]);
    assert!(stdout.contains("rudder: steady 34.71°"), "{stdout}");
}

#[test]
fn threads_and_scenario_files_have_bounds() {
    refused(
        &[
            "sweep",
            concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/tests/fixtures/tiny-sweep.toml"
            ),
            "--threads",
            "100000",
            "--out",
            "out",
        ],
        &["--threads", "from 0 (one per core) to 1024"],
    );
    refused(&["run", "/dev/zero"], &["/dev/zero is larger than 4 MiB"]);
}
