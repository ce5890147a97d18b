//! Power for a tethered multirotor: what the vehicle draws, what the tether can deliver, and
//! the buffer battery that covers the difference. No IO, no serialization; SI units.
//!
//! - [`RotorDisc`] and [`induced_velocity`]: momentum theory of one rotor (hover, axial climb
//!   and descent, edgewise flow by Glauert's equation) with a figure of merit;
//!   [`DiscInflow`] splits the air's velocity relative to the disc.
//! - [`VehiclePowerModel`]: the rotors through their drives plus avionics and payload; the
//!   [`PowerDemand`] from per-rotor thrusts or from a total thrust shared equally.
//! - [`Conductors`] and [`TetherCable`]: loop resistance per metre and the tether's mass per
//!   metre (conductors plus jacket), so a conductor choice reaches both the electrics and the
//!   mechanics.
//! - [`TetherElectrics`]: supply voltage at the winch, the loop resistance of the deployed (or
//!   whole) cable, the vehicle's [`Converter`]; [`TetherElectrics::solve`] gives the
//!   [`PowerFlow`] from the power balance `U_v = (U + sqrt(U^2 - 4 P R)) / 2`, and when the
//!   demand is beyond the [`Capacity`] (`U^2 / 4R`, or the converter's minimum voltage), which
//!   [`DeliveryLimit`] binds.
//! - [`Battery`] and [`PowerSystem`]: the buffer battery's energy as a per-step state,
//!   advanced exactly over a step.
//!
//! The formulas, their sources and the simplifications are in `docs/power.md`.
//!
//! ```
//! use tmav_power::{
//!     Conductors, Converter, DiscInflow, ElectricsConfig, RotorDisc, SpoolCircuit,
//!     TetherElectrics, VehiclePowerModel,
//! };
//! // Eight 10-inch rotors holding 30 N in still air.
//! let vehicle = VehiclePowerModel::equal_rotors(8, RotorDisc::from_diameter(0.254, 0.65)?, 0.8, 10.0, 0.0)?;
//! let demand = vehicle.demand_from_total_thrust(30.0, 1.225, DiscInflow::HOVER);
//! let electrics = TetherElectrics::new(ElectricsConfig {
//!     conductors: Conductors::new(2, 0.25e-6, 1.72e-8, 8960.0)?,
//!     circuit: SpoolCircuit::DeployedOnly,
//!     supply_voltage: 400.0,
//!     converter: Converter { min_input_voltage: 200.0, efficiency: 0.95 },
//! })?;
//! let flow = electrics.solve(demand.total, 50.0);
//! assert!(demand.total > 200.0 && demand.total < 400.0);
//! assert!(!flow.limited && flow.vehicle_voltage > 390.0);
//! # Ok::<(), tmav_power::PowerError>(())
//! ```

/// The vector type of this crate's API (`DVec3` in [`DiscInflow::from_air_velocity`]),
/// re-exported so callers need no glam dependency of their own (and cannot pick a different
/// version).
pub use glam;

mod battery;
mod bounds;
mod conductors;
mod demand;
mod electrics;
mod error;
mod momentum;
mod system;

pub use battery::{Battery, BatteryState, BatteryStep};
pub use bounds::{MAX_CABLE_LENGTH, MAX_ENERGY, MAX_POWER, MAX_VOLTAGE};
pub use conductors::{Conductors, TetherCable};
pub use demand::{PowerDemand, VehiclePowerModel};
pub use electrics::{
    Capacity, Converter, DeliveryLimit, ElectricsConfig, PowerFlow, SpoolCircuit, TetherElectrics,
};
pub use error::PowerError;
pub use momentum::{DiscInflow, RotorDisc, induced_velocity};
pub use system::{PowerStep, PowerSystem};
