use super::*;

fn record(fields: &[&str]) -> csv::StringRecord {
    csv::StringRecord::from(fields.to_vec())
}

#[test]
fn a_marine_cadastre_row_is_read_with_its_columns_in_any_order() {
    let cols = Columns::from_header(&[
        "base_date_time",
        "mmsi",
        "latitude",
        "longitude",
        "sog",
        "cog",
        "heading",
        "vessel_type",
        "length",
    ])
    .unwrap();
    let r = cols
        .report(&record(&[
            "2023-06-01T12:00:30",
            "367000001",
            "29.5",
            "-94.8",
            "10.5",
            "45.0",
            "511",
            "70",
            "180",
        ]))
        .unwrap();
    assert_eq!(r.mmsi, 367_000_001);
    assert_eq!(r.t_s, 1_685_620_830);
    assert_eq!((r.lon_deg, r.lat_deg), (-94.8, 29.5));
    // Heading 511: the course instead.
    assert_eq!(r.heading_deg, 45.0);
    assert_eq!(r.loa_m, 180.0);
    assert_eq!(r.ship_type, ShipType::Cargo);
    assert!(r.to_bow_m.is_nan());
}

#[test]
fn a_dma_row_without_length_takes_it_from_the_antenna_offsets() {
    let cols = Columns::from_header(&[
        "# Timestamp",
        "Type of mobile",
        "MMSI",
        "Latitude",
        "Longitude",
        "SOG",
        "COG",
        "Heading",
        "Ship type",
        "Length",
        "A",
        "B",
    ])
    .unwrap();
    let r = cols
        .report(&record(&[
            "15/12/2026 08:00:00",
            "Class A",
            "219000001",
            "55.5",
            "12.6",
            "8.0",
            "10.0",
            "12",
            "Tanker",
            "",
            "150",
            "30",
        ]))
        .unwrap();
    assert_eq!(r.heading_deg, 12.0);
    assert_eq!(r.loa_m, 180.0);
    assert_eq!(r.to_bow_m, 150.0);
    assert_eq!(r.ship_type, ShipType::Tanker);
    let base = |mobile: &str, lat: &str, heading: &str, cog: &str| {
        cols.report(&record(&[
            "15/12/2026 08:00:00",
            mobile,
            "219000001",
            lat,
            "12.6",
            "8.0",
            cog,
            heading,
            "Cargo",
            "100",
            "",
            "",
        ]))
    };
    assert_eq!(
        base("Base Station", "55.5", "12", "10"),
        Err(Drop::NotAShip)
    );
    assert_eq!(base("Class A", "91", "12", "10"), Err(Drop::BadPosition));
    assert_eq!(base("Class A", "55.5", "511", "360"), Err(Drop::NoHeading));
    assert!(base("Class B", "55.5", "", "10").is_ok());
}

#[test]
fn a_negative_marine_cadastre_course_plus_409_6_is_the_heading() {
    let cols = Columns::from_header(&[
        "BaseDateTime",
        "MMSI",
        "LAT",
        "LON",
        "SOG",
        "COG",
        "Heading",
    ])
    .unwrap();
    let row = |cog: &str, heading: &str| {
        cols.report(&record(&[
            "2023-06-01T12:00:30",
            "367000001",
            "29.5",
            "-94.8",
            "10.5",
            cog,
            heading,
        ]))
    };
    // Ships whose heading is known: the course decoded lies within a
    // degree of it, to the tenth.
    for (cog, heading, course) in [
        ("-159.8", "250", 249.8),
        ("-110.0", "300", 299.6),
        ("-204.8", "205", 204.8),
        ("-49.7", "359", 359.9),
    ] {
        let r = row(cog, heading).unwrap();
        assert_eq!(r.course_deg, course, "{cog}");
        assert!((r.course_deg - r.heading_deg).abs() < 1.0, "{cog}: {r:?}");
    }
    // A positive course is as written.
    assert_eq!(row("141.3", "140").unwrap().course_deg, 141.3);
    // Without a heading the decoded course stands in for it.
    assert_eq!(row("-159.8", "511").unwrap().heading_deg, 249.8);
    // "Not available" is 360, and −49.6 so written; −309.6 is not in
    // the encoding at all.
    for cog in ["360", "-49.6", "-49.5", "-309.6"] {
        assert_eq!(row(cog, "511"), Err(Drop::NoHeading), "{cog}");
        assert!(row(cog, "90").unwrap().course_deg.is_nan(), "{cog}");
    }
}

#[test]
fn a_negative_dma_course_is_not_a_course() {
    let cols = Columns::from_header(&[
        "# Timestamp",
        "MMSI",
        "Latitude",
        "Longitude",
        "SOG",
        "COG",
        "Heading",
    ])
    .unwrap();
    let row = |cog: &str, heading: &str| {
        cols.report(&record(&[
            "15/12/2026 08:00:00",
            "219000001",
            "55.5",
            "12.6",
            "8.0",
            cog,
            heading,
        ]))
    };
    assert_eq!(row("-159.8", "511"), Err(Drop::NoHeading));
    assert_eq!(row("249.8", "511").unwrap().heading_deg, 249.8);
}

#[test]
fn days_from_civil_matches_known_dates() {
    assert_eq!(days_from_civil(1970, 1, 1), 0);
    assert_eq!(days_from_civil(2000, 3, 1), 11_017);
    assert_eq!(days_from_civil(1969, 12, 31), -1);
    // 2024 is a leap year: 29 February exists.
    assert_eq!(parse_time_s("29/02/2024 00:00:00"), Some(1_709_164_800));
    assert_eq!(parse_time_s("29/02/2023 00:00:00"), None);
}
