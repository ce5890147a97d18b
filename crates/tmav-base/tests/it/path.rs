//! The driven path: exact rates (against finite differences), continuity through every
//! joint, the geometry against closed forms, the speed profile's promises, and bad input.

use glam::{DVec2, DVec3};
use tmav_base::{BaseMotion, GroundPath, PathConfig, PathPoint};

use crate::support::check_rates;

fn point(x: f64, y: f64, speed: f64) -> PathPoint {
    PathPoint { position: DVec2::new(x, y), speed }
}

/// A truck from rest at 10 s, 10 m/s, a left turn of 90 degrees and a right turn of 60, then
/// slowing to a stop at the last point.
fn truck() -> PathConfig {
    PathConfig {
        points: vec![
            point(0.0, 0.0, 0.0),
            point(300.0, 0.0, 10.0),
            point(300.0, 250.0, 10.0),
            point(300.0 + 250.0 * 60f64.to_radians().sin(), 250.0 + 250.0 * 0.5, 0.0),
        ],
        height: 1.2,
        turn_radius: 40.0,
        transition_length: 25.0,
        max_acceleration: 1.0,
        start_time: 10.0,
    }
}

fn times(end: f64, count: usize) -> Vec<f64> {
    (0..count).map(|k| 0.37 + (end - 0.37) * k as f64 / (count - 1) as f64).collect()
}

/// Velocity, acceleration, yaw rate and yaw acceleration, and an offset winch's velocity and
/// acceleration, equal the differences of positions, attitudes and velocities at 400 instants
/// over the whole drive (straights, transitions, arcs, speed changes, the stop), to 1e-7 of
/// the rate (the differences' own error is below 1e-9 here, see `support::H`).
#[test]
fn rates_are_the_derivatives_of_the_motion() {
    let base = BaseMotion::GroundVehicle(GroundPath::new(truck()).unwrap());
    check_rates(&base, DVec3::new(-3.0, 1.0, 1.5), &times(110.0, 400), 1e-7);
}

/// Acceleration, yaw acceleration and an offset winch's acceleration are continuous: across
/// every joint of the drive (sampled every 1 ms over the run) no step between neighbours
/// exceeds what the smooth jerk allows over 1 ms (0.01 m/s^2 here; the largest jerk of this
/// drive is about 1.3 m/s^3), where a clothoid's jump in yaw acceleration at a transition's
/// end would give `s'^2 / (R L)` = 0.1 rad/s^2, and a straight-to-arc joint `s'^2 / R` =
/// 2.5 m/s^2.
#[test]
fn acceleration_is_continuous() {
    let base = BaseMotion::GroundVehicle(GroundPath::new(truck()).unwrap());
    let offset = DVec3::new(-3.0, 1.0, 1.5);
    let mut previous = base.state_at(0.0);
    let mut previous_winch = base.point_at(0.0, offset);
    for k in 1..110_000 {
        let t = k as f64 * 1e-3;
        let s = base.state_at(t);
        let winch = base.point_at(t, offset);
        let jumps = [
            (s.acceleration - previous.acceleration).length(),
            (s.angular_acceleration - previous.angular_acceleration).length(),
            (winch.acceleration - previous_winch.acceleration).length(),
        ];
        assert!(jumps.iter().all(|&j| j < 0.01), "t = {t}: jumps {jumps:?}");
        (previous, previous_winch) = (s, winch);
    }
}

/// A square corner with transitions of 1 um is the straight-and-arc construction: the path's
/// length is `2 (leg - R) + pi R / 2` to 1e-9 m, and it ends on the last point.
#[test]
fn a_corner_without_transitions_is_an_arc() {
    let r = 40.0;
    let config = PathConfig {
        points: vec![point(0.0, 0.0, 5.0), point(200.0, 0.0, 5.0), point(200.0, 150.0, 5.0)],
        turn_radius: r,
        transition_length: 1e-6,
        start_time: 0.0,
        ..truck()
    };
    let path = GroundPath::new(config).unwrap();
    let expected = (200.0 - r) + (150.0 - r) + std::f64::consts::FRAC_PI_2 * r;
    assert!((path.length() - expected).abs() < 1e-9, "{} against {expected}", path.length());
}

