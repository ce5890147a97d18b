//! The controller interface: a user's own controller flies the plant, the built-in laws
//! through the same interface, and bad commands stop the run saying when and which.
//!
//! The reproductions compare a law written from scratch against the built-in law on the same
//! plant; the issue asks 1e-9 m. The two laws do the same arithmetic in the same order, so
//! the trajectories agree to the last bit; 1e-9 m leaves room for a user who groups a sum
//! differently, and is far below anything that could hide a different law (the laws' own
//! differences grow to metres within seconds).

#[path = "../../examples/controllers/paper_free_law.rs"]
mod paper_free_law;

use tmav_control::glam::{DQuat, DVec3};
use tmav_control::{
    AttitudeController, AttitudeFeedback, Command, Controller, FlightCommand, Observation, Target,
};
use tmav_scenario::spec::{
    AttitudeControlSpec, PositionControlSpec, ScenarioSpec, TensionControlSpec, TetherSpec,
};
use tmav_scenario::{Recording, RunError, RunOutput, Scenario, run};

use crate::{fixture_spec, validated};

const TOLERANCE: f64 = 1e-9;

/// `name`'s plant with its position control (and, with `winch`, its tension control) left
/// to a program.
fn external(name: &str, winch: bool) -> Scenario {
    let mut spec = fixture_spec(name);
    spec.position_control = PositionControlSpec::External;
    if winch {
        tension_control(&mut spec, TensionControlSpec::External);
    }
    validated(spec)
}

fn tension_control(spec: &mut ScenarioSpec, law: TensionControlSpec) {
    match &mut spec.tether {
        TetherSpec::Viscoelastic(tether) => tether.tension_control = law,
        TetherSpec::LumpedMass(tether) => tether.tension_control = law,
        TetherSpec::None => panic!("a tethered fixture"),
    }
}

fn fly<P: Controller>(scenario: &Scenario, program: P) -> Result<RunOutput, RunError> {
    let mut simulation =
        scenario.simulation_with(program, Recording::Samples).unwrap_or_else(|e| panic!("{e}"));
    while !simulation.is_done() {
        simulation.step()?;
    }
    Ok(simulation.finish())
}

fn largest_gap(a: &RunOutput, b: &RunOutput) -> f64 {
    assert_eq!(a.samples.len(), b.samples.len());
    a.samples
        .iter()
        .zip(&b.samples)
        .map(|(a, b)| (a.position - b.position).length())
        .fold(0.0, f64::max)
}

fn built_in(name: &str) -> RunOutput {
    run(&validated(fixture_spec(name))).unwrap_or_else(|e| panic!("{name}: {e}"))
}

#[test]
fn a_law_written_from_scratch_reproduces_the_paper_free_flight() {
    let ours =
        fly(&external("paper-free", false), paper_free_law::paper_free_law()).expect("flies");
    let theirs = built_in("paper-free");
    let gap = largest_gap(&ours, &theirs);
    assert!(gap <= TOLERANCE, "{gap} m");
    assert!((ours.summary.rms_error - theirs.summary.rms_error).abs() <= TOLERANCE);
}

/// Eq. 26 and eq. 25 written by a user, who drives the winch too.
struct TetheredLaw(paper_free_law::PaperFreeLaw);

impl Controller for TetheredLaw {
    fn command(&mut self, observation: &Observation, target: &Target) -> Command {
        let tension = observation.tether.map_or(0.0, |tether| tether.tension);
        let (thrust, normal) = self.0.steer(observation, target, tension);
        Command::flight(FlightCommand::ThrustNormal { thrust, normal })
            .with_reel_in_speed(0.01 * (5.0 - tension))
    }

    fn reset(&mut self) {}
}

#[test]
fn a_user_controller_that_drives_the_winch_reproduces_the_paper_tethered_flight() {
    let ours =
        fly(&external("paper-tethered", true), TetheredLaw(paper_free_law::paper_free_law()))
            .expect("flies");
    let theirs = built_in("paper-tethered");
    assert!(largest_gap(&ours, &theirs) <= TOLERANCE);
    for (a, b) in ours.samples.iter().zip(&theirs.samples) {
        assert!((a.tether_length - b.tether_length).abs() <= TOLERANCE, "t = {}", a.time);
        assert!((a.tension - b.tension).abs() <= 1e-6, "t = {}", a.time);
    }
}

/// A program that pays the tether out at 1e300 m/s (an ideal winch follows any finite command)
/// is stopped at the next step's check, at `tether.length`, instead of flying on with a
/// tether of 1e297 m.
#[test]
fn a_winch_paid_out_without_bound_stops_the_run() {
    struct PaysOut(TetheredLaw);
    impl Controller for PaysOut {
        fn command(&mut self, observation: &Observation, target: &Target) -> Command {
            let command = self.0.command(observation, target);
            if observation.time >= 1.0 { command.with_reel_in_speed(-1e300) } else { command }
        }
        fn reset(&mut self) {}
    }
    let program = PaysOut(TetheredLaw(paper_free_law::paper_free_law()));
    let error = fly(&external("paper-tethered", true), program).expect_err("stops");
    let RunError::Diverged { time, state, .. } = &error else { panic!("{error}") };
    assert_eq!(*state, "tether.length");
    assert!((*time - 1.002).abs() < 1e-9, "t = {time}");
    assert!(error.to_string().contains("longer than 1e6 m: the winch paid out without bound"));
    assert!(error.to_string().contains("= 2e297"), "{error}");
}

