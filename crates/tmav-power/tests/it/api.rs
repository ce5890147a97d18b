//! What the crate promises a user at the type level: the models can be shared between threads
//! (an envelope evaluates them in parallel), cloned and printed; the error is a
//! `std::error::Error`; and the glam re-export is the version the API takes. Compile-time
//! checks, no tolerance involved.

use tmav_power::glam::DVec3;
use tmav_power::{
    Battery, Conductors, DiscInflow, PowerError, PowerFlow, PowerSystem, RotorDisc, TetherCable,
    TetherElectrics, VehiclePowerModel,
};

fn send_sync_clone_debug<T: Send + Sync + Clone + std::fmt::Debug>() {}
fn error<E: std::error::Error + Send + Sync + 'static>() {}

#[test]
fn main_types_are_send_sync_clone_and_debug() {
    send_sync_clone_debug::<RotorDisc>();
    send_sync_clone_debug::<VehiclePowerModel>();
    send_sync_clone_debug::<Conductors>();
    send_sync_clone_debug::<TetherCable>();
    send_sync_clone_debug::<TetherElectrics>();
    send_sync_clone_debug::<PowerFlow>();
    send_sync_clone_debug::<Battery>();
    send_sync_clone_debug::<PowerSystem>();
    error::<PowerError>();
}

/// The re-exported `DVec3` is the one `DiscInflow::from_air_velocity` takes: still air along
/// the thrust axis is hover.
#[test]
fn the_reexported_glam_is_the_apis() {
    assert_eq!(DiscInflow::from_air_velocity(DVec3::ZERO, DVec3::Z), DiscInflow::HOVER);
}
