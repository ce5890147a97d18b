//! Physical bounds of the power quantities: values beyond them describe no tethered vehicle's
//! supply, and the constructors refuse them (a file of `supply_voltage: 1e300` is a typo, not
//! a design), so a scenario layer checks a file against the same numbers.

use crate::error::PowerError;

/// The highest supply voltage, V: a megavolt, about the highest DC transmission line (the
/// 1.1 MV Changji-Guquan link) and over a thousand times a tethered drone's 400-800 V supply.
pub const MAX_VOLTAGE: f64 = 1e6;

/// The largest power of one load, W (avionics, payload): a megawatt, a hundred times the
/// whole draw of the heaviest multirotors flying (about 10 kW per rotor of a 200 kg vehicle).
pub const MAX_POWER: f64 = 1e6;

/// The largest battery capacity, J: 1e12 J = 278 MWh, a grid-scale battery; a drone's holds
/// about 1e6 J (300 Wh).
pub const MAX_ENERGY: f64 = 1e12;

/// The longest cable, m: the reach past which `tmav-scenario` calls a run diverged (its
/// `MAX_POSITION`), so no cable is longer than anything it can reach.
pub const MAX_CABLE_LENGTH: f64 = 1e6;

/// A bound: its value, unit and name (the constant, for messages).
#[derive(Clone, Copy)]
pub(crate) struct Bound {
    limit: f64,
    unit: &'static str,
    name: &'static str,
}

pub(crate) const VOLTAGE: Bound = Bound { limit: MAX_VOLTAGE, unit: "V", name: "MAX_VOLTAGE" };
pub(crate) const POWER: Bound = Bound { limit: MAX_POWER, unit: "W", name: "MAX_POWER" };
pub(crate) const ENERGY: Bound = Bound { limit: MAX_ENERGY, unit: "J", name: "MAX_ENERGY" };
pub(crate) const CABLE_LENGTH: Bound =
    Bound { limit: MAX_CABLE_LENGTH, unit: "m", name: "MAX_CABLE_LENGTH" };

/// Refuses `value` above the bound (the caller has checked that it is finite).
pub(crate) fn at_most(field: &'static str, value: f64, bound: Bound) -> Result<(), PowerError> {
    if value <= bound.limit {
        Ok(())
    } else {
        Err(PowerError::AboveBound {
            field,
            value,
            limit: bound.limit,
            unit: bound.unit,
            bound: bound.name,
        })
    }
}