/// A program's position law under the built-in inner loop: the stack hands the program's
/// normal to the attitude loop, as it does the paper law's.
#[test]
fn a_program_flies_under_the_built_in_attitude_loop() {
    let ours = fly(&external("paper-free-inner-loop", false), paper_free_law::paper_free_law())
        .expect("flies");
    let theirs = built_in("paper-free-inner-loop");
    assert!(largest_gap(&ours, &theirs) <= TOLERANCE);
}

/// Level (b): the program closes its own attitude loop and commands a body torque. It uses
/// tmav-control's attitude law as a library here, so the flight must equal the built-in one.
struct TorqueLevel {
    position: paper_free_law::PaperFreeLaw,
    attitude: AttitudeController,
}

impl Controller for TorqueLevel {
    fn command(&mut self, observation: &Observation, target: &Target) -> Command {
        let (thrust, normal) = self.position.steer(observation, target, 0.0);
        let desired = tmav_attitude::attitude_from_normal(normal);
        let vehicle = &observation.vehicle;
        let feedback =
            AttitudeFeedback { attitude: vehicle.attitude, rate_body: vehicle.rate_body };
        let torque_body = self.attitude.torque(&feedback, desired);
        Command::flight(FlightCommand::ThrustTorque { thrust, torque_body })
    }

    fn reset(&mut self) {}
}

#[test]
fn a_torque_level_program_reproduces_the_inner_loop_flight() {
    let mut spec = fixture_spec("paper-free-inner-loop");
    let AttitudeControlSpec::InnerLoop(inner) = spec.attitude_control.clone() else {
        panic!("the fixture has an inner loop");
    };
    spec.position_control = PositionControlSpec::External;
    spec.attitude_control = AttitudeControlSpec::External;
    let scenario = validated(spec.clone());
    let attitude = AttitudeController::new(
        DVec3::from_array(spec.vehicle.inertia),
        inner.natural_frequency,
        inner.damping_ratio,
    )
    .expect("valid gains");
    let ours = fly(&scenario, TorqueLevel { position: paper_free_law::paper_free_law(), attitude })
        .expect("flies");
    let theirs = built_in("paper-free-inner-loop");
    assert!(largest_gap(&ours, &theirs) <= TOLERANCE);
    // The program's commands are recorded beside what the plant applied.
    let names = ours.extra_columns.names();
    assert_eq!(names, ["thrust_cmd", "torque_cmd_x", "torque_cmd_y", "torque_cmd_z"]);
}

/// Stepping from outside gives exactly `run`'s records, and a reset run gives them again.
#[test]
fn stepping_equals_running_and_reset_repeats_the_run() {
    let scenario = validated(fixture_spec("tethered-aware-noisy"));
    let expected = run(&scenario).expect("runs");
    let mut simulation = scenario.simulation(Recording::Samples).expect("built in");
    for _ in 0..1000 {
        simulation.step().expect("steps");
    }
    simulation.reset();
    while !simulation.is_done() {
        simulation.step().expect("steps");
    }
    let stepped = simulation.finish();
    assert_eq!(stepped.samples, expected.samples);
    assert_eq!(stepped.summary.rms_error, expected.summary.rms_error);
}

/// Asks for 1000 N and a 50 m/s reel-in: the plant applies its limits and records both.
struct Greedy;

impl Controller for Greedy {
    fn command(&mut self, _observation: &Observation, _target: &Target) -> Command {
        Command::flight(FlightCommand::ThrustNormal { thrust: 1000.0, normal: DVec3::Z })
            .with_reel_in_speed(50.0)
    }

    fn reset(&mut self) {}
}

#[test]
fn the_plant_applies_only_what_its_actuators_can_do() {
    let mut spec = fixture_spec("tethered-aware-noisy");
    spec.simulation.duration = 0.5;
    spec.position_control = PositionControlSpec::External;
    tension_control(&mut spec, TensionControlSpec::External);
    let scenario = validated(spec);
    let output = fly(&scenario, Greedy).expect("flies");
    let max_speed = match &scenario.spec.tether {
        TetherSpec::Viscoelastic(tether) => match tether.winch {
            tmav_scenario::spec::WinchSpec::Dynamic(ref winch) => winch.max_speed,
            ref other => panic!("the fixture's winch is dynamic, got {other:?}"),
        },
        other => panic!("viscoelastic, got {other:?}"),
    };
    let thrust_cmd: Vec<f64> =
        output.extra_columns.column("thrust_cmd").expect("recorded").collect();
    for (sample, asked) in output.samples.iter().zip(thrust_cmd) {
        assert_eq!(sample.thrust, scenario.thrust_range().max);
        assert_eq!(asked, 1000.0);
        assert_eq!(sample.reel_in_speed, 50.0);
        assert!(sample.winch_speed.abs() <= max_speed, "{}", sample.winch_speed);
    }
}

