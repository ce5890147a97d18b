//! What the crate promises a user at the type level: a scenario and a run's results can be
//! sent to and shared between threads (a sweep runs many at once), cloned and printed; a
//! plant and a simulation can be sent to a thread (they are not `Sync`: each keeps per-step
//! caches, so each thread owns its own); every error is a `std::error::Error`, and all of a
//! file's refusals together are one ([`ScenarioErrors`]), so `?` carries them. The controller
//! interface is reachable through the crate. No tolerance is involved.

use tmav_scenario::tmav_control::{Command, Controller, Observation, Target};
use tmav_scenario::{
    NoProgram, Plant, ProgramMismatch, RunError, RunOutput, Scenario, ScenarioError,
    ScenarioErrors, ScenarioSpec, Simulation, Summary, parse_spec,
};

fn send_sync_clone_debug<T: Send + Sync + Clone + std::fmt::Debug>() {}
fn send<T: Send>() {}
fn error<E: std::error::Error + Send + Sync + 'static>() {}

/// A program of the user's, through the re-exported interface.
struct Idle;
impl Controller for Idle {
    fn command(&mut self, _: &Observation, _: &Target) -> Command {
        Command::NONE
    }
    fn reset(&mut self) {}
}

#[test]
fn main_types_have_the_promised_auto_traits() {
    send_sync_clone_debug::<ScenarioSpec>();
    send_sync_clone_debug::<Scenario>();
    send_sync_clone_debug::<RunOutput>();
    send_sync_clone_debug::<Summary>();
    send::<Plant>();
    send::<Simulation<NoProgram>>();
    send::<Simulation<Idle>>();
    error::<ScenarioError>();
    error::<ScenarioErrors>();
    error::<RunError>();
    error::<ProgramMismatch>();
}

/// Two broken rules give two refusals, and `ScenarioErrors` prints one `path: rule` line for
/// each, in the order found, through `Box<dyn Error>`.
#[test]
fn all_refusals_are_one_error_with_a_line_each() {
    let mut spec = parse_spec(include_str!("../../../../fixtures/paper-free.json")).unwrap();
    spec.vehicle.mass = -1.0;
    spec.simulation.duration = -1.0;
    let errors = Scenario::from_spec(spec).expect_err("a negative mass is refused");
    assert_eq!(errors.len(), 2, "{errors:#?}");
    let expected = format!("{}\n{}", errors[0], errors[1]);
    let boxed: Box<dyn std::error::Error> = Box::new(ScenarioErrors::from(errors));
    assert_eq!(boxed.to_string(), expected);
    assert!(expected.contains("vehicle.mass: ") && expected.contains("simulation.duration: "));
}
