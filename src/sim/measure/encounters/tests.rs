use super::*;

fn path(id: u64, x0_m: f64, x1_m: f64, offset_m: f64) -> StepPath {
    StepPath {
        id,
        x0_m,
        x1_m,
        offset_m,
        lpp_m: 100.0,
        breadth_m: 16.0,
        speed_mps: (x1_m - x0_m).abs() / 10.0,
        loa_m: 105.0,
        desired_speed_mps: 5.0,
    }
}

#[test]
fn opposing_bows_meet_where_their_gap_closes_within_the_step() {
    // Down from 1 000 to 1 060 m, up (mirrored) from 1 100 to 1 000 m in a
    // 10 s step from t = 50 s: the gap −100 m becomes +60 m, closing at
    // τ = 100/160 = 0.625, at t = 56.25 s and 1 037.5 m. Offsets −40 and
    // +40 m, breadths 16 m: 80 − 16 = 64 m hull to hull.
    let down = [path(3, 1000.0, 1060.0, -40.0)];
    let mut up = [path(8, 1100.0, 1000.0, 40.0), path(9, 1300.0, 1200.0, 40.0)];
    let mut out = Vec::new();
    meetings((50.0, 10.0), &down, &mut up, 100.0, &mut out);
    assert_eq!(out.len(), 1, "{out:?}");
    let m = out[0];
    assert_eq!((m.ship_a, m.ship_b, m.kind), (3, 8, EncounterKind::Meeting));
    assert!((m.t_s - 56.25).abs() < 1e-12, "{m:?}");
    assert!((m.chainage_m - 1037.5).abs() < 1e-9, "{m:?}");
    assert!((m.passing_m - 64.0).abs() < 1e-12, "{m:?}");
    // An up bow in reach that has not yet come abeam: no meeting with it.
    let down = [path(3, 1000.0, 1060.0, -40.0)];
    let mut up = [path(8, 1100.0, 1070.0, 40.0)];
    let mut out = Vec::new();
    meetings((50.0, 10.0), &down, &mut up, 80.0, &mut out);
    assert!(out.is_empty(), "{out:?}");
    // A stopped up ship (held at a line) is met all the same.
    let mut up = [path(9, 1030.0, 1030.0, 40.0)];
    meetings((50.0, 10.0), &down, &mut up, 0.0, &mut out);
    assert_eq!(out.len(), 1, "{out:?}");
    assert!((out[0].chainage_m - 1030.0).abs() < 1e-9, "{:?}", out[0]);
    // Already past each other at the start: no second meeting.
    let down = [path(3, 1060.0, 1120.0, -40.0)];
    let mut up = [path(8, 1000.0, 900.0, 40.0)];
    let mut out = Vec::new();
    meetings((60.0, 10.0), &down, &mut up, 100.0, &mut out);
    assert!(out.is_empty(), "{out:?}");
}

#[test]
fn every_pair_whose_order_changes_is_one_overtaking() {
    // Front to back at the start: 0 at 500, 1 at 480, 2 at 450. Ship 2
    // ends at 530, past both (at 520 and 510): two overtakings; 1 stays
    // behind 0.
    let mut paths = [
        path(0, 500.0, 520.0, 0.0),
        path(1, 480.0, 510.0, 30.0),
        path(2, 450.0, 530.0, 60.0),
    ];
    let mut out = Vec::new();
    overtakings(
        (0.0, 10.0),
        Direction::Down,
        (&mut paths.clone(), 5000.0),
        &mut out,
    );
    let pairs: Vec<(u64, u64)> = out.iter().map(|e| (e.ship_a, e.ship_b)).collect();
    assert_eq!(pairs, vec![(2, 1), (2, 0)]);
    // Past 1: the gap −30 m becomes +20 m at τ = 0.6, at 498 m.
    assert!((out[0].t_s - 6.0).abs() < 1e-12, "{:?}", out[0]);
    assert!((out[0].chainage_m - 498.0).abs() < 1e-9, "{:?}", out[0]);
    // Past 0: −50 becomes +10 at τ = 5/6, at 450 + 80 × 5/6 m.
    assert!((out[1].chainage_m - (450.0 + 80.0 * 5.0 / 6.0)).abs() < 1e-9);
    assert!((out[1].passing_m - 44.0).abs() < 1e-12, "{:?}", out[1]);
    // In order at the end: none.
    let mut out = Vec::new();
    overtakings(
        (0.0, 10.0),
        Direction::Down,
        (&mut paths[..2], 5000.0),
        &mut out,
    );
    assert!(out.is_empty());
    // Past the end of the fairway both have left: on one 510 m long only
    // the overtaking at 498 m is in it, on one 490 m long neither.
    overtakings(
        (0.0, 10.0),
        Direction::Down,
        (&mut paths.clone(), 510.0),
        &mut out,
    );
    assert_eq!(
        out.iter().map(|e| (e.ship_a, e.ship_b)).collect::<Vec<_>>(),
        vec![(2, 1)]
    );
    out.clear();
    overtakings(
        (0.0, 10.0),
        Direction::Down,
        (&mut paths.clone(), 490.0),
        &mut out,
    );
    assert!(out.is_empty());
}