/// Returns `command` from `at` seconds on, the paper's law before.
struct GoesWrong {
    law: paper_free_law::PaperFreeLaw,
    at: f64,
    command: Command,
}

impl Controller for GoesWrong {
    fn command(&mut self, observation: &Observation, target: &Target) -> Command {
        if observation.time >= self.at {
            self.command
        } else {
            self.law.command(observation, target)
        }
    }

    fn reset(&mut self) {}
}

fn goes_wrong(command: Command) -> RunError {
    let program = GoesWrong { law: paper_free_law::paper_free_law(), at: 3.214, command };
    fly(&external("paper-free", false), program).expect_err("a bad command stops the run")
}

fn thrust_normal(thrust: f64, normal: DVec3) -> Command {
    Command::flight(FlightCommand::ThrustNormal { thrust, normal })
}

#[test]
fn a_nan_thrust_stops_the_run_naming_the_time_and_the_command() {
    let error = goes_wrong(thrust_normal(f64::NAN, DVec3::Z));
    assert_eq!(
        error.to_string(),
        "controller returned thrust = NaN at t = 3.214 s (must be a finite number)"
    );
}

#[test]
fn bad_commands_are_refused_with_their_name() {
    let cases = [
        (thrust_normal(f64::INFINITY, DVec3::Z), "thrust = inf"),
        (thrust_normal(20.0, DVec3::new(0.0, f64::NAN, 1.0)), "normal.y = NaN"),
        (thrust_normal(20.0, DVec3::ZERO), "normal: must be a unit vector, got length 0"),
        (thrust_normal(20.0, DVec3::new(0.0, 0.0, 2.0)), "must be a unit vector, got length 2"),
        (
            Command::flight(FlightCommand::ThrustAttitude {
                thrust: 20.0,
                attitude: DQuat::from_xyzw(0.0, 0.0, 0.0, 0.5),
            }),
            "attitude: must be a unit quaternion",
        ),
        (
            Command::flight(FlightCommand::ThrustTorque { thrust: 20.0, torque_body: DVec3::ZERO }),
            "attitude_control is ideal or inner_loop",
        ),
        (Command::NONE, "position_control is external, so the program must command the flight"),
        (thrust_normal(20.0, DVec3::Z).with_reel_in_speed(1.0), "reel_in_speed"),
    ];
    for (command, words) in cases {
        let message = goes_wrong(command).to_string();
        assert!(message.contains("t = 3.214 s"), "{message}");
        assert!(message.contains(words), "{words:?} not in {message:?}");
    }
}

#[test]
fn a_panicking_controller_stops_its_run_with_the_message() {
    struct Panics;
    impl Controller for Panics {
        fn command(&mut self, observation: &Observation, _target: &Target) -> Command {
            assert!(observation.time < 1.0, "the program gave up at t = {}", observation.time);
            thrust_normal(25.0, DVec3::Z)
        }
        fn reset(&mut self) {}
    }
    let error = fly(&external("paper-free", false), Panics).expect_err("the run stops");
    let message = error.to_string();
    assert!(message.contains("panicked at t = 1.000 s"), "{message}");
    assert!(message.contains("the program gave up at t = 1"), "{message}");
}

#[test]
fn a_scenario_and_a_program_must_fit_together() {
    let external_scenario = external("paper-free", false);
    let missing = external_scenario
        .simulation(Recording::SummaryOnly)
        .map(|_| ())
        .expect_err("needs a program");
    assert!(missing.to_string().contains("leaves position_control to a program"), "{missing}");
    let built_in_scenario = validated(fixture_spec("paper-free"));
    let unused = built_in_scenario
        .simulation_with(paper_free_law::paper_free_law(), Recording::SummaryOnly)
        .map(|_| ())
        .expect_err("nothing left to the program");
    assert!(unused.to_string().contains("would never fly"), "{unused}");
    // The one-call path refuses an external scenario, saying why.
    let refused = run(&external_scenario).expect_err("needs a program").to_string();
    assert!(refused.contains("leaves position_control to a program"), "{refused}");
    assert_eq!(external_scenario.program_parts(), ["position_control"]);
}

#[test]
fn attitude_external_needs_position_external() {
    let mut spec = fixture_spec("paper-free-inner-loop");
    spec.attitude_control = AttitudeControlSpec::External;
    let errors = Scenario::from_spec(spec).expect_err("refused");
    assert!(
        errors
            .iter()
            .any(|e| e.path == "attitude_control" && e.rule.contains("position_control external")),
        "{errors:?}"
    );
}

#[test]
fn continuous_timing_refuses_a_program() {
    let mut spec = fixture_spec("height-step");
    spec.simulation.control_timing = tmav_scenario::spec::ControlTimingSpec::Continuous;
    spec.position_control = PositionControlSpec::External;
    let errors = Scenario::from_spec(spec).expect_err("refused");
    assert!(
        errors.iter().any(|e| e.path == "simulation.control_timing"
            && e.rule.contains("position_control (a program)")),
        "{errors:?}"
    );
}
