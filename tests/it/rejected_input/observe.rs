//! Observed inputs: bad AIS options and files, GeoJSON positions that are
//! not [longitude, latitude], and track rows with impossible values are
//! refused naming the flag, or the file with its line or the position's
//! place in the geometry.

use super::refused;

#[test]
fn bad_ais_options_and_files_are_refused_naming_flag_or_file() {
    let fixture = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/ais/dma-2024.csv"
    );
    refused(
        &["observe", fixture, "--sample-s", "0.001"],
        &["--sample-s", "from 1 to 3600 s"],
    );
    refused(
        &["observe", fixture, "--max-gap-s", "1e9"],
        &["--max-gap-s", "86400"],
    );
    refused(
        &["observe", fixture, "--min-sog-kn", "-1"],
        &["--min-sog-kn"],
    );
    refused(
        &["observe", fixture, "--ship-type", "boats"],
        &["`boats` is not a ship type"],
    );
    refused(
        &["fit", fixture, "--area", "nowhere.geojson"],
        &["nowhere.geojson"],
    );
    refused(
        &["observe", "input.txt"],
        &["input.txt:1:", "neither a MarineCadastre"],
    );
    refused(&["fit", "input.txt"], &["input.txt:1:"]);
    refused(
        &[
            "run",
            "--replay",
            "--replay-interval-s",
            "0",
            "--out",
            "out",
        ],
        &["--replay-interval-s"],
    );
    refused(&["replay", "."], &["is not a run's output folder"]);
}

// GeoJSON positions that are not [longitude, latitude]: refused with the
// file and the position's place in the geometry, by `run` (a centreline)
// and by `observe` and `fit` (an area).

#[test]
fn run_refuses_a_one_number_centreline_point_by_file_and_index() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/approach.toml"
    ))
    .unwrap();
    std::fs::write(dir.path().join("approach.toml"), scenario).unwrap();
    std::fs::write(
        dir.path().join("approach.geojson"),
        r#"{"type": "LineString", "coordinates": [[-30.0, 40.0], [-29.93], [-29.88, 40.035]]}"#,
    )
    .unwrap();
    let toml = dir.path().join("approach.toml");
    refused(
        &["run", toml.to_str().unwrap(), "--out", "out"],
        &[
            "fairway.centreline_geojson",
            "approach.geojson has a position of 1 number at coordinates[1] of its LineString \
             ([-29.93]); a position is [longitude, latitude]",
        ],
    );
}

#[test]
fn observe_and_fit_refuse_a_one_number_area_position_by_index() {
    let dir = tempfile::tempdir().unwrap();
    let area = dir.path().join("area.geojson");
    std::fs::write(
        &area,
        r#"{"type": "Polygon", "coordinates": [[[12.5, 55.6], [12.7], [12.7, 55.8], [12.5, 55.6]]]}"#,
    )
    .unwrap();
    let fixture = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/ais/dma-2024.csv"
    );
    for command in ["observe", "fit"] {
        refused(
            &[command, fixture, "--area", area.to_str().unwrap()],
            &[
                "area.geojson: has a position of 1 number at coordinates[0][1] of its Polygon \
               ([12.7]); a position is [longitude, latitude]",
            ],
        );
    }
}

#[test]
fn tracks_with_impossible_speeds_are_refused_by_line() {
    let dir = tempfile::tempdir().unwrap();
    let tracks = dir.path().join("tracks.csv");
    std::fs::write(
        &tracks,
        "t_s,ship_id,x_m,y_m,heading_deg,lpp_m,speed_kn\n0,1,0,0,0,25,8\n10,1,41,0,0,25,-5\n",
    )
    .unwrap();
    refused(
        &["observe", tracks.to_str().unwrap()],
        &["tracks.csv:3:", "speed_kn must be from 0 to 60 kn, got -5"],
    );
}
