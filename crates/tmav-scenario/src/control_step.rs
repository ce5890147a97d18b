//! One control step: the measurements in, the commands and the controllers' next states out.
//!
//! The controllers' memories (the force-vector law's integral and shaped reference, the
//! feedforward winch law's integral, previous command and filtered tension, a dynamic winch's
//! reel speed) are discrete-time states:
//! under the zero-order hold (D14) they advance once per step, from the state at its start,
//! and stay fixed over it. They are kept in [`SampledState`], outside the RK4 state, so the
//! integrator never sees a quantity that only changes at step instants; the load cell's delay
//! line and noise generator are likewise per-step states ([`crate::LoadCell`]).

use glam::DVec3;
use tmav_control::{
    AttitudeFeedback, FeedforwardTensionState, ForceVectorFeedback, PositionFeedback,
    ShapedReference, WinchFeedback,
};

use crate::closed_loop::{ClosedLoopState, Commands, TetherReading};
use crate::scenario::{AttitudeMode, Scenario, TetherForceSource, WinchLaw};

/// The controllers' and the winch's states that change once per control step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampledState {
    /// Integral of the position error, m s (the force-vector law's integral term).
    pub position_integral: DVec3,
    /// The feedforward winch law's memory.
    pub winch_law: FeedforwardTensionState,
    /// The winch's actual reel-in speed over the last step, m/s (at rest at t = 0).
    pub winch_speed: f64,
    /// The force-vector law's shaped reference (`None` before the first step: it then starts
    /// at rest at the vehicle's position).
    pub shaped_reference: Option<ShapedReference>,
}

impl SampledState {
    /// The state at t = 0: integrals empty, winch at rest.
    pub const INITIAL: Self = Self {
        position_integral: DVec3::ZERO,
        winch_law: FeedforwardTensionState {
            tension_error_integral: 0.0,
            previous_reel_out_speed: 0.0,
            previous_distance_rate: None,
            filtered_tension: None,
        },
        winch_speed: 0.0,
        shaped_reference: None,
    };
}

/// The commands at time `t` and state `state` towards the desired position `reference`, for
/// the tether reading `tether` (true, at this state), the tension the controllers measure
/// `measured_tension` (N), and the controllers' states `sampled`; returns them with the
/// states after the step.
#[must_use]
#[inline]
pub fn control_step(
    scenario: &Scenario,
    t: f64,
    state: &ClosedLoopState,
    reference: DVec3,
    tether: Option<TetherReading>,
    measured_tension: f64,
    sampled: &SampledState,
) -> (Commands, SampledState) {
    let body = &state.body;
    let dt = scenario.dt;
    let mut next = *sampled;
    // The reference the laws track: the waypoint, or the force-vector law's shaped reference
    // at this step (advanced for the next).
    let shaper = scenario.force_vector.as_ref().and_then(|law| law.reference_shaper);
    let (law_reference, reference_velocity) = match shaper {
        None => (reference, DVec3::ZERO),
        Some(shaper) => {
            let shaped =
                sampled.shaped_reference.unwrap_or_else(|| ShapedReference::at_rest(body.position));
            next.shaped_reference = Some(shaper.step(&shaped, reference, dt));
            (shaped.position, shaped.velocity)
        }
    };
    let (thrust, normal) = match &scenario.force_vector {
        None => {
            let feedback = PositionFeedback {
                position: body.position,
                velocity: body.velocity,
                normal_z: (body.attitude * scenario.body.thrust_axis_body()).z,
                tether_tension: measured_tension,
            };
            let command = scenario.position_controller.command(&feedback, reference);
            (command.thrust, command.normal)
        }
        Some(law) => {
            // The direction the tether pulls at the vehicle (along the chord for the massless
            // tether; along the top segment of a sagging lumped tether), the magnitude from the
            // load cell.
            let toward_anchor = tether.map_or(DVec3::ZERO, |reading| {
                reading.force.try_normalize().unwrap_or(reading.span.toward_anchor)
            });
            let setpoint = scenario.tether.map_or(0.0, |setup| setup.tension_controller.setpoint());
            let compensated = match (law.tether_force, &tether) {
                (TetherForceSource::None, _) | (_, None) => 0.0,
                (TetherForceSource::Measured, Some(_)) => measured_tension,
                (
                    TetherForceSource::Setpoint { engage_tension, weight_per_length },
                    Some(reading),
                ) => {
                    // The hanging part weighs on the vehicle whatever the winch end reads (a
                    // tether lying on the ground there reads nothing).
                    let rise =
                        scenario.tether.map_or(0.0, |setup| reading.attachment.z - setup.anchor.z);
                    setpoint * (measured_tension / engage_tension).clamp(0.0, 1.0)
                        + weight_per_length * rise.max(0.0)
                }
            };
            // The radial direction; on the anchor itself, the way the vehicle is sent.
            let away_from_anchor = tether.map_or(DVec3::ZERO, |reading| {
                (-reading.span.toward_anchor)
                    .try_normalize()
                    .unwrap_or_else(|| (reference - body.position).normalize_or_zero())
            });
            let feedback = ForceVectorFeedback {
                position: body.position,
                velocity: body.velocity,
                tether_force: toward_anchor * compensated,
                away_from_anchor,
                reference_velocity,
            };
            let integral = sampled.position_integral;
            let command = law.controller.command(&feedback, law_reference, integral);
            next.position_integral =
                law.controller.integral_after(integral, &feedback, law_reference, &command, dt);
            (command.thrust, command.normal)
        }
    };
    let attitude = tmav_attitude::attitude_from_normal(normal) * scenario.thrust_axis_to_z;
    let torque_body = match scenario.attitude {
        AttitudeMode::Ideal => DVec3::ZERO,
        AttitudeMode::InnerLoop(controller) => controller.torque(
            &AttitudeFeedback { attitude: body.attitude, rate_body: body.rate_body },
            attitude,
        ),
    };
    let (reel_in_speed, winch_speed) = match (&scenario.tether, &tether) {
        (Some(setup), Some(reading)) => {
            let reel_in_speed = match setup.winch_law {
                WinchLaw::Proportional => setup.tension_controller.reel_in_speed(measured_tension),
                WinchLaw::Feedforward(law) => {
                    let feedback = WinchFeedback {
                        tension: measured_tension,
                        distance: reading.span.distance,
                        rise: reading.attachment.z - setup.anchor.z,
                        distance_rate: reading.span.distance_rate,
                        deployed_length: state.tether.length,
                        reference_distance: (law_reference - setup.anchor).length(),
                    };
                    let command = law.command(&feedback, &sampled.winch_law, dt);
                    next.winch_law = law.state_after(&sampled.winch_law, &feedback, &command, dt);
                    command.reel_in_speed
                }
            };
            let winch_speed =
                setup.winch.reel_in_speed_after(sampled.winch_speed, reel_in_speed, dt);
            next.winch_speed = winch_speed;
            (reel_in_speed, winch_speed)
        }
        _ => (0.0, 0.0),
    };
    let commands = Commands {
        time: t,
        reference,
        thrust,
        normal,
        attitude,
        torque_body,
        reel_in_speed,
        winch_speed,
        measured_tension,
        tether,
    };
    (commands, next)
}