fn meeting_at(t_s: f64, chainage_m: f64, passing_m: f64) -> Encounter {
    let d = path(0, chainage_m, chainage_m, -0.5 * (passing_m + 16.0));
    let u = path(1, chainage_m, chainage_m, 0.5 * (passing_m + 16.0));
    encounter(
        EncounterKind::Meeting,
        (Direction::Down, &d),
        (Direction::Up, &u),
        (t_s, 0.0, 0.0),
    )
}

#[test]
fn the_summary_counts_the_window_and_region_by_section_beside_eq_m1() {
    let sections = [
        Section {
            start_m: 0.0,
            end_m: 2000.0,
            width_m: 500.0,
            bend_radius_m: None,
        },
        Section {
            start_m: 2000.0,
            end_m: 5000.0,
            width_m: 500.0,
            bend_radius_m: Some(3000.0),
        },
    ];
    let counted = Counted {
        window_s: (3600.0, 10800.0),
        region_m: (1000.0, 5000.0),
        sections: &sections,
    };
    let events = [
        meeting_at(4000.0, 1500.0, 30.0),
        meeting_at(5000.0, 2000.0, 10.0),
        meeting_at(6000.0, 5000.0, 50.0),
        meeting_at(7000.0, 900.0, 1.0),   // before the region
        meeting_at(11000.0, 3000.0, 2.0), // after the window
    ];
    // 20 ships/h each way at 10 kn (18.52 km/h) on the region's 4 km:
    // 20 × 20 × 4 × 2/18.52 = 172.786 meetings/h.
    let stream = StreamFlow {
        flow_ships_per_h: 20.0,
        space_mean_speed_kn: 10.0,
        gate_speeds_kn: vec![10.0; 40],
    };
    let s = meeting_summary(&events, counted, &[stream.clone(), stream.clone()]);
    assert_eq!(s.count, 3);
    assert!((s.per_h - 1.5).abs() < 1e-12, "3 in 2 h: {s:?}");
    assert!(
        (s.theory_per_h - 20.0 * 20.0 * 4.0 * 2.0 / 18.52).abs() < 1e-9,
        "{s:?}"
    );
    assert_eq!(s.min_passing_m, Some(10.0));
    assert_eq!(s.passing_median_m, Some(30.0));
    let counts: Vec<u64> = s.by_section.iter().map(|c| c.count).collect();
    assert_eq!(
        counts,
        vec![1, 2],
        "2000 m opens the second, 5000 m ends it"
    );
    // Offsets ∓(p + 16)/2: down −23 ± 10 m, up +23 ± 10 m (sample SDs),
    // σ = √200 m, μ = −46 m, B̄ = 16 m: P_G = Φ(62/√200) − Φ(30/√200)
    // = 0.999994 − 0.983053 = 0.016942, times eq. M1.
    let p = s.head_on_candidates_per_h.unwrap();
    assert!(
        (p - 0.016942 * s.theory_per_h).abs() < 1e-5 * s.theory_per_h,
        "{p}"
    );
    // One stream: no meetings expected; one speed: no overtakings.
    assert_eq!(
        meeting_summary(&[], counted, std::slice::from_ref(&stream)).theory_per_h,
        0.0
    );
    assert_eq!(overtaking_summary(&events, counted, &[stream]).count, 0);
}

#[test]
fn an_event_seen_from_the_other_end_has_its_chainage_and_offsets_mirrored() {
    let d = path(0, 990.0, 1010.0, -30.0);
    let u = path(1, 1010.0, 990.0, 50.0);
    let e = encounter(
        EncounterKind::Overtaking,
        (Direction::Up, &d),
        (Direction::Up, &u),
        (0.0, 10.0, 0.5),
    );
    let m = e.mirrored(5000.0);
    assert_eq!(
        (m.chainage_m, m.offset_a_m, m.offset_b_m),
        (4000.0, 30.0, -50.0)
    );
    assert_eq!(
        (m.t_s, m.passing_m, m.ship_a),
        (e.t_s, e.passing_m, e.ship_a)
    );
}

#[test]
fn one_meeting_gives_a_finite_head_on_figure() {
    let sections = [Section {
        start_m: 0.0,
        end_m: 5000.0,
        width_m: 500.0,
        bend_radius_m: None,
    }];
    let counted = Counted {
        window_s: (0.0, 3600.0),
        region_m: (0.0, 5000.0),
        sections: &sections,
    };
    let stream = StreamFlow {
        flow_ships_per_h: 10.0,
        space_mean_speed_kn: 10.0,
        gate_speeds_kn: vec![10.0; 10],
    };
    // Offsets ∓13 m, breadth 16 m: with one meeting the SDs are 0, and
    // centres 26 m apart never touch.
    let s = meeting_summary(
        &[meeting_at(100.0, 2500.0, 10.0)],
        counted,
        &[stream.clone(), stream],
    );
    assert_eq!(s.count, 1);
    assert_eq!(s.head_on_candidates_per_h, Some(0.0), "{s:?}");
}
