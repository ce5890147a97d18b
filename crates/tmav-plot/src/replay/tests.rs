//! Unit tests of the replay's data: the attitude against tmav-attitude, the decimation, the
//! columns drawn when present, and any numbers accepted.

use glam::DVec3;
use tmav_attitude::{EulerOrder, euler_angles};

use super::{NODE_BUDGET, ReplayScene, VALUE_BUDGET, attitude, kept_rows, replay};

use crate::tether_shape::TetherSnapshot;

fn scene() -> ReplayScene {
    ReplayScene {
        anchor: Some(DVec3::ZERO),
        attachment_offset_body: DVec3::new(0.0, 0.0, -0.1),
        waypoints: vec![DVec3::new(4.0, 4.0, 8.0), DVec3::new(4.0, -4.0, 8.0)],
        start: DVec3::ZERO,
        tension_setpoint: Some(5.0),
        thrust_max: Some(40.0),
        euler_order: EulerOrder::Zyx,
        ground_height: Some(0.0),
        rotor_positions_body: Vec::new(),
    }
}

/// A column of a made-up trajectory file: its name and its value at each time.
type Column<'a> = (&'a str, fn(f64) -> f64);

/// A trajectory file with the given extra columns (each `f(t)`), `rows` rows 0.01 s apart.
fn csv(rows: usize, extra: &[Column<'_>]) -> String {
    let mut text = String::from("t,x,y,z,roll_deg,pitch_deg,yaw_deg,tension,slack");
    for (name, _) in extra {
        text.push(',');
        text.push_str(name);
    }
    text.push('\n');
    for row in 0..rows {
        let t = row as f64 * 0.01;
        text.push_str(&format!(
            "{t},{},{},{},{},{},{},{},0",
            t.sin(),
            t.cos(),
            8.0 + 0.1 * t,
            5.0 * t.sin(),
            3.0,
            10.0 * t,
            5.0 + t.sin()
        ));
        for (_, f) in extra {
            text.push_str(&format!(",{}", f(t)));
        }
        text.push('\n');
    }
    text
}

/// The page's attitude is the inverse of the file's Euler angles: for every order and 200
/// attitudes spread over the sphere of rotations, the quaternion rebuilt from the angles
/// tmav-attitude wrote turns every vector as the original does, to 1e-12 (a few ulps of the
/// trigonometry; near the gimbal lock the angles are not unique but the rotation is).
#[test]
fn attitude_inverts_tmav_attitudes_euler_angles_in_every_order() {
    let orders = [
        EulerOrder::Zyx,
        EulerOrder::Zxy,
        EulerOrder::Xyz,
        EulerOrder::Yxz,
        EulerOrder::Xzy,
        EulerOrder::Yzx,
    ];
    for order in orders {
        for k in 0..200 {
            let x = f64::from(k);
            let axis =
                DVec3::new((0.37 * x).sin(), (0.53 * x).cos(), (0.11 * x + 0.3).sin()).normalize();
            let q = glam::DQuat::from_axis_angle(axis, 3.1 * (0.71 * x).sin());
            let back = attitude(order, euler_angles(q, order));
            for v in [DVec3::X, DVec3::Y, DVec3::Z] {
                assert!((q * v - back * v).length() < 1e-12, "{order:?}: {q:?} -> {back:?}");
            }
        }
    }
}

#[test]
fn kept_rows_take_every_kth_and_the_last() {
    assert_eq!(kept_rows(7, 3), [0, 3, 6]);
    assert_eq!(kept_rows(8, 3), [0, 3, 6, 7]);
    assert_eq!(kept_rows(1, 5), [0]);
    assert_eq!(kept_rows(4, 1), [0, 1, 2, 3]);
}

/// Only varying channels count against the budget (a constant costs a number): the eight
/// here (x, y, z, tension and the four quaternion components; pitch and slack are
/// constant) over 20,001 samples are 160,008 numbers, so one sample in 2 is kept; 7,001
/// samples (a 70-s flight) fit whole.
#[test]
fn samples_are_thinned_to_the_budget() {
    let long = replay("long", &scene(), &csv(20_001, &[]), None).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(long.sample_stride, (20_001 * 8usize).div_ceil(VALUE_BUDGET));
    assert_eq!(long.sample_stride, 2);
    assert_eq!(long.frames, 10_001);
    assert!((long.time_span.1 - 200.0).abs() < 1e-9, "{:?}", long.time_span);
    let whole = replay("whole", &scene(), &csv(7001, &[]), None).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!((whole.sample_stride, whole.frames), (1, 7001));
    let short = replay("short", &scene(), &csv(500, &[]), None).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!((short.sample_stride, short.frames), (1, 500));
}

/// Data-driven: without rotor or base columns the page gets no rotor or base channel;
/// with `rotor_K_thrust`, `rotor_K_command` and `base_x..` it gets them all.
#[test]
fn rotors_and_a_moving_base_are_drawn_when_their_columns_are_present() {
    let plain = replay("plain", &scene(), &csv(10, &[]), None).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(plain.rotors, 0);
    assert!(!plain.data.contains("\"r1\"") && !plain.data.contains("\"bx\""));
    let names: Vec<String> = (1..=8)
        .flat_map(|k| [format!("rotor_{k}_thrust"), format!("rotor_{k}_command")])
        .chain(["base_x", "base_y", "base_z"].map(str::to_owned))
        .collect();
    let value: fn(f64) -> f64 = |t| 2.0 + t;
    let named: Vec<Column<'_>> = names.iter().map(|n| (n.as_str(), value)).collect();
    let full = replay("full", &scene(), &csv(10, &named), None).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(full.rotors, 8);
    for channel in ["\"r1\"", "\"r8\"", "\"c8\"", "\"bx\"", "\"by\"", "\"bz\""] {
        assert!(full.data.contains(channel), "{channel}");
    }
}

/// Values that are not numbers or are extreme are carried (as missing or clamped), never
/// refused; a file without `x` is refused naming the column.
#[test]
fn any_numbers_are_accepted_and_a_missing_position_is_refused() {
    let mut text = csv(50, &[]);
    for nasty in ["NaN", "inf", "-inf", "1e308", "-1e308", "5e-324"] {
        text.push_str(&format!(
            "0.5,{nasty},{nasty},{nasty},{nasty},{nasty},{nasty},{nasty},{nasty}\n"
        ));
    }
    let replayed = replay("nasty", &scene(), &text, None).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(replayed.samples, 56);
    assert!(!replayed.data.contains("inf") || replayed.data.contains("Infinity"));
    let error = replay("bad", &scene(), "t,y,z\n0,1,2\n", None).err().map(|e| e.to_string());
    assert_eq!(
        error.as_deref(),
        Some("line 1: the header has no column \"x\" (a replay needs t, x, y, z)")
    );
    let error = replay("bad", &scene(), "t,x,y,z\n0,1,two,3\n", None).err().map(|e| e.to_string());
    assert_eq!(error.as_deref(), Some("line 2: column y: expected a number, got \"two\""));
}

/// A lumped tether's snapshots are thinned so frames x nodes stays within the budget.
#[test]
fn tether_snapshots_are_thinned_to_the_node_budget() {
    let snapshots: Vec<TetherSnapshot> = (0..7001)
        .map(|i| TetherSnapshot {
            time: f64::from(i) * 0.01,
            nodes: (0..21).map(|k| DVec3::new(0.0, 0.0, f64::from(k) * 0.5)).collect(),
            segment_tensions: (0..21).map(|k| (k < 20).then_some(5.0)).collect(),
        })
        .collect();
    let replayed = replay("lumped", &scene(), &csv(7001, &[]), Some(&snapshots))
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(replayed.tether_stride, (7001 * 21usize).div_ceil(NODE_BUDGET));
    assert!(replayed.tether_frames * 21 <= NODE_BUDGET + 21);
}

/// The page says what its tension colour spans (the recorded rows' largest tension:
/// `5 + sin t` over 0..2.99 s peaks at 6.0 N at t = pi/2) and, given it, the run's peak over
/// every step, so a reader comparing it with `summary.json`'s `max_tension` sees why the two
/// differ; without a tension the note is left out.
#[test]
fn the_page_names_the_tension_scale_and_the_runs_peak() {
    let recorded = replay("r", &scene(), &csv(300, &[]), None).unwrap_or_else(|e| panic!("{e}"));
    assert!((recorded.tension_scale - 6.0).abs() < 1e-4, "{}", recorded.tension_scale);
    let section = super::page::replay_section(&recorded.clone().with_run_peak_tension(7.5));
    assert!(
        section.contains(
            "Tension colour: 0 to 6.0 N, the largest tension in <code>trajectory.csv</code>'s 300 rows; the run's peak over every step (<code>summary.json</code>'s <code>max_tension</code>): 7.5 N."
        ),
        "{section}"
    );
    let without_peak = super::page::replay_section(&recorded);
    assert!(without_peak.contains("300 rows.") && !without_peak.contains("peak"));
    let free = csv(10, &[]).replace(",5.", ",0.").replace("tension", "tension_unused");
    let untethered = replay("f", &scene(), &free, None).unwrap_or_else(|e| panic!("{e}"));
    assert!(!super::page::replay_section(&untethered).contains("Tension colour"));
}
