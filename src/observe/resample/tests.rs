use super::*;

#[test]
fn the_median_speed_is_the_centre_of_its_tenth_of_a_knot() {
    let mut h = SpeedHistogram::default();
    assert!(h.median_kn().is_nan());
    // 8.0, 8.04, 9.5 and 12.0 kn, and one not available: bins 80, 80,
    // 95 and 120. The median is the first bin where more than half (2
    // of 4) have been counted: 95, centred at 9.55 kn.
    for v in [12.0, 8.0, f32::NAN, 9.5, 8.04] {
        h.add(v);
    }
    assert_eq!(h.n, 4);
    assert!((h.median_kn() - 9.55).abs() < 1e-9, "{}", h.median_kn());
    h.add(8.01);
    // Five: the third is in bin 80.
    assert!((h.median_kn() - 8.05).abs() < 1e-9, "{}", h.median_kn());
    // Beyond the top bin, counted in it.
    h.add(99.0);
    assert_eq!(h.counts[h.counts.len() - 1], 1);
}

#[test]
fn headings_are_interpolated_on_the_shorter_arc() {
    assert_eq!(lerp_heading_deg(350.0, 10.0, 0.5), 0.0);
    assert_eq!(lerp_heading_deg(10.0, 350.0, 0.25), 5.0);
    assert_eq!(lerp_heading_deg(90.0, 180.0, 0.5), 135.0);
}

#[test]
fn a_jump_is_judged_against_sixty_knots_and_the_noise() {
    let fix = |t_s: i64, lat_deg: f64| Fix {
        t_s,
        lon_deg: 0.0,
        lat_deg,
        sog_kn: 10.0,
        heading_deg: 0.0,
        line: 2,
    };
    // 0.01° of latitude ≈ 1 112 m; in 30 s a ship at 60 kn sails 926 m,
    // with the noise 1 026 m: a jump. In 40 s (1 335 m): not.
    assert!(jumps(&fix(0, 0.0), &fix(30, 0.01)));
    assert!(!jumps(&fix(0, 0.0), &fix(40, 0.01)));
    assert!((rough_distance_m(&fix(0, 0.0), &fix(0, 0.01)) - 1111.95).abs() < 0.1);
    // 0.01° of longitude at 55° N: 1111.95 m · cos 55° = 637.79 m.
    let east = Fix {
        lon_deg: 0.01,
        lat_deg: 55.0,
        ..fix(0, 55.0)
    };
    assert!((rough_distance_m(&fix(0, 55.0), &east) - 637.79).abs() < 0.1);
}

/// What reading `text` as an AIS file finds.
fn read_text(text: &str, options: &AisOptions) -> AisSummary {
    let mut open = || {
        Ok(Source {
            reader: Box::new(std::io::Cursor::new(text.as_bytes().to_vec())),
            file_bytes: text.len() as u64,
            bytes_read: Default::default(),
            compression: super::super::source::Compression::None,
        })
    };
    read_ais("test.csv", &mut open, options, &mut |_, _| {})
        .unwrap()
        .1
}

const MARINE_CADASTRE: &str = "MMSI,BaseDateTime,LAT,LON,SOG,COG,Heading,Length\n";

#[test]
fn reports_the_longest_gap_apart_are_bridged_a_second_more_not() {
    let options = AisOptions {
        sample_s: 30.0,
        max_gap_s: 60.0,
        min_sog_kn: 0.0,
        ..AisOptions::default()
    };
    // North at about 10 kn (0.0028° of latitude, 311 m, a minute).
    // Reports 60 s apart: sampled at 0, 30, 60, 90 and 120 s.
    let exact = format!(
        "{MARINE_CADASTRE}\
             1,2023-01-01T00:00:00,55.0000,12.0,10,0,0,100\n\
             1,2023-01-01T00:01:00,55.0028,12.0,10,0,0,100\n\
             1,2023-01-01T00:02:00,55.0056,12.0,10,0,0,100\n"
    );
    let ais = read_text(&exact, &options);
    assert_eq!((ais.reports_used, ais.samples), (3, 5));
    // 61 s, then 30 s: only the second interval is sampled, at 90 s.
    let over = format!(
        "{MARINE_CADASTRE}\
             1,2023-01-01T00:00:00,55.0000,12.0,10,0,0,100\n\
             1,2023-01-01T00:01:01,55.0028,12.0,10,0,0,100\n\
             1,2023-01-01T00:01:31,55.0042,12.0,10,0,0,100\n"
    );
    let ais = read_text(&over, &options);
    assert_eq!((ais.reports_used, ais.samples), (3, 1));
}

