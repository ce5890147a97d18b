//! The reference shaper against its limits and against the time-optimal trapezoid.

use glam::DVec3;
use proptest::prelude::*;
use tmav_control::{ControlError, ReferenceLimits, ReferenceShaper, ShapedReference};

const DT: f64 = 0.002;

fn shaper(max_speed: f64, max_acceleration: f64) -> ReferenceShaper {
    ReferenceShaper::new(ReferenceLimits { max_speed, max_acceleration }).expect("valid limits")
}

/// Steps from `start` towards `waypoint` until at rest on it; returns the steps taken and the
/// states visited (at most `max_steps`).
fn run(
    shaper: &ReferenceShaper,
    start: ShapedReference,
    waypoint: DVec3,
    max_steps: usize,
) -> (usize, Vec<ShapedReference>) {
    let mut state = start;
    let mut states = vec![state];
    for step in 1..=max_steps {
        state = shaper.step(&state, waypoint, DT);
        states.push(state);
        if state.position == waypoint && state.velocity == DVec3::ZERO {
            return (step, states);
        }
    }
    (max_steps, states)
}

/// Rest to rest over 8.5 m at 2 m/s and 1 m/s^2 the time-optimal profile is a trapezoid of
/// `D / v + v / a` = 6.25 s. The discrete shaper brakes on the exact stopping distance of its
/// own steps, so it arrives within a few steps of that (tolerance 5 steps = 10 ms: the
/// braking speed is rounded to whole steps of `a dt` near the end), at rest, exactly on the
/// waypoint, and its peak speed is the limit.
#[test]
fn rest_to_rest_follows_the_trapezoid() {
    let s = shaper(2.0, 1.0);
    let waypoint = DVec3::new(0.0, -8.5, 0.0);
    let (steps, states) = run(&s, ShapedReference::at_rest(DVec3::ZERO), waypoint, 10_000);
    let time = steps as f64 * DT;
    assert!((time - 6.25).abs() <= 5.0 * DT, "arrived after {time} s");
    let peak = states.iter().map(|r| r.velocity.length()).fold(0.0, f64::max);
    assert!((peak - 2.0).abs() < 1e-12, "peak speed {peak}");
    // The path is the straight segment.
    assert!(states.iter().all(|r| r.position.x == 0.0 && r.position.z == 0.0));
}

/// A short hop never reaches the speed limit: the profile is a triangle of time
/// `2 sqrt(D / a)` = 2 s for 1 m at 1 m/s^2, peak speed `sqrt(D a)` = 1 m/s (tolerances: 5
/// steps, and 1 % of the peak for the whole-step rounding of the braking speed).
#[test]
fn a_short_hop_is_a_triangle() {
    let s = shaper(2.0, 1.0);
    let (steps, states) =
        run(&s, ShapedReference::at_rest(DVec3::ZERO), DVec3::new(0.6, 0.0, 0.8), 10_000);
    let time = steps as f64 * DT;
    assert!((time - 2.0).abs() <= 5.0 * DT, "arrived after {time} s");
    let peak = states.iter().map(|r| r.velocity.length()).fold(0.0, f64::max);
    assert!((peak - 1.0).abs() < 0.01, "peak speed {peak}");
}

/// A reference at rest on its waypoint stays there, bit for bit.
#[test]
fn at_rest_on_the_waypoint_stays() {
    let s = shaper(2.0, 1.0);
    let here = ShapedReference::at_rest(DVec3::new(4.24, 4.24, 8.0));
    assert_eq!(s.step(&here, here.position, DT), here);
}

#[test]
fn limits_must_be_positive_and_finite() {
    for (speed, acceleration, parameter) in [
        (0.0, 1.0, "reference_shaping.max_speed"),
        (f64::NAN, 1.0, "reference_shaping.max_speed"),
        (2.0, -1.0, "reference_shaping.max_acceleration"),
        (2.0, f64::INFINITY, "reference_shaping.max_acceleration"),
    ] {
        let refused = ReferenceShaper::new(ReferenceLimits {
            max_speed: speed,
            max_acceleration: acceleration,
        });
        assert!(
            matches!(refused, Err(ControlError::NotPositive { parameter: p, .. }) if p == parameter),
            "{speed}, {acceleration}: {refused:?}"
        );
    }
}

fn vector(scale: f64) -> impl Strategy<Value = DVec3> {
    (-scale..scale, -scale..scale, -scale..scale).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

proptest! {
    /// From any start within the speed limit, towards any waypoint (one that moves halfway
    /// through, too), the shaped velocity never exceeds the speed limit and never changes by
    /// more than `a dt` in a step (relative tolerance 1e-12: one rounding of the norm), and
    /// the reference ends at rest on the final waypoint: within the time a rest-to-rest
    /// trapezoid over the distance plus the braking from the initial speed needs, with 2 s
    /// to spare for the turn.
    #[test]
    fn shaper_keeps_its_limits_and_arrives(
        max_speed in 0.1f64..10.0,
        max_acceleration in 0.1f64..10.0,
        start in vector(20.0),
        initial_direction in vector(1.0),
        initial_fraction in 0.0f64..1.0,
        first in vector(20.0),
        second in vector(20.0),
    ) {
        let s = shaper(max_speed, max_acceleration);
        let velocity = initial_direction.normalize_or_zero() * max_speed * initial_fraction;
        let mut state = ShapedReference { position: start, velocity };
        let distance = (first - start).length() + (second - first).length();
        let budget = 2.0 * (distance / max_speed + 2.0 * max_speed / max_acceleration) + 2.0;
        let steps = (budget / DT).ceil() as usize;
        let mut arrived = false;
        for step in 0..steps {
            let waypoint = if step < 200 { first } else { second };
            let next = s.step(&state, waypoint, DT);
            prop_assert!(next.velocity.length() <= max_speed * (1.0 + 1e-12),
                "speed {} > {max_speed}", next.velocity.length());
            prop_assert!((next.velocity - state.velocity).length() <= max_acceleration * DT * (1.0 + 1e-12),
                "acceleration {} > {max_acceleration}", (next.velocity - state.velocity).length() / DT);
            state = next;
            if step >= 200 && state.position == second && state.velocity == DVec3::ZERO {
                arrived = true;
                break;
            }
        }
        prop_assert!(arrived, "not at rest on {second} after {budget} s: {state:?}");
    }
}
