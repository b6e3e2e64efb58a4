//! AIS in: synthetic files in both archives' formats, written from a
//! simulated run projected back to lon/lat, read by `fairway observe`; bad
//! rows reported by line; fixtures of a few lines in each real format.

use std::io::Write;
use std::path::Path;

use fairway::geometry::lonlat::LocalFrame;
use fairway::observe::Pair;
use fairway::observe::ais::Format;
use fairway::observe::analysis::read_observations;
use fairway::observe::resample::AisOptions;
use fairway::observe::synthetic::SyntheticAis;
use fairway::observe::tracks::{TrackPoint, pairs};
use fairway::scenario::{DEFAULT_SCENARIO_TOML, overrides, resolve};
use fairway::sim::engine::Simulation;

use crate::common::{fairway, json};

/// A short run of the default fleet on a 600 m fairway with random entry,
/// reported every 10 s for 20 minutes after 40 minutes of filling; the
/// fairway's +x points 30° east of north, from 55.7° N, 12.6° E. Returns
/// the file's text and the true tracks (bow positions in the fairway's
/// frame) at the 30 s grid.
fn simulated_ais(format: Format) -> (Vec<u8>, Vec<TrackPoint>) {
    // One length: ships held exactly level with a leader (ξ = −1 µm) are
    // common in saturated flow, and errors of millimetres that differ
    // between ships would decide which of the two follows. The bow's place
    // from the antenna is checked by hand below.
    let text = overrides::apply(
        DEFAULT_SCENARIO_TOML,
        &[
            "fairway.width_m=600".into(),
            "fairway.length_m=6000".into(),
            "entry.policy=\"random\"".into(),
            "behaviour.lateral_speed_mps=0.2".into(),
            "fleet.speed.residual_sd=0.063".into(),
        ],
    )
    .unwrap();
    let scenario = resolve::parse("ais", &text).unwrap();
    let writer = SyntheticAis {
        format,
        frame: LocalFrame::new(12.6, 55.7),
        course_deg: 30.0,
        width_m: 600.0,
        // 2026-12-15 00:00:00 UTC, a multiple of 30 s.
        start_unix_s: 1_797_292_800,
        mmsi_base: 219_000_000,
    };
    let mut sim = Simulation::new(&scenario);
    let mut out = writer.header().as_bytes().to_vec();
    let mut truth = Vec::new();
    while sim.time_s() < 3600.0 - 1e-9 {
        sim.step();
        let t = sim.time_s();
        if t >= 2400.0 && (t / 10.0).round() * 10.0 == t {
            writer.write_rows(sim.ships(), t, &mut out).unwrap();
            if (t / 30.0).round() * 30.0 == t {
                truth.extend(sim.ships().iter().map(|s| TrackPoint {
                    t_s: writer.start_unix_s as f64 + t,
                    ship_id: writer.mmsi_base + s.id,
                    x_m: s.x_m,
                    y_m: s.y_m,
                    heading_deg: 0.0,
                    lpp_m: s.lpp_m,
                    speed_kn: s.speed_mps / fairway::model::units::MPS_PER_KN,
                }));
            }
        }
    }
    (out, truth)
}

fn write(dir: &Path, name: &str, bytes: &[u8]) -> std::path::PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    path
}

