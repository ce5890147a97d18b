//! Integration tests of tmav-scenario: closed-loop runs against analytic references, every
//! fixture, determinism, refusal of bad input, divergence, the recorded outputs, and the auto
//! traits and error types the API promises.

mod api;
mod bad_input;
mod controller_interface;
mod determinism;
mod disturbance_response;
mod divergence;
mod envelope;
mod fixtures;
mod hanging_model;
mod height_step;
mod hover_metric;
mod linear_reference;
mod lumped_tether;
mod measurement;
mod moving_base;
mod octocopter;
mod output_identity;
mod power;
mod progress_and_reading;
mod recording;
mod tension_step;
mod tether_aware;
mod tether_aware_validation;
mod thrust_axis;
mod winch_feedforward;

use tmav_scenario::{Scenario, ScenarioSpec};

/// The folder of the scenario files shipped with the workspace.
pub(crate) fn fixtures_dir() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}

/// The text of `fixtures/<name>.json`.
pub(crate) fn fixture_text(name: &str) -> String {
    let path = fixtures_dir().join(format!("{name}.json"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
}

/// The parsed (not yet validated) spec of `fixtures/<name>.json`.
pub(crate) fn fixture_spec(name: &str) -> ScenarioSpec {
    tmav_scenario::parse_spec(&fixture_text(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// Validates a spec that the test expects to be valid.
pub(crate) fn validated(spec: ScenarioSpec) -> Scenario {
    let name = spec.name.clone();
    Scenario::from_spec(spec).unwrap_or_else(|e| panic!("{name} refused: {e:?}"))
}
mod wind;
