//! The winch at the anchor: reel speed with lag and limits, and the nodes it adds and removes.
//!
//! The winch changes only the bottom segment's unstretched length. When that leaves
//! `[0.4 l0, 1.6 l0]` the bottom segment is split (a node appears at the winch) or merged with
//! the one above (the node above the bottom segment disappears). The margins leave 0.2 l0 of
//! hysteresis, so a winch that reverses does not add and remove the same node over and over.
//!
//! The anchor node is held at the winch, but the tether's material there is not at rest: it
//! leaves the drum (or goes onto it) at the reel speed, along the bottom segment. A node made or
//! removed at the winch takes that material velocity into account: a split interpolates the new
//! node's velocity between it and node 1's, so a tether paid out as fast as the vehicle climbs
//! (every node moving at the reel speed) gets a new node moving with its neighbours rather than
//! one left behind at a fraction of their speed, which the next step would jerk to speed (a
//! 10-20 N snap that slackened the bottom segment at every split).

use glam::DVec3;

use super::state::Contact;
use super::{LumpedParams, LumpedState, WinchDrive};

/// The bottom segment is split when longer than this many nominal lengths.
pub(crate) const SPLIT_ABOVE: f64 = 1.6;
/// The bottom segment is merged with the next when shorter than this many nominal lengths.
pub(crate) const MERGE_BELOW: f64 = 0.4;

/// The deployed length and reel-in speed after `dt` under a held reel-in command: the reel
/// speed follows `clamp(command, -max_speed, max_speed)` through a first-order lag (solved
/// exactly over the step), and the length stops at the drum's limits.
pub(crate) fn drive(
    drive: &WinchDrive,
    length: f64,
    reel_in_speed: f64,
    command: f64,
    dt: f64,
) -> (f64, f64) {
    let target = command.clamp(-drive.max_speed, drive.max_speed);
    let (speed, reeled_in) = if drive.time_constant > 0.0 {
        let decay = (-dt / drive.time_constant).exp();
        let speed = target + (reel_in_speed - target) * decay;
        let reeled = target * dt + (reel_in_speed - target) * drive.time_constant * (1.0 - decay);
        (speed, reeled)
    } else {
        (target, target * dt)
    };
    let new_length = length - reeled_in;
    if new_length < drive.min_length {
        (drive.min_length, 0.0)
    } else if new_length > drive.max_length {
        (drive.max_length, 0.0)
    } else {
        (new_length, speed)
    }
}

/// Adds or removes nodes at the winch until the bottom segment is within its bounds.
/// Total mass stays `mu L`; momentum and every tension are unchanged by a split; a merge keeps
/// momentum and sets the merged segment's tension from its neighbours' (see the module docs).
pub(crate) fn manage_nodes(params: &LumpedParams, state: &mut LumpedState) {
    let l0 = params.segment_length();
    loop {
        let bottom = state.bottom_length(params);
        if bottom > SPLIT_ABOVE * l0 && state.segment_count() < super::MAX_SEGMENTS {
            split_bottom(params, state);
        } else if bottom < MERGE_BELOW * l0 && state.segment_count() > 1 {
            merge_bottom(params, state);
        } else {
            break;
        }
    }
}

/// The velocity of the tether's material at the winch: the winch's own velocity plus the
/// reel-out speed along the bottom segment (zero when the winch is at rest and fixed).
fn material_velocity_at_winch(state: &LumpedState) -> DVec3 {
    let bottom = state.positions[1] - state.positions[0];
    let reeled = bottom.normalize_or_zero() * -state.reel_in_speed;
    // A fixed winch's zero velocity is left out, so that its results keep their bits.
    if state.velocities[0] == DVec3::ZERO { reeled } else { state.velocities[0] + reeled }
}