#[test]
fn simulated_ais_in_both_formats_gives_the_runs_own_pairs() {
    let dir = tempfile::tempdir().unwrap();
    for format in [Format::MarineCadastre, Format::Dma] {
        let (bytes, truth) = simulated_ais(format);
        let path = write(dir.path(), "day.csv", &bytes);
        let options = AisOptions {
            min_sog_kn: 0.0,
            ..AisOptions::default()
        };
        let obs = read_observations(&path, &options, &mut |_, _| {}).unwrap();
        let expected = pairs(&truth);
        assert!(expected.len() > 1000, "{} pairs", expected.len());
        // Every pair of the run is found in the file's within 0.3 m (six
        // decimals of a degree are 0.11 m at most, the LOA's 0.1 m moves a
        // bow by 0.05 m), and the other way round, except pairs within that
        // of the window's edges, which rounding may take in or out: level
        // with the leader's bow (ξ = 0; ships enter abreast), or at 20 or
        // 10 follower lengths.
        let near_edge = |p: &Pair| {
            let (behind, side) = (20.0 * p.follower_lpp_m, 10.0 * p.follower_lpp_m);
            p.xi_m.abs() < 0.3
                || (p.xi_m + behind).abs() < 0.3
                || (p.eta_m.abs() - side).abs() < 0.3
        };
        let unmatched = |from: &[Pair], to: &[Pair]| -> Vec<Pair> {
            from.iter()
                .filter(|p| {
                    !to.iter().any(|q| {
                        q.t_s == p.t_s
                            && (q.xi_m - p.xi_m).abs() < 0.3
                            && (q.eta_m - p.eta_m).abs() < 0.3
                    })
                })
                .copied()
                .collect()
        };
        let missing = unmatched(&expected, &obs.pairs);
        let extra = unmatched(&obs.pairs, &expected);
        assert!(
            missing.len() + extra.len() <= 3,
            "{format:?}: {missing:?} {extra:?}"
        );
        assert!(
            missing.iter().chain(&extra).all(near_edge),
            "{format:?}: {missing:?} {extra:?}"
        );
        // Lengths come back through LOA and Table 3 to within rounding.
        let lpp = |v: &[Pair]| v.iter().map(|p| p.follower_lpp_m).sum::<f64>() / v.len() as f64;
        assert!((lpp(&obs.pairs) / lpp(&expected) - 1.0).abs() < 0.01);
        let ais = obs.ais.unwrap();
        assert_eq!(ais.format, format);
        assert_eq!(ais.reports_read, ais.reports_used, "{:?}", ais.dropped);
        assert_eq!(
            obs.ships.unwrap().len() as u64,
            truth
                .iter()
                .map(|p| p.ship_id)
                .collect::<std::collections::BTreeSet<_>>()
                .len() as u64
        );
    }
}

#[test]
fn compressed_files_read_as_the_plain_one() {
    let dir = tempfile::tempdir().unwrap();
    let (bytes, _) = simulated_ais(Format::Dma);
    let plain = write(dir.path(), "a.csv", &bytes);
    let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
    gz.write_all(&bytes).unwrap();
    let gz = write(dir.path(), "a.csv.gz", &gz.finish().unwrap());
    let zst =
        ruzstd::encoding::compress_to_vec(&bytes[..], ruzstd::encoding::CompressionLevel::Fastest);
    let zst = write(dir.path(), "a.csv.zst", &zst);
    let out = |p: &Path| {
        let v = json(&[
            "observe",
            p.to_str().unwrap(),
            "--json",
            "--min-sog-kn",
            "0",
        ]);
        (
            v["pairs"].clone(),
            v["reports_read"].clone(),
            v["r_m"].clone(),
        )
    };
    let reference = out(&plain);
    let rows = bytes.iter().filter(|&&b| b == b'\n').count() as u64 - 1;
    assert_eq!(reference.1.as_u64(), Some(rows));
    assert_eq!(out(&gz), reference);
    assert_eq!(out(&zst), reference);
}

