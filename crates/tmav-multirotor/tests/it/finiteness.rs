//! `RigidBodyState::is_finite` tests its thirteen components through one sum; it must agree
//! with the component-by-component test for every component and every kind of non-finite
//! value, and for finite values whose sum overflows.

use glam::{DQuat, DVec3};
use tmav_multirotor::RigidBodyState;

fn components(state: &RigidBodyState) -> [f64; 13] {
    let mut out = [0.0; 13];
    out[..3].copy_from_slice(&state.position.to_array());
    out[3..6].copy_from_slice(&state.velocity.to_array());
    out[6..10].copy_from_slice(&state.attitude.to_array());
    out[10..].copy_from_slice(&state.rate_body.to_array());
    out
}

fn with_component(k: usize, value: f64) -> RigidBodyState {
    let mut c = components(&RigidBodyState::at_rest(DVec3::new(1.0, -2.0, 3.0)));
    c[k] = value;
    RigidBodyState {
        position: DVec3::from_slice(&c[..3]),
        velocity: DVec3::from_slice(&c[3..6]),
        attitude: DQuat::from_slice(&c[6..10]),
        rate_body: DVec3::from_slice(&c[10..]),
    }
}

/// Exact: a boolean, so no tolerance.
#[test]
fn any_non_finite_component_is_found_and_an_overflowing_sum_is_not_mistaken_for_one() {
    for k in 0..13 {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let state = with_component(k, bad);
            assert!(!state.is_finite(), "component {k} = {bad}");
            assert!(state.first_non_finite().is_some());
        }
        for big in [f64::MAX, -f64::MAX] {
            assert!(with_component(k, big).is_finite(), "component {k} = {big}");
        }
    }
    let all_big = RigidBodyState {
        position: DVec3::splat(f64::MAX),
        velocity: DVec3::splat(f64::MAX),
        attitude: DQuat::from_xyzw(f64::MAX, f64::MAX, f64::MAX, f64::MAX),
        rate_body: DVec3::splat(-f64::MAX),
    };
    assert!(all_big.is_finite(), "a sum that overflows must fall back to the exact test");
    assert!(RigidBodyState::at_rest(DVec3::ZERO).is_finite());
}
