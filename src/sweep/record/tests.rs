use super::*;

/// A run's metrics, for the tests of the records and their summary.
pub(crate) fn metrics() -> RunMetrics {
    let text = "0,7,25,250,2.256,201.4,110.8,148.5,297,24.2,0.71,38.3,0.854,8.37,1.0,true,\
                    446,398,48,0,0,0,201.9,146.3,278.8,153.9,2,0.957,188.6,153.9,2,0.735,0.965,\
                    0.965,0.892,10800,400000,0,1,50,0.325,2.5,2.1,9.5,0.03,0.851,false,\
                    0,0,97.1,0.5,0.52,87.1,89.8,1754,35.2,104.6,24.7,33.1,28.4";
    csv::StringRecord::from(text.split(',').collect::<Vec<_>>())
        .deserialize(None)
        .unwrap()
}

fn sweep_header() -> Vec<String> {
    ["task_id", "grid_point", "entry.policy"]
        .into_iter()
        .chain(RunMetrics::columns().iter().copied())
        .map(str::to_string)
        .collect()
}

#[test]
fn records_round_trip_with_display_numbers() {
    let record = RunRecord {
        task_id: 3,
        grid_point: 1,
        axis_values: vec!["earliest".into()],
        metrics: RunMetrics {
            dt_s: 1e-7,
            ..metrics()
        },
        intervals: Vec::new(),
    };
    let bytes = csv_bytes(&sweep_header(), std::slice::from_ref(&record)).unwrap();
    let text = String::from_utf8(bytes.clone()).unwrap();
    // Display, not an exponent, and 25 rather than 25.0.
    assert!(text.contains(",0.0000001,50,"), "{text}");
    assert!(
        text.ends_with(
            ",9.5,0.03,0.851,false,0,0,97.1,0.5,0.52,87.1,89.8,1754,35.2,104.6,24.7,33.1,28.4\n"
        ),
        "{text}"
    );
    assert!(text.contains("\n3,1,earliest,0,7,25,250,"), "{text}");
    assert_eq!(
        parse_csv(&bytes, &sweep_header()).unwrap(),
        vec![record.clone()]
    );
    // Saturated demand has no waits: an empty cell, read back as NaN.
    let saturated = RunRecord {
        metrics: RunMetrics {
            wait_mean_s: f64::NAN,
            ..record.metrics
        },
        ..record
    };
    let bytes = csv_bytes(&sweep_header(), std::slice::from_ref(&saturated)).unwrap();
    let text = String::from_utf8(bytes.clone()).unwrap();
    assert!(
        text.contains(",0.0000001,50,0.325,2.5,,9.5,0.03,"),
        "{text}"
    );
    assert!(!text.contains("NaN"));
    assert!(
        parse_csv(&bytes, &sweep_header()).unwrap()[0]
            .metrics
            .wait_mean_s
            .is_nan()
    );
}

#[test]
fn a_field_of_the_wrong_type_is_named() {
    let record = RunRecord {
        task_id: 0,
        grid_point: 0,
        axis_values: vec!["earliest".into()],
        metrics: metrics(),
        intervals: Vec::new(),
    };
    let text = String::from_utf8(csv_bytes(&sweep_header(), &[record]).unwrap()).unwrap();
    let broken = text.replace(",true,", ",maybe,");
    let e = parse_csv(broken.as_bytes(), &sweep_header()).unwrap_err();
    assert_eq!(e.line, 2);
    assert!(e.message.starts_with("saturated:"), "{e}");
    let e = parse_csv(text.replace("\n0,0,", "\nx,0,").as_bytes(), &sweep_header());
    assert!(e.unwrap_err().message.starts_with("task_id:"));
}

#[test]
fn a_non_finite_result_is_refused_and_a_missing_wait_is_not() {
    let record = RunRecord {
        task_id: 0,
        grid_point: 0,
        axis_values: vec!["earliest".into()],
        metrics: metrics(),
        intervals: Vec::new(),
    };
    let text = String::from_utf8(csv_bytes(&sweep_header(), &[record]).unwrap()).unwrap();
    // The flow, 148.5, edited to NaN; then the packing number to inf.
    let e = parse_csv(text.replace(",148.5,", ",NaN,").as_bytes(), &sweep_header());
    assert_eq!(
        e.unwrap_err().to_string(),
        "line 2: flow_ships_per_h: `NaN` is not a finite number; a run always gives one"
    );
    let e = parse_csv(text.replace(",0.854,", ",inf,").as_bytes(), &sweep_header());
    assert!(e.unwrap_err().message.starts_with("packing_rs: `inf`"));
    // The mean wait (the fourth field from the end) may be missing.
    let waits = text.replace(",2.1,9.5,0.03,", ",NaN,9.5,0.03,");
    assert!(
        parse_csv(waits.as_bytes(), &sweep_header()).unwrap()[0]
            .metrics
            .wait_mean_s
            .is_nan()
    );
}