#[test]
fn bad_rows_are_dropped_and_named_by_line() {
    let dir = tempfile::tempdir().unwrap();
    let text = "MMSI,BaseDateTime,LAT,LON,SOG,COG,Heading,Length,VesselType\n\
                1,2023-01-01T00:00:00,55.0,12.0,10,0,0,100,70\n\
                1,2023-01-01T00:00:30,55.0025,12.0,10,0,0,100,70\n\
                1,not a time,55.0,12.0,10,0,0,100,70\n\
                1,2023-01-01T00:01:00,91.0,12.0,10,0,0,100,70\n\
                1,2023-01-01T00:01:30,55.0075,12.0,10,360,511,100,70\n\
                1,2023-01-01T00:02:00,56.0,12.0,10,0,0,100,70\n\
                1,2023-01-01T00:02:30,55.0125,12.0,10,0,0,100,70\n\
                2,2023-01-01T00:00:00,55.0,12.01,10,0,0,,70\n\
                3,2023-01-01T00:00:00,55.0,12.02,0.5,0,0,100,70\n";
    let path = write(dir.path(), "bad.csv", text.as_bytes());
    let obs = read_observations(&path, &AisOptions::default(), &mut |_, _| {}).unwrap();
    let ais = obs.ais.unwrap();
    assert_eq!(ais.reports_read, 9);
    use fairway::observe::ais::Drop;
    let dropped = |d: Drop| {
        (
            ais.dropped.get(&d).copied(),
            ais.first_line.get(&d).copied(),
        )
    };
    assert_eq!(dropped(Drop::Malformed), (Some(1), Some(4)));
    assert_eq!(dropped(Drop::BadPosition), (Some(1), Some(5)));
    assert_eq!(dropped(Drop::NoHeading), (Some(1), Some(6)));
    assert_eq!(dropped(Drop::Jump), (Some(1), Some(7)));
    assert_eq!(dropped(Drop::NoLength), (Some(1), Some(9)));
    assert_eq!(dropped(Drop::Slow), (Some(1), Some(10)));
    assert_eq!(ais.reports_used, 3);
    let warnings = ais.warnings("bad.csv");
    assert!(
        warnings
            .iter()
            .any(|w| w.starts_with("bad.csv:7: 1 report dropped: a position spike")),
        "{warnings:?}"
    );
    // Not AIS at all: the header is named.
    let other = write(dir.path(), "other.csv", b"a,b,c\n1,2,3\n");
    let out = fairway(&["observe", other.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("other.csv:1: is neither a MarineCadastre"),
        "{err}"
    );
}

#[test]
fn fixtures_in_the_real_formats_are_recognised() {
    let fixtures = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/ais");
    for (name, format, ships) in [
        ("marinecadastre-2023.csv", Format::MarineCadastre, 2),
        ("marinecadastre-2025.csv", Format::MarineCadastre, 2),
        ("dma-2024.csv", Format::Dma, 2),
    ] {
        let options = AisOptions {
            min_sog_kn: 0.0,
            ..AisOptions::default()
        };
        let obs = read_observations(&fixtures.join(name), &options, &mut |_, _| {}).unwrap();
        let ais = obs.ais.unwrap();
        assert_eq!(ais.format, format, "{name}");
        assert_eq!(ais.ships.len(), ships, "{name}: {:?}", ais.dropped);
    }
}

#[test]
fn a_file_out_of_time_order_gives_what_the_ordered_one_gives() {
    use rand::SeedableRng;
    use rand::seq::SliceRandom;
    let dir = tempfile::tempdir().unwrap();
    let (bytes, _) = simulated_ais(Format::MarineCadastre);
    let text = String::from_utf8(bytes).unwrap();
    let mut lines: Vec<&str> = text.lines().collect();
    let header = lines.remove(0);
    let ordered = write(dir.path(), "ordered.csv", text.as_bytes());
    lines.shuffle(&mut rand_chacha::ChaCha8Rng::seed_from_u64(3));
    let shuffled = format!("{header}\n{}\n", lines.join("\n"));
    let shuffled = write(dir.path(), "shuffled.csv", shuffled.as_bytes());
    // One frame for both: the area's centroid, not the first report.
    let area = r#"{"type": "Polygon", "coordinates": [[[12.0, 55.0], [13.5, 55.0], [13.5, 56.5], [12.0, 56.5], [12.0, 55.0]]]}"#;
    let options = AisOptions {
        min_sog_kn: 0.0,
        area: Some(fairway::geometry::lonlat::read_area(area).unwrap()),
        ..AisOptions::default()
    };
    let a = read_observations(&ordered, &options, &mut |_, _| {}).unwrap();
    let b = read_observations(&shuffled, &options, &mut |_, _| {}).unwrap();
    let (sa, sb) = (a.ais.unwrap(), b.ais.unwrap());
    assert!(sa.streamed && !sb.streamed);
    assert!(a.pairs.len() > 1000);
    assert_eq!(a.pairs, b.pairs);
    assert_eq!(sa.ships, sb.ships);
    assert_eq!((sa.reports_used, sa.samples), (sb.reports_used, sb.samples));
}

#[test]
fn the_length_class_drops_the_rows_of_ships_outside_it() {
    let fixture = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/ais/dma-2024.csv");
    // KRONBORG is 60 m overall (Lpp 55.2 m by Table 3), MAERSK ESSEN 366 m.
    let options = AisOptions {
        min_sog_kn: 0.0,
        lpp_class: Some("100:400".parse().unwrap()),
        ..AisOptions::default()
    };
    let ais = read_observations(&fixture, &options, &mut |_, _| {})
        .unwrap()
        .ais
        .unwrap();
    use fairway::observe::ais::Drop;
    assert_eq!(ais.ships.len(), 1, "{:?}", ais.ships);
    assert_eq!(ais.ships[0].mmsi, 636_019_825);
    assert_eq!(ais.dropped.get(&Drop::LppClass), Some(&3));
    assert_eq!(ais.first_line.get(&Drop::LppClass), Some(&2));
}

#[test]
fn long_gaps_are_not_bridged_speedless_rows_pass_no_minimum() {
    let dir = tempfile::tempdir().unwrap();
    // One ship north at 10 kn (0.0025° of latitude in 30 s is 278 m, 18 kn
    // allowed): reports at 0 and 30 s, a silence, then 600 and 630 s; the
    // speed is missing on one row.
    let text = "MMSI,BaseDateTime,LAT,LON,SOG,COG,Heading,Length\n\
                1,2023-01-01T00:00:00,55.0000,12.0,10,0,0,100\n\
                1,2023-01-01T00:00:30,55.0025,12.0,,0,0,100\n\
                1,2023-01-01T00:10:00,55.0500,12.0,10,0,0,100\n\
                1,2023-01-01T00:10:30,55.0525,12.0,10,0,0,100\n";
    let path = write(dir.path(), "gap.csv", text.as_bytes());
    let options = AisOptions {
        min_sog_kn: 0.0,
        ..AisOptions::default()
    };
    let ais = read_observations(&path, &options, &mut |_, _| {})
        .unwrap()
        .ais
        .unwrap();
    // 0, 30, 600 and 630 s: not the 18 grid times of the 570 s silence.
    assert_eq!(ais.samples, 4);
    assert_eq!(ais.reports_used, 4);
    // With the default minimum of 2 kn the row without a speed goes.
    let ais = read_observations(&path, &AisOptions::default(), &mut |_, _| {})
        .unwrap()
        .ais
        .unwrap();
    assert_eq!(ais.reports_used, 3);
    assert_eq!(ais.samples, 2);
}

#[test]
fn the_bow_is_placed_from_the_antenna_by_a_or_half_the_length() {
    let dir = tempfile::tempdir().unwrap();
    // Two ships on one course at 10 kn, north (heading 0) or east (90).
    // The leader's antenna is at the frame's origin (its first report) with
    // A = 40 m: bow 40 m ahead. The follower's antenna is 200 m astern, no
    // A, 100 m long: bow 50 m ahead of it. So the follower's bow is
    // 40 + 200 − 50 = 190 m behind the leader's, on its line.
    for heading in [0, 90] {
        // Metres to degrees at 55° N: 111 250 m a degree of latitude,
        // 64 029 m of longitude (WGS84).
        let (dlat, dlon) = if heading == 0 {
            (1.0 / 111_250.0, 0.0)
        } else {
            (0.0, 1.0 / 64_029.0)
        };
        let row = |t: &str, mmsi: u32, back_m: f64, a: &str| {
            let (lat, lon) = (55.0 - back_m * dlat, 12.0 - back_m * dlon);
            format!(
                "{t},Class A,{mmsi},{lat:.8},{lon:.8},Under way,0,10,{heading},{heading},Cargo,100,{a}\n"
            )
        };
        let mut text = String::from(
            "# Timestamp,Type of mobile,MMSI,Latitude,Longitude,Navigational status,ROT,SOG,COG,Heading,Ship type,Length,A\n",
        );
        // 154.3 m in 30 s is 10 kn.
        for (t, ahead_m) in [("15/12/2026 08:00:00", 0.0), ("15/12/2026 08:00:30", 154.3)] {
            text += &row(t, 211_000_001, -ahead_m, "40");
            text += &row(t, 211_000_002, 200.0 - ahead_m, "");
        }
        let path = write(dir.path(), "two.csv", text.as_bytes());
        let options = AisOptions {
            min_sog_kn: 0.0,
            ..AisOptions::default()
        };
        let obs = read_observations(&path, &options, &mut |_, _| {}).unwrap();
        // 08:00:00 and 08:00:30 are both on the 30 s grid.
        assert_eq!(obs.pairs.len(), 2, "{heading}: {:?}", obs.pairs);
        for p in &obs.pairs {
            assert!((p.xi_m + 190.0).abs() < 0.5, "{heading}: {p:?}");
            assert!(p.eta_m.abs() < 0.5, "{heading}: {p:?}");
        }
    }
}
