//! What the crate promises a user at the type level: an envelope and its points can be sent
//! to and shared between threads, cloned and printed; the error is a `std::error::Error`; and
//! the crates its configuration holds are re-exported, so a user names `TetherMaterial` and
//! `ShearProfile` without depending on `tmav-tether` and `tmav-wind` (and on the same versions).
//! Compile-time checks, no tolerance involved.

use tmav_envelope::glam::{DVec2, DVec3};
use tmav_envelope::tmav_power::{TetherElectrics, VehiclePowerModel};
use tmav_envelope::tmav_tether::TetherMaterial;
use tmav_envelope::tmav_wind::ShearProfile;
use tmav_envelope::{
    Envelope, EnvelopeConfig, EnvelopeError, EnvelopePoint, PowerLimits, SteadyCable, SteadyState,
    WindShape,
};

fn send_sync_clone_debug<T: Send + Sync + Clone + std::fmt::Debug>() {}
fn error<E: std::error::Error + Send + Sync + 'static>() {}

#[test]
fn main_types_are_send_sync_clone_and_debug() {
    send_sync_clone_debug::<EnvelopeConfig>();
    send_sync_clone_debug::<Envelope>();
    send_sync_clone_debug::<EnvelopePoint>();
    send_sync_clone_debug::<SteadyState>();
    send_sync_clone_debug::<SteadyCable>();
    error::<EnvelopeError>();
}

/// The re-exported types are the ones the configuration's fields hold: this compiles only if
/// they are the same types (a field of a glam or tmav-wind of another version would not take
/// them), which is the whole check.
#[test]
fn the_reexported_crates_are_the_configurations() {
    let wind =
        WindShape { direction: DVec2::X, reference_height: 10.0, profile: ShearProfile::Uniform };
    let _: DVec3 = wind.direction.extend(0.0);
    let _coefficients: fn(&TetherMaterial, f64) -> _ = TetherMaterial::coefficients;
    let _power =
        |demand: VehiclePowerModel, electrics: TetherElectrics| PowerLimits { demand, electrics };
}
