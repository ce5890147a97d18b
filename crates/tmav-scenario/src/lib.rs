//! Scenario files for tmav: the JSON schema of a run (plant, controllers, reference, outputs),
//! its validation, and runs in one call. The simulation itself is `tmav-sim`'s; its types are
//! re-exported here.
//!
//! - [`ScenarioSpec`] (namespace [`spec`]; one module per section of the file, each with its
//!   serde types and validation side by side) is the scenario file schema;
//!   [`Scenario::from_json`] parses and validates it into a [`Scenario`], refusing bad input
//!   with errors that name the field path and the rule ([`ScenarioError`]).
//! - [`run`] runs a scenario with its built-in laws; [`Scenario::simulation_with`] builds a
//!   [`Simulation`] that flies your own [`Controller`](tmav_control::Controller) for the parts
//!   the file leaves to a program (`"kind": "external"`).
//! - [`summary_to_json`] writes `summary.json`; [`write_trajectory_csv`] and
//!   [`write_tether_csv`] the CSV files; writing files is left to the caller.
//!
//! ```
//! let text = include_str!("../../../fixtures/height-step.json");
//! let scenario = tmav_scenario::Scenario::from_json(text).map_err(|e| format!("{e:?}"))?;
//! let output = tmav_scenario::run(&scenario)?;
//! assert!(output.summary.final_error < 0.01);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! Stepping by hand, with a controller of your own (here: hover thrust, straight up):
//!
//! ```
//! use tmav_control::glam::DVec3;
//! use tmav_control::{Command, FlightCommand};
//! let mut spec = tmav_scenario::parse_spec(include_str!("../../../fixtures/paper-free.json"))?;
//! spec.position_control = tmav_scenario::spec::PositionControlSpec::External;
//! let scenario = tmav_scenario::Scenario::from_spec(spec).map_err(|e| format!("{e:?}"))?;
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

/// The vector types of the API (`DVec3`), so users need not depend on glam.
pub use glam;
pub use tmav_envelope;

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

pub use error::ScenarioError;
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
    NoiseSettings, PROGRESS_INTERVAL, Plant, PlantState, Recording, Reference, RunError, RunOutput,
    Sample, Simulation, Summary, TETHER_COLUMNS, TRAJECTORY_COLUMNS, TensionSensor, TetherSample,
    TrajectoryCsvError, read_trajectory_csv, write_tether_csv, write_trajectory_csv,
};