#[test]
fn a_spike_is_judged_by_a_neighbour_the_longest_gap_after_it() {
    let options = AisOptions {
        sample_s: 30.0,
        max_gap_s: 60.0,
        min_sog_kn: 0.0,
        ..AisOptions::default()
    };
    // 11 km off at 30 s, back on the line (463 m from the start at
    // 10 kn) 60 s later: a spike, dropped.
    let spike = |next: &str| {
        read_text(
            &format!(
                "{MARINE_CADASTRE}\
                     1,2023-01-01T00:00:00,55.0000,12.0,10,0,0,100\n\
                     1,2023-01-01T00:00:30,55.1000,12.0,10,0,0,100\n\
                     1,2023-01-01T00:{next},55.0042,12.0,10,0,0,100\n"
            ),
            &options,
        )
    };
    let ais = spike("01:30");
    assert_eq!(ais.dropped.get(&Drop::Jump), Some(&1));
    assert_eq!((ais.track_breaks, ais.reports_used), (0, 2));
    // A second later the next report is beyond the gap: no neighbour to
    // judge by, so the track breaks at the far report and again after it.
    let ais = spike("01:31");
    assert_eq!(ais.dropped.get(&Drop::Jump), None);
    assert_eq!((ais.track_breaks, ais.reports_used), (2, 3));
}

#[test]
fn a_speed_of_102_3_knots_is_counted_as_no_speed_not_as_slow() {
    // 102.3 kn is AIS's "not available", like an empty field.
    let text = format!(
        "{MARINE_CADASTRE}\
             1,2023-01-01T00:00:00,55.0000,12.0,10,0,0,100\n\
             1,2023-01-01T00:00:30,55.0014,12.0,102.3,0,0,100\n\
             1,2023-01-01T00:01:00,55.0028,12.0,,0,0,100\n\
             1,2023-01-01T00:01:30,55.0042,12.0,0.5,0,0,100\n\
             1,2023-01-01T00:02:00,55.0056,12.0,10,0,0,100\n"
    );
    let ais = read_text(&text, &AisOptions::default());
    assert_eq!(ais.dropped.get(&Drop::NoSpeed), Some(&2));
    assert_eq!(ais.dropped.get(&Drop::Slow), Some(&1));
    assert_eq!(
        ais.warnings("test.csv"),
        [
            "test.csv:3: 2 reports dropped: speed over ground not available (empty or 102.3) \
                 (this line is the first)",
            "test.csv:5: 1 report dropped: below the minimum speed (this line is the first)",
        ]
    );
    assert_eq!(ais.reports_used, 2);
    // Without a minimum, every row is kept.
    let all = AisOptions {
        min_sog_kn: 0.0,
        ..AisOptions::default()
    };
    let ais = read_text(&text, &all);
    assert_eq!((ais.reports_used, ais.dropped.len()), (5, 0));
}

#[test]
fn a_negative_marine_cadastre_course_stands_in_for_no_heading() {
    // −159.8 is 249.8° and −110.0 is 299.6° (the course less 409.6°).
    let rows = "1,2023-01-01T00:00:00,55.0000,12.0,10,-159.8,511,100\n\
                    1,2023-01-01T00:00:30,55.0014,12.0,10,-110.0,511,100\n";
    let ais = read_text(&format!("{MARINE_CADASTRE}{rows}"), &AisOptions::default());
    assert_eq!((ais.reports_used, ais.dropped.len()), (2, 0));
    // DMA documents courses from 0 to 360 only: a negative one is not
    // a course.
    let dma = "# Timestamp,Type of mobile,MMSI,Latitude,Longitude,SOG,COG,Heading,Length\n\
                   01/01/2023 00:00:00,Class A,1,55.0000,12.0,10,-159.8,511,100\n\
                   01/01/2023 00:00:30,Class A,1,55.0014,12.0,10,-110.0,511,100\n";
    let ais = read_text(dma, &AisOptions::default());
    assert_eq!(ais.dropped.get(&Drop::NoHeading), Some(&2));
}
