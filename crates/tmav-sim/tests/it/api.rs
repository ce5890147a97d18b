//! What the crate promises a user at the type level (the crate docs, "Threads"): configurations
//! and results are `Send + Sync + Clone + Debug`; a plant and a simulation are `Send` (each
//! thread owns its own); every error is a `std::error::Error`; and the model crates and the
//! controller interface are reachable through the crate. Compile-time checks, no tolerance.

use tmav_sim::tmav_control::{Command, Controller, Observation, Target};
use tmav_sim::{
    NoProgram, Plant, PlantConfig, ProgramMismatch, ReferenceError, RunError, RunOutput,
    Simulation, SimulationConfig, Summary, TrajectoryCsvError,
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
    send_sync_clone_debug::<PlantConfig>();
    send_sync_clone_debug::<SimulationConfig>();
    send_sync_clone_debug::<RunOutput>();
    send_sync_clone_debug::<Summary>();
    send::<Plant>();
    send::<Simulation<NoProgram>>();
    send::<Simulation<Idle>>();
    error::<RunError>();
    error::<ProgramMismatch>();
    error::<ReferenceError>();
    error::<TrajectoryCsvError>();
    // The re-exported model crates are the ones the configuration holds.
    let _: fn(&PlantConfig) -> &tmav_sim::tmav_multirotor::RigidBodyParams = |c| &c.body;
    let _: fn(&PlantConfig) -> &tmav_sim::tmav_base::BaseMotion = |c| &c.base;
}
