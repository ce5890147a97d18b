//! The plant stepped by hand, from a configuration built without a scenario file: a free vehicle
//! under ideal attitude against the closed forms of constant thrust, the thrust range applied,
//! and bad commands refused naming the command and the rule.

use tmav_sim::glam::{DQuat, DVec3};
use tmav_sim::tmav_base::BaseMotion;
use tmav_sim::tmav_control::{Command, FlightCommand};
use tmav_sim::tmav_integrate::Method;
use tmav_sim::tmav_multirotor::{RigidBodyParams, RigidBodyState};
use tmav_sim::{AttitudeModel, ControlTiming, Plant, PlantConfig, RunError, ThrustRange};

const MASS: f64 = 2.132;
const GRAVITY: f64 = 9.796;
const DT: f64 = 0.002;
const START: DVec3 = DVec3::new(1.0, -2.0, 8.0);

/// The paper's vehicle (mass, fmin, fmax), free in still air, no ground, no tether.
fn free_vehicle() -> Plant {
    let body = RigidBodyParams::new(MASS, DVec3::new(0.03, 0.03, 0.05)).expect("valid");
    Plant::new(PlantConfig {
        dt: DT,
        method: Method::Rk4,
        control_timing: ControlTiming::ZeroOrderHold,
        gravity: GRAVITY,
        ground: None,
        body,
        thrust_range: ThrustRange { min: 2.0, max: 40.0 },
        rotors: None,
        attitude: AttitudeModel::Ideal,
        fixed: false,
        initial_body: RigidBodyState::at_rest(START),
        tether: None,
        lumped: None,
        disturbance: None,
        air: None,
        power: None,
        base: BaseMotion::Fixed,
    })
}

fn thrust_normal(thrust: f64, normal: DVec3) -> Command {
    Command::flight(FlightCommand::ThrustNormal { thrust, normal })
}

/// Constant thrust along a fixed normal is constant acceleration `T n / m - g`, whose path RK4
/// integrates exactly (a quadratic in time): after 500 steps the position is the closed form
/// `p0 + a t^2 / 2` to 1e-12 m (rounding over 500 steps of metre-sized sums), and the velocity
/// `a t` to 1e-12 m/s. A wrong mass, gravity or normal would be off by centimetres.
#[test]
fn constant_thrust_follows_the_closed_form() {
    let normal = DVec3::new(0.3, -0.2, 1.0).normalize();
    let thrust = 25.0;
    let acceleration = normal * thrust / MASS - DVec3::Z * GRAVITY;
    let mut plant = free_vehicle();
    for _ in 0..500 {
        plant.step(&thrust_normal(thrust, normal)).expect("a valid command");
    }
    let t = plant.time();
    assert!((t - 1.0).abs() < 1e-12, "t = {t}");
    let vehicle = plant.observation().vehicle;
    let position_error = (vehicle.position - (START + 0.5 * acceleration * t * t)).length();
    let velocity_error = (vehicle.velocity - acceleration * t).length();
    assert!(position_error < 1e-12, "position off by {position_error} m");
    assert!(velocity_error < 1e-12, "velocity off by {velocity_error} m/s");
    // Ideal attitude: the vehicle's thrust axis is the commanded normal.
    let axis = vehicle.attitude * DVec3::Z;
    assert!((axis - normal).length() < 1e-12, "thrust axis {axis}");
}

/// A thrust above `fmax` (or below `fmin`) is applied at the range's end, and the flight is the
/// one that end gives: the same bits as commanding it directly.
#[test]
fn thrust_beyond_the_range_is_applied_at_its_end() {
    for (asked, applied) in [(100.0, 40.0), (0.0, 2.0)] {
        let mut clamped = free_vehicle();
        let mut direct = free_vehicle();
        for _ in 0..50 {
            let used = clamped.step(&thrust_normal(asked, DVec3::Z)).expect("valid");
            assert_eq!(used.thrust, applied);
            direct.step(&thrust_normal(applied, DVec3::Z)).expect("valid");
        }
        assert_eq!(clamped.observation().vehicle, direct.observation().vehicle);
    }
}

/// Commands the plant cannot apply stop the step with the command's name and the rule, and the
/// state is left as it was.
#[test]
fn bad_commands_are_refused_naming_the_command_and_the_rule() {
    let cases = [
        (thrust_normal(f64::NAN, DVec3::Z), "thrust", "must be a finite number"),
        (thrust_normal(20.0, DVec3::new(0.0, f64::INFINITY, 1.0)), "normal.y", "= inf at"),
        (
            thrust_normal(20.0, DVec3::new(0.0, 0.0, 2.0)),
            "normal",
            "must be a unit vector, got length 2",
        ),
        (
            Command::flight(FlightCommand::ThrustTorque { thrust: 20.0, torque_body: DVec3::X }),
            "flight",
            "with ideal attitude the plant takes a rotor normal or an attitude",
        ),
        (Command::NONE, "flight", "the plant needs a flight command every step"),
    ];
    for (command, name, rule) in cases {
        let mut plant = free_vehicle();
        plant.step(&thrust_normal(MASS * GRAVITY, DVec3::Z)).expect("valid");
        let before = *plant.state();
        let error = plant.step(&command).expect_err("refused");
        let RunError::Command { name: refused, time, .. } = &error else {
            panic!("{error}");
        };
        assert_eq!(*refused, name, "{error}");
        assert!((*time - DT).abs() < 1e-15, "{error}");
        assert!(error.to_string().contains(rule), "{error}");
        assert_eq!(*plant.state(), before, "a refused command moved the state");
        assert_eq!(plant.steps_done(), 1);
    }
}

/// An attitude command under ideal attitude is imposed as given: the thrust acts along the
/// attitude's body z axis.
#[test]
fn a_commanded_attitude_sets_the_thrust_direction() {
    let attitude = DQuat::from_rotation_x(0.2) * DQuat::from_rotation_y(-0.1);
    let thrust = 30.0;
    let mut plant = free_vehicle();
    plant
        .step(&Command::flight(FlightCommand::ThrustAttitude { thrust, attitude }))
        .expect("valid");
    let acceleration = attitude * DVec3::Z * thrust / MASS - DVec3::Z * GRAVITY;
    let velocity = plant.observation().vehicle.velocity;
    assert!((velocity - acceleration * DT).length() < 1e-14, "velocity {velocity}");
}
