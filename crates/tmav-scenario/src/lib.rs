//! Scenario files for tmav: the JSON schema of a run (plant, controllers, reference, outputs),
//! its validation, and runs in one call. The simulation itself is `tmav-sim`'s; its types are
//! re-exported here.
//!
//! - [`ScenarioSpec`] (namespace [`spec`]; one module per section of the file, each with its
//!   serde types and validation side by side) is the scenario file schema;
//!   [`Scenario::from_json`] parses and validates it into a [`Scenario`], refusing bad input
//!   with errors that name the field path and the rule ([`ScenarioError`]; all of a file's
//!   refusals as one `std::error::Error`: [`ScenarioErrors`]).
//! - [`run`] runs a scenario with its built-in laws; [`Scenario::simulation_with`] builds a
//!   [`Simulation`] that flies your own [`Controller`](tmav_control::Controller) for the parts
//!   the file leaves to a program (`"kind": "external"`).
//! - [`summary_to_json`] writes `summary.json`; [`write_trajectory_csv`] and
//!   [`write_tether_csv`] the CSV files; writing files is left to the caller.
//!
//! ```
//! use tmav_scenario::{Scenario, ScenarioErrors, run};
//! let text = include_str!("../../../fixtures/height-step.json");
//! // Every refusal at once, as one `std::error::Error` for `?`.
//! let scenario = Scenario::from_json(text).map_err(ScenarioErrors)?;
//! let output = run(&scenario)?;
//! assert!(output.summary.final_error < 0.01);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! Stepping the plant by hand with commands of your own (here: 10 % above the weight, straight
//! up):
//!
//! ```
//! use tmav_scenario::glam::DVec3;
//! use tmav_scenario::tmav_control::{Command, FlightCommand};
//! use tmav_scenario::ScenarioErrors;
//! let mut spec = tmav_scenario::parse_spec(include_str!("../../../fixtures/paper-free.json"))?;
//! spec.position_control = tmav_scenario::spec::PositionControlSpec::External;
//! let scenario = tmav_scenario::Scenario::from_spec(spec).map_err(ScenarioErrors)?;
//! let mut plant = scenario.plant();
//! let climb = Command::flight(FlightCommand::ThrustNormal { thrust: 1.1 * 2.132 * 9.796, normal: DVec3::Z });
//! for _ in 0..500 {
//!     plant.step(&climb)?;
//! }
//! // One second at 0.1 g upwards: z = a t^2 / 2, which RK4 integrates exactly.
//! let z = plant.observation().vehicle.position.z;
//! assert!((z - 0.5 * 0.1 * 9.796).abs() < 1e-9, "z = {z}");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! The same flight from a [`Controller`](tmav_control::Controller) of your own in a
//! [`Simulation`], which records and scores it as it does the built-in laws:
//!
//! ```
//! use tmav_scenario::glam::DVec3;
//! use tmav_scenario::tmav_control::{Command, Controller, FlightCommand, Observation, Target};
//! use tmav_scenario::{Recording, Scenario, ScenarioErrors, parse_spec, spec};
//!
//! /// Climbs at a fixed thrust, whatever the target.
//! struct Climb {
//!     thrust: f64,
//! }
//! impl Controller for Climb {
//!     fn command(&mut self, _: &Observation, _: &Target) -> Command {
//!         Command::flight(FlightCommand::ThrustNormal { thrust: self.thrust, normal: DVec3::Z })
//!     }
//!     fn reset(&mut self) {}
//! }
//!
//! let mut file = parse_spec(include_str!("../../../fixtures/paper-free.json"))?;
//! file.position_control = spec::PositionControlSpec::External;
//! let scenario = Scenario::from_spec(file).map_err(ScenarioErrors)?;
//! let climb = Climb { thrust: 1.1 * 2.132 * 9.796 };
//! let mut simulation = scenario.simulation_with(climb, Recording::Samples)?;
//! for _ in 0..500 {
//!     simulation.step()?;
//! }
//! let z = simulation.observation().vehicle.position.z;
//! assert!((z - 0.5 * 0.1 * 9.796).abs() < 1e-9, "z = {z}");
//! let output = simulation.finish();
//! // A sample every 0.01 s, each taken at the start of its step: t = 0 to 0.99 s.
//! assert_eq!(output.samples.len(), 100);
//! let last = &output.samples[99];
//! assert!((last.position.z - 0.5 * 0.1 * 9.796 * last.time.powi(2)).abs() < 1e-9);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

/// The vector types of the API (`DVec3`), so users need not depend on glam.
pub use glam;
/// The controller interface ([`tmav_control::Controller`], `Observation`, `Target`,
/// `Command`), for programs flown with [`Scenario::simulation_with`].
pub use tmav_control;
pub use tmav_envelope;
/// The simulation core, which re-exports the model crates (`tmav_sim::tmav_tether`, ...).
pub use tmav_sim;

mod checker;
mod envelope;
mod error;
mod parameters;
mod run;
mod scenario;
mod schema;
pub mod spec;
mod summary_json;
mod tagged;

pub use error::{ScenarioError, ScenarioErrors};
pub use parameters::field_rows;
pub use run::{run, run_with, run_with_progress};
pub use scenario::{MAX_NAME_LENGTH, Scenario, parse_spec};
pub use schema::base::MAX_ANGLE_DEG;
pub use schema::output::MAX_SAMPLES;
pub use schema::rotors::MAX_ROTOR_THRUST;
pub use schema::simulation::MAX_STEPS;
pub use schema::tether::MAX_DELAY_STEPS;
pub use spec::ScenarioSpec;
pub use summary_json::{summary_from_json, summary_to_json};
pub use tmav_sim::{
    AppliedCommand, DelayLine, ExtraColumns, GaussianNoise, HOVER_WINDOW, LoadCell, MAX_POSITION,
    NoProgram, NoiseSettings, PROGRESS_INTERVAL, Plant, PlantState, ProgramMismatch, Recording,
    Reference, RunError, RunOutput, Sample, Simulation, Summary, TETHER_COLUMNS,
    TRAJECTORY_COLUMNS, TensionSensor, TetherSample, TrajectoryCsvError, read_trajectory_csv,
    write_tether_csv, write_trajectory_csv,
};
