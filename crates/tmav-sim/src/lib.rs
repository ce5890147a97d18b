//! The simulation core of tmav: the plant apart from its controllers, a simulation that
//! steps them together, and the records of a run. It knows no file format: `tmav-scenario`
//! builds its configurations from scenario files, and writes its results.
//!
//! - [`Plant`] owns the physical world of a scenario ([`PlantConfig`]: vehicle, viscoelastic
//!   or lumped-mass tether, winch, the base it stands on, wind, ground, disturbance, load
//!   cell). It advances one
//!   control step at a time under a held command ([`Plant::step`]; the zero-order hold, D14)
//!   and hands back an [`Observation`](tmav_control::Observation). Actuator limits belong to
//!   it: whatever a controller asks, it applies only what the actuators can do and returns
//!   that ([`AppliedCommand`]); commands that are not finite numbers stop the run.
//! - Controllers implement [`tmav_control::Controller`]; the built-in laws are
//!   [`tmav_control::ControllerStack`], whose parts a scenario may leave to a program.
//! - [`Simulation`] steps plant, laws and program together, records [`Sample`]s (and a lumped
//!   tether's nodes, [`TetherSample`]) and the [`Summary`] metrics (eq. 27); [`run`] does it
//!   all in one call.
//! - [`write_trajectory_csv`] and [`write_tether_csv`] turn the records into text for any
//!   `impl Write`; writing files is left to the caller.
//!
//! Threads: configurations and results are `Send + Sync`; a [`Plant`] and a [`Simulation`]
//! (with a `Send` program) are `Send` but not `Sync`, since they keep per-step caches in
//! `Cell`s: give each thread its own, as `tmav-sweep` does. A configuration is most easily
//! built from a scenario file (`tmav-scenario`, whose crate docs step a `Simulation` under a
//! controller of your own).

/// The crates whose types a configuration, an observation and a command hold (glam's vectors,
/// the models, the controller interface), re-exported so a user building a [`PlantConfig`] or
/// writing a [`Controller`](tmav_control::Controller) needs no dependency of their own on them
/// (and cannot pick different versions).
pub use glam;
pub use tmav_attitude;
pub use tmav_base;
pub use tmav_control;
pub use tmav_integrate;
pub use tmav_multirotor;
pub use tmav_power;
pub use tmav_tether;
pub use tmav_wind;

mod air;
mod base_clock;
mod base_record;
mod config;
mod dynamics;
mod error;
mod load_cell;
mod lumped;
mod metrics;
mod mission;
mod plant;
mod power;
mod readable;
mod record;
mod rotors;
mod simulation;
mod trajectory_reader;

pub use air::AirSetup;
pub use config::{
    AttitudeModel, ControlTiming, Disturbance, PlantConfig, TetherPlant, ThrustRange,
};
pub use dynamics::{AppliedCommand, PlantState, TetherReading, read_tether, read_tether_at};
pub use error::RunError;
pub use load_cell::{DelayLine, GaussianNoise, LoadCell, NoiseSettings, TensionSensor};
pub use lumped::{
    LumpedSetup, MeasuredTension, TETHER_COLUMNS, TetherForceHold, TetherSample, attachment,
    lumped_reading, write_tether_csv,
};
pub use metrics::{HOVER_WINDOW, Summary};
pub use mission::{Feedforward, Reference, ReferenceError, ReferenceFrame};
pub use plant::{MAX_POSITION, MAX_SPEED, Plant};
pub use power::{BATTERY_COLUMNS, POWER_COLUMNS, PowerPlant, PowerRecord};
pub use readable::Readable;
pub use record::{ExtraColumns, Sample, TRAJECTORY_COLUMNS, write_trajectory_csv};
pub use rotors::{RotorFailure, RotorPlant};
pub use simulation::{
    NoProgram, ProgramMismatch, Recording, RunOutput, Simulation, SimulationConfig, panic_message,
};
/// The base the winch stands on (fixed, a truck, a ship): `tmav-base`'s types, re-exported as
/// [`PlantConfig::base`] holds one.
pub use tmav_base::{BaseMotion, BaseState, PointMotion};
pub use trajectory_reader::{TrajectoryCsvError, read_trajectory_csv};

/// Steps between two calls of a progress callback: a 70-s paper flight (35 000 steps)
/// reports about 70 times, and one indirect call per 512 RK4 steps costs nothing measurable.
pub const PROGRESS_INTERVAL: usize = 512;

/// Runs a configuration whose controllers are all built in to its end, recording as asked,
/// calling `progress(steps_done, n_steps)` every [`PROGRESS_INTERVAL`] steps and once at
/// the end (the callback only observes: the results do not depend on it).
pub fn run_with_progress(
    config: &SimulationConfig,
    recording: Recording,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<RunOutput, RunError> {
    let mut simulation = Simulation::new(config.clone(), recording)
        .map_err(|e| RunError::Command { time: 0.0, name: "program", value: None, rule: e.0 })?;
    simulation.run_to_end(PROGRESS_INTERVAL, progress)?;
    Ok(simulation.finish())
}

/// Runs a configuration to its end, recording every sample interval.
pub fn run(config: &SimulationConfig) -> Result<RunOutput, RunError> {
    run_with_progress(config, Recording::Samples, &mut |_, _| {})
}
