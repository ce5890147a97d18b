//! Sweeps over a scenario that leaves its flight to a program: each run gets a fresh
//! controller from the factory, and a controller that panics fails its own run only.

use serde_json::json;
use tmav_control::glam::DVec3;
use tmav_control::{Command, Controller, FlightCommand, Observation, Target};
use tmav_sweep::{ProgramFactory, execute, execute_with};

use crate::support::{MemorySink, plan, short_free, sweep_text};

/// Hover thrust straight up, scaled; panics at t >= 0.5 s when `panics` (a bug in a user's
/// controller).
struct Climb {
    thrust: f64,
    panics: bool,
}

impl Controller for Climb {
    fn command(&mut self, observation: &Observation, _target: &Target) -> Command {
        assert!(
            !(self.panics && observation.time >= 0.5),
            "controller bug at t = {}",
            observation.time
        );
        Command::flight(FlightCommand::ThrustNormal { thrust: self.thrust, normal: DVec3::Z })
    }

    fn reset(&mut self) {}
}

fn external_free() -> serde_json::Value {
    let mut base = short_free();
    base["position_control"] = json!({"kind": "external"});
    base
}

/// The mass axis decides the controller: the heaviest vehicle's controller panics.
fn factory(scenario: &tmav_scenario::Scenario) -> Box<dyn Controller> {
    let mass = scenario.spec.vehicle.mass;
    Box::new(Climb { thrust: 1.2 * mass * 9.796, panics: mass > 2.2 })
}

#[test]
fn a_panicking_controller_fails_its_run_and_the_others_go_on() {
    let axes = json!([{"kind": "list", "path": "vehicle.mass", "values": [2.0, 2.3, 2.1]}]);
    let plan = plan(&sweep_text(axes, 1), external_free());
    let mut sink = MemorySink::default();
    let program: &ProgramFactory = &factory;
    let report = execute_with(&plan, 0..3, 2, &mut sink, Some(program)).expect("the sweep runs");
    assert_eq!((report.finished, report.diverged), (2, 1), "{}", sink.text);
    let rows: Vec<&str> = sink.text.lines().collect();
    assert!(rows[0].contains(",ok,"), "{}", rows[0]);
    assert!(rows[1].contains(",diverged,"), "{}", rows[1]);
    assert!(
        rows[1].contains("the controller panicked at t = 0.500 s: controller bug at t = 0.5"),
        "{}",
        rows[1]
    );
    assert!(rows[2].contains(",ok,"), "{}", rows[2]);
}

#[test]
fn a_program_sweep_gives_the_same_rows_at_any_thread_count() {
    let axes = json!([{"kind": "uniform", "path": "vehicle.mass", "low": 1.9, "high": 2.2}]);
    let plan = plan(&sweep_text(axes, 6), external_free());
    let program: &ProgramFactory = &factory;
    let rows = |threads| {
        let mut sink = MemorySink::default();
        execute_with(&plan, 0..6, threads, &mut sink, Some(program)).expect("runs");
        sink.text
    };
    assert_eq!(rows(1), rows(2));
}

#[test]
fn without_a_factory_each_run_says_it_needs_a_program() {
    let plan = plan(&sweep_text(json!([]), 1), external_free());
    let mut sink = MemorySink::default();
    let report = execute(&plan, 0..1, 1, &mut sink).expect("the sweep runs");
    assert_eq!(report.diverged, 1);
    assert!(sink.text.contains("leaves position_control to a program"), "{}", sink.text);
}

/// An octocopter whose position is left to a program: its runs' summaries carry the rotor
/// metrics, so the columns listed before anything runs must carry them too (they were once
/// listed from a summary of no steps, which has none, and every run was refused).
#[test]
fn a_program_flying_an_octocopter_gets_the_rotor_columns() {
    let mut base: serde_json::Value =
        serde_json::from_str(include_str!("../../../../fixtures/paper-tethered-octocopter.json"))
            .unwrap_or_else(|e| panic!("fixture is JSON: {e}"));
    base["simulation"]["duration"] = json!(0.2);
    base["position_control"] = json!({"kind": "external"});
    let axes = json!([{"kind": "list", "path": "vehicle.mass", "values": [2.0, 2.1]}]);
    let plan = plan(&sweep_text(axes, 1), base);
    assert!(
        plan.metric_names().iter().any(|n| n == "min_rotor_thrust"),
        "{:?}",
        plan.metric_names()
    );
    let mut sink = MemorySink::default();
    let program: &ProgramFactory = &factory;
    let report = execute_with(&plan, 0..2, 1, &mut sink, Some(program)).expect("the sweep runs");
    assert_eq!((report.finished, report.diverged), (2, 0), "{}", sink.text);
}
