//! What the crate promises a user at the type level: a scenario can be sent to and shared
//! between threads (a sweep runs many at once), cloned and printed; every error is a
//! `std::error::Error`, and all of a file's refusals together are one ([`ScenarioErrors`]), so
//! `?` carries them; the simulation and the controller interface it re-exports are tmav-sim's
//! and tmav-control's own (their traits are checked in tmav-sim's tests). No tolerance is
//! involved.

use tmav_scenario::tmav_control::{Command, Controller, Observation, Target};
use tmav_scenario::{
    NoProgram, ProgramMismatch, Recording, Scenario, ScenarioError, ScenarioErrors, ScenarioSpec,
    Simulation, parse_spec,
};

/// The scenario layer's own types; the results, plant and simulation it re-exports from
/// tmav-sim are checked there (tmav-sim's `api.rs`), and are the same types.
#[test]
fn main_types_have_the_promised_auto_traits() {
    fn send_sync_clone_debug<T: Send + Sync + Clone + std::fmt::Debug>() {}
    fn error<E: std::error::Error + Send + Sync + 'static>() {}
    send_sync_clone_debug::<ScenarioSpec>();
    send_sync_clone_debug::<Scenario>();
    error::<ScenarioError>();
    error::<ScenarioErrors>();
    // The re-exports are tmav-sim's own: a tmav-sim simulation is the one a scenario builds.
    let _: fn(&Scenario) -> Result<Simulation<NoProgram>, ProgramMismatch> =
        |s| s.simulation(Recording::SummaryOnly);
    // A program of the user's, written against the interface the crate re-exports.
    struct Idle;
    impl Controller for Idle {
        fn command(&mut self, _: &Observation, _: &Target) -> Command {
            Command::NONE
        }
        fn reset(&mut self) {}
    }
    let _ = |s: &Scenario| s.simulation_with(Idle, Recording::SummaryOnly);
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