/// Splits the bottom segment (length `l1`) into a new bottom segment `l1 - l0` and a nominal
/// one above it, with a new node on the straight line at the matching fraction. Velocity is
/// interpolated linearly from the material velocity at the winch to node 1's, acceleration from
/// zero at the anchor; the new node takes mass from the anchor's share and from node 1's, so the
/// momentum, with the anchor's share moving at the material velocity, is conserved exactly.
/// Both parts keep the strain and inner strain, hence the tension, of the segment they came from.
fn split_bottom(params: &LumpedParams, state: &mut LumpedState) {
    let l0 = params.segment_length();
    let bottom = state.bottom_length(params);
    let fraction = (bottom - l0) / bottom;
    let anchor = state.positions[0];
    let position = anchor + (state.positions[1] - anchor) * fraction;
    let material = material_velocity_at_winch(state);
    let velocity = material + (state.velocities[1] - material) * fraction;
    let acceleration = state.accelerations[1] * fraction;
    let earlier_acceleration = state.earlier_accelerations[1] * fraction;
    let contact = if position.z <= 0.0 { Contact::Ground } else { Contact::Free };
    state.positions.insert(1, position);
    state.velocities.insert(1, velocity);
    state.accelerations.insert(1, acceleration);
    state.earlier_accelerations.insert(1, earlier_acceleration);
    state.contact.insert(1, contact);
    state.normal_force.insert(1, state.normal_force[1] * fraction);
    state.inner_strain.insert(0, state.inner_strain[0]);
    state.tension.insert(0, state.tension[0]);
}

/// Merges the bottom segment (length `l1`) with the one above (`l0`), removing node 1. Node 2
/// takes node 1's momentum less that of the half segment the anchor's share gains, which moves
/// at the material velocity at the winch: so the total, with the anchor's share moving at that
/// velocity, is conserved, and a velocity field linear along the segment (uniform at the reel
/// speed in a steady reel-in) leaves node 2's velocity unchanged. The merged segment gets the tension that
/// the two segments' tensions interpolate to at its midpoint, `T1 + l0/(l1 + l0) (T2 - T1)`,
/// by setting its inner strain: so the winch's tension, extrapolated to the anchor, does not jump.
/// If the kink at node 1 was sharp, the inner element then relaxes over its time constant.
fn merge_bottom(params: &LumpedParams, state: &mut LumpedState) {
    let l0 = params.segment_length();
    let bottom = state.bottom_length(params);
    let mu = params.config().linear_density;
    let merged_length = bottom + l0;
    let mass_1 = state.node_mass(params, 1);
    let mass_2 = state.node_mass(params, 2);
    // Node 2's mass after the merge: half the merged segment plus half the one above it.
    let above_2 = if state.segment_count() > 2 { l0 } else { 0.0 };
    let mass_2_after = 0.5 * mu * (merged_length + above_2);
    let (ea1, ea2, _) = params.rigidities();
    let (t1, t2) = (state.tension[0], state.tension[1]);
    let target = t1 + l0 / merged_length * (t2 - t1);
    let chord = (state.positions[2] - state.positions[0]).length();
    let strain = chord / merged_length - 1.0;
    let inner = if target > 0.0 && strain - target / ea2 > -1.0 {
        strain - target / ea2
    } else {
        (bottom * state.inner_strain[0] + l0 * state.inner_strain[1]) / merged_length
    };
    let tension = (ea2 * (strain - inner)).max(0.0);
    debug_assert!(ea1 > 0.0);
    // When node 2 is the attachment point its motion is prescribed: node 1's momentum then
    // passes to the vehicle and the given velocity stays.
    if state.segment_count() > 2 {
        let material = material_velocity_at_winch(state);
        state.velocities[2] = (mass_2 * state.velocities[2] + mass_1 * state.velocities[1]
            - 0.5 * mu * l0 * material)
            / mass_2_after;
        for accelerations in [&mut state.accelerations, &mut state.earlier_accelerations] {
            accelerations[2] =
                (mass_2 * accelerations[2] + mass_1 * accelerations[1]) / mass_2_after;
        }
    }
    state.positions.remove(1);
    state.velocities.remove(1);
    state.accelerations.remove(1);
    state.earlier_accelerations.remove(1);
    state.contact.remove(1);
    state.normal_force.remove(1);
    state.inner_strain.remove(0);
    state.tension.remove(0);
    state.inner_strain[0] = inner;
    state.tension[0] = tension;
}
