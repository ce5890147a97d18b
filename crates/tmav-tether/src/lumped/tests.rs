//! Unit tests of node management at the winch: a split or a merge keeps the total mass `mu L`
//! and the momentum exactly, a split keeps every tension, and a merge sets the merged segment's
//! tension to the value its neighbours interpolate to at its midpoint.

use glam::DVec3;

use super::winch::manage_nodes;
use super::*;
use crate::TetherMaterial;

fn params() -> LumpedParams {
    LumpedParams::new(LumpedConfig {
        material: TetherMaterial::new(10e-3, 0.194e9, 0.543e9, 0.096e9).unwrap(),
        linear_density: 0.08,
        segments: 10,
        deployed_length: 10.0,
        anchor: DVec3::ZERO,
        gravity: 9.796,
        drag: DragCoefficients { normal: 1.2, tangential: 0.01, air_density: 1.225 },
        ground_friction: 0.5,
        winch: WinchDrive { max_speed: 1.0, time_constant: 0.0, min_length: 1.0, max_length: 20.0 },
        max_strain: 0.05,
        integration: IntegrationSettings {
            spectral_radius: 0.8,
            max_iterations: 40,
            tension_tolerance: 1e-6,
        },
    })
    .unwrap()
}

/// A taut, straight, moving tether whose bottom segment has unstretched length `bottom`.
fn state_with_bottom(params: &LumpedParams, bottom: f64) -> LumpedState {
    let n = 10;
    let length = bottom + (n - 1) as f64 * 1.0;
    let direction = DVec3::new(0.6, 0.0, 0.8);
    let stretch = 1.001;
    let mut positions = vec![DVec3::ZERO];
    let mut s = 0.0;
    for j in 0..n {
        s += if j == 0 { bottom } else { 1.0 };
        positions.push(direction * s * stretch);
    }
    let velocities: Vec<DVec3> =
        positions.iter().map(|p| DVec3::new(0.0, 0.3, 0.0) * p.length()).collect();
    LumpedState::from_nodes(params, length, positions, velocities).unwrap()
}

#[test]
fn split_keeps_mass_momentum_and_tension() {
    let params = params();
    let mut state = state_with_bottom(&params, 1.55);
    let (mass, momentum) = (state.total_mass(&params), state.momentum(&params));
    let tensions = state.segment_tensions().to_vec();
    state.deployed_length += 0.1;
    let momentum_before = state.momentum(&params);
    manage_nodes(&params, &mut state);
    assert_eq!(state.segment_count(), 11);
    assert!((state.bottom_length(&params) - 0.65).abs() < 1e-12);
    assert!((state.total_mass(&params) - (mass + 0.08 * 0.1)).abs() < 1e-12);
    assert!((state.momentum(&params) - momentum_before).length() < 1e-12);
    assert!((momentum_before - momentum).length() > 1e-3, "the set-up must move mass");
    // Both halves of the old bottom segment keep its strain and so its tension.
    assert!((state.segment_tensions()[0] - state.segment_tensions()[1]).abs() < 1e-9);
    for (a, b) in state.segment_tensions()[1..].iter().zip(&tensions) {
        assert!((a - b).abs() < 1e-9 * b.max(1.0));
    }
}

#[test]
fn merge_keeps_mass_and_momentum_and_interpolates_the_tension() {
    let params = params();
    let mut state = state_with_bottom(&params, 0.45);
    let mut tensions = state.segment_tensions().to_vec();
    // Distinct neighbouring tensions, to see the interpolation.
    state.tension[1] += 2.0;
    tensions[1] += 2.0;
    state.deployed_length -= 0.1;
    let (mass, momentum) = (state.total_mass(&params), state.momentum(&params));
    manage_nodes(&params, &mut state);
    assert_eq!(state.segment_count(), 9);
    assert!((state.bottom_length(&params) - 1.35).abs() < 1e-12);
    assert!((state.total_mass(&params) - mass).abs() < 1e-12);
    assert!((state.momentum(&params) - momentum).length() < 1e-12);
    let expected = tensions[0] + 1.0 / 1.35 * (tensions[1] - tensions[0]);
    assert!((state.segment_tensions()[0] - expected).abs() < 1e-9);
}

#[test]
fn winch_drive_follows_the_lag_and_the_limits() {
    let drive =
        WinchDrive { max_speed: 1.0, time_constant: 0.2, min_length: 5.0, max_length: 12.0 };
    // From rest, a command above the limit: the speed rises to the limit through the lag.
    let (length, speed) = winch::drive(&drive, 10.0, 0.0, 3.0, 0.1);
    let decay = (-0.5f64).exp();
    assert!((speed - (1.0 - decay)).abs() < 1e-15);
    assert!((length - (10.0 - (0.1 - 0.2 * (1.0 - decay)))).abs() < 1e-15);
    // The drum stops the winch at its limits.
    assert_eq!(winch::drive(&drive, 5.001, 1.0, 1.0, 0.1), (5.0, 0.0));
    assert_eq!(winch::drive(&drive, 11.999, -1.0, -1.0, 0.1), (12.0, 0.0));
}

/// A tether paid out (or reeled in) as fast as it moves: every node, and the material at the
/// winch, moves at the reel speed along the tether. The node management must keep that flow:
/// a split's new node and a merge's node 2 move with their neighbours (the analytic field is
/// uniform, so any interpolation of it is exact; 1e-12 m/s is rounding), and the momentum with
/// the anchor's share moving at the material velocity is conserved to rounding.
#[test]
fn node_management_keeps_a_uniform_pay_out_flow() {
    let params = params();
    let direction = DVec3::new(0.6, 0.0, 0.8);
    for (bottom, change, reel_in_speed, segments_after) in
        [(1.55, 0.1, -1.3, 11), (0.45, -0.1, 1.3, 9)]
    {
        let mut state = state_with_bottom(&params, bottom);
        let flow = direction * -reel_in_speed;
        for v in &mut state.velocities[1..] {
            *v = flow;
        }
        state.deployed_length += change;
        state.reel_in_speed = reel_in_speed;
        let material_momentum =
            |s: &LumpedState| s.momentum(&params) + s.node_mass(&params, 0) * flow;
        let before = material_momentum(&state);
        manage_nodes(&params, &mut state);
        assert_eq!(state.segment_count(), segments_after);
        for (i, v) in state.velocities.iter().enumerate().skip(1) {
            assert!((*v - flow).length() < 1e-12, "node {i} moves at {v} instead of {flow}");
        }
        assert!((material_momentum(&state) - before).length() < 1e-12);
    }
}
