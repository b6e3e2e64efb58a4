//! Reading a large AIS file: rows per second and peak memory of
//! `fairway observe`'s reader on a synthetic MarineCadastre file written
//! from a saturated fairway 4 km wide and 20 km long (about 4 000 ships),
//! every ship reporting every 10 s. Pairing is timed separately.
//!
//! `cargo bench --bench ais_read` writes and reads 5 000 000 rows (about
//! 700 MB in a temporary folder); `FAIRWAY_AIS_ROWS` sets another count,
//! and `--test` (as `cargo bench -- --test` passes it) reads 20 000.
//! Peak memory is the process's peak resident set (`VmHWM`), reset after
//! the file is written.

use std::io::{BufWriter, Write};
use std::time::Instant;

use fairway::geometry::lonlat::LocalFrame;
use fairway::observe::ais::Format;
use fairway::observe::analysis::read_observations;
use fairway::observe::resample::AisOptions;
use fairway::observe::synthetic::SyntheticAis;

mod common;
use common::lattice_started;

fn peak_rss_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

fn main() {
    let test = std::env::args().any(|a| a == "--test");
    let rows: u64 = if test {
        20_000
    } else {
        std::env::var("FAIRWAY_AIS_ROWS")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(5_000_000)
    };
    let dir = tempfile::tempdir().expect("a temporary folder");
    let path = dir.path().join("ais.csv");
    let writer = SyntheticAis {
        format: Format::MarineCadastre,
        frame: LocalFrame::new(-94.9, 29.5),
        course_deg: 30.0,
        width_m: 4000.0,
        start_unix_s: 1_797_292_800,
        mmsi_base: 300_000_000,
    };
    let started = Instant::now();
    {
        let mut sim = lattice_started(4000.0, 20_000.0, 20);
        let mut out = BufWriter::new(std::fs::File::create(&path).expect("the file"));
        out.write_all(writer.header().as_bytes()).unwrap();
        let mut written = 0u64;
        let mut t_s = 0.0;
        while written < rows {
            // Five steps of 2 s: one report every 10 s.
            for _ in 0..5 {
                sim.step();
            }
            t_s += 10.0;
            let ships = sim.ships();
            let take = ships.len().min((rows - written) as usize);
            writer.write_rows(&ships[..take], t_s, &mut out).unwrap();
            written += take as u64;
        }
        out.flush().unwrap();
    }
    let bytes = std::fs::metadata(&path).unwrap().len();
    println!(
        "wrote {rows} rows, {:.0} MB, in {:.1} s",
        bytes as f64 / 1e6,
        started.elapsed().as_secs_f64()
    );
    // Reset the peak resident set to what is resident now.
    let _ = std::fs::write("/proc/self/clear_refs", "5");
    let before_kb = peak_rss_kb();
    let options = AisOptions {
        min_sog_kn: 0.0,
        ..AisOptions::default()
    };
    let started = Instant::now();
    let obs = read_observations(&path, &options, &mut |_, _| {}).expect("the file reads");
    let seconds = started.elapsed().as_secs_f64();
    let ais = obs.ais.expect("AIS input");
    println!(
        "read {} rows in {seconds:.1} s: {:.2} M rows/s ({:.0} MB/s); {} ships, {} samples, {} pairs",
        ais.reports_read,
        ais.reports_read as f64 / seconds / 1e6,
        bytes as f64 / seconds / 1e6,
        ais.ships.len(),
        ais.samples,
        obs.pairs.len()
    );
    if let (Some(before), Some(peak)) = (before_kb, peak_rss_kb()) {
        println!(
            "peak resident set {:.0} MB ({:.0} MB before reading): {:.0} bytes per row read",
            peak as f64 / 1024.0,
            before as f64 / 1024.0,
            (peak.saturating_sub(before)) as f64 * 1024.0 / ais.reports_read as f64
        );
    }
}