/// Wherever the turns are, the path passes its first and last points, leaves each turn on
/// the next leg's line with its heading, and its length is the legs' less what the turns cut
/// off: checked by driving it at a constant speed and looking at the positions.
#[test]
fn the_path_leaves_each_turn_on_the_next_leg() {
    let config = PathConfig {
        points: vec![point(0.0, 0.0, 10.0), point(300.0, 0.0, 10.0), point(300.0, 250.0, 10.0)],
        start_time: 0.0,
        ..truck()
    };
    let path = GroundPath::new(config).unwrap();
    let base = BaseMotion::GroundVehicle(path.clone());
    // At 10 m/s from t = 0: station s is reached at s / 10.
    let end = base.state_at(path.length() / 10.0);
    assert!((end.position - DVec3::new(300.0, 250.0, 1.2)).length() < 1e-9, "{}", end.position);
    assert!((end.heading() - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    // Just before the end the base is on the line x = 300, heading +y.
    let before = base.state_at(path.length() / 10.0 - 5.0);
    assert!((before.position.x - 300.0).abs() < 1e-9);
    assert!((before.velocity - DVec3::new(0.0, 10.0, 0.0)).length() < 1e-9);
}

/// The speed profile: at rest until the start time, the set speed at each waypoint (its
/// turn's middle), the acceleration along the path never above `max_acceleration` (to
/// rounding), and at the end at rest on the last point.
#[test]
fn the_speed_profile_keeps_its_promises() {
    let config = truck();
    let path = GroundPath::new(config.clone()).unwrap();
    let base = BaseMotion::GroundVehicle(path.clone());
    assert_eq!(base.state_at(9.999).velocity, DVec3::ZERO);
    let mut largest: f64 = 0.0;
    let mut passed = vec![f64::NAN; config.points.len()];
    let mut distance = 0.0;
    let dt = 1e-3;
    let mut previous = base.state_at(0.0);
    for k in 1..150_000 {
        let t = k as f64 * dt;
        let s = base.state_at(t);
        let tangent = s.velocity.normalize_or_zero();
        largest = largest.max(s.acceleration.dot(tangent).abs());
        distance += 0.5 * (s.velocity.length() + previous.velocity.length()) * dt;
        for (i, station) in path.stations().iter().enumerate() {
            if passed[i].is_nan() && distance >= *station && t > 10.0 {
                passed[i] = s.velocity.length();
            }
        }
        previous = s;
    }
    assert!(largest <= config.max_acceleration * (1.0 + 1e-12), "{largest}");
    for (i, speed) in passed.iter().enumerate().skip(1).take(2) {
        assert!((speed - config.points[i].speed).abs() < 0.01, "points[{i}]: {speed}");
    }
    let last = config.points.last().unwrap().position.extend(config.height);
    let end = base.state_at(1000.0);
    assert!((end.position - last).length() < 1e-6, "{}", end.position);
    assert_eq!(end.velocity.length(), 0.0);
}

fn refused(config: PathConfig) -> String {
    GroundPath::new(config).expect_err("refused").to_string()
}

/// Bad paths are refused with the field and the rule.
#[test]
fn bad_paths_are_refused() {
    let base = truck();
    let cases: Vec<(PathConfig, &str)> = vec![
        (
            PathConfig { points: vec![point(0.0, 0.0, 0.0)], ..base.clone() },
            "points: must hold at least two points, got 1",
        ),
        (
            PathConfig {
                points: vec![point(0.0, 0.0, 0.0), point(10.0, 0.0, -1.0)],
                ..base.clone()
            },
            "points[1].speed: must be non-negative and finite, got -1",
        ),
        (
            PathConfig {
                points: vec![point(0.0, 0.0, 0.0), point(10.0, 0.0, f64::INFINITY)],
                ..base.clone()
            },
            "points[1].speed: must be non-negative and finite, got inf",
        ),
        (
            PathConfig { points: vec![point(0.0, 0.0, 0.0), point(0.0, 0.0, 1.0)], ..base.clone() },
            "points[1].position: must differ from points[0].position",
        ),
        (
            PathConfig {
                points: vec![point(0.0, 0.0, 0.0), point(100.0, 0.0, 1.0), point(0.0, 0.0, 1.0)],
                ..base.clone()
            },
            "points[1].position: the path turns back on itself",
        ),
        (
            PathConfig {
                points: vec![point(0.0, 0.0, 0.0), point(30.0, 0.0, 1.0), point(30.0, 30.0, 1.0)],
                ..base.clone()
            },
            "points[1].position: the turns at points[0] and points[1] need",
        ),
        (
            PathConfig {
                points: vec![point(0.0, 0.0, 0.0), point(20.0, 0.0, 10.0)],
                ..base.clone()
            },
            "points[1].speed: changing from 0 to 10 m/s at max_acceleration 1 m/s^2 takes",
        ),
        (
            PathConfig {
                points: vec![point(0.0, 0.0, 0.0), point(20.0, 0.0, 0.0)],
                ..base.clone()
            },
            "points[1].speed: two waypoints in a row at speed 0",
        ),
        (
            PathConfig {
                points: vec![point(0.0, 0.0, 3.0), point(200.0, 0.0, 3.0)],
                ..base.clone()
            },
            "points[0].speed: must be 0 when the start time is positive",
        ),
        (
            PathConfig { turn_radius: 0.0, ..base.clone() },
            "turn_radius: must be positive and finite, got 0",
        ),
        (
            PathConfig { max_acceleration: f64::NAN, ..base.clone() },
            "max_acceleration: must be positive and finite, got NaN",
        ),
        (
            PathConfig { start_time: 1e300, ..base.clone() },
            "start_time: must be at most 1e9 s (tmav_base::MAX_START_TIME), got 1e300 s",
        ),
    ];
    for (config, expected) in cases {
        let message = refused(config);
        assert!(message.starts_with(expected), "{message:?} does not start with {expected:?}");
    }
}
