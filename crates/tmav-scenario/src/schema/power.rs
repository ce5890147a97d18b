//! The `power` section: none, or power through the tether (issue 16, docs/power.md): the
//! vehicle's demand (rotor discs by momentum theory, drives, avionics and payload), the tether's
//! conductors and jacket, the supply at the winch, the vehicle's converter and an optional
//! buffer battery.
//!
//! One top-level section rather than parts under `vehicle` and `tether`: the power system
//! spans both ends of the tether, its rules are across them (the discs one per rotor of the
//! airframe, the cable's mass the lumped tether's, the circuit's length the drum's), and a
//! scenario without power leaves it out (or says `{"kind": "none"}`).

use serde::{Deserialize, Serialize};
use tmav_power::{
    Battery, Conductors, Converter, ElectricsConfig, PowerError, PowerSystem, RotorDisc,
    SpoolCircuit, TetherCable, TetherElectrics, VehiclePowerModel,
};
use tmav_sim::PowerPlant;

use crate::checker::Checker;
use crate::tagged::tagged_enum;

/// Power through the tether.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum PowerSpec {
    /// Not modelled: no power columns, no power metrics, no limit on the thrust.
    #[default]
    None,
    /// The vehicle powered through the tether's conductors from a supply at the winch.
    Tethered(TetheredPowerSpec),
}

tagged_enum!(PowerSpec { "none" => None, "tethered" => Tethered(TetheredPowerSpec) });

impl PowerSpec {
    /// Whether power is not modelled (the section is then not written back).
    #[must_use]
    pub fn is_none(&self) -> bool {
        *self == Self::None
    }
}

/// Power through the tether.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TetheredPowerSpec {
    /// The rotors' discs for momentum theory.
    pub rotors: RotorDiscsSpec,
    /// Electrical to shaft power of the motors and their speed controllers, in (0, 1].
    pub drive_efficiency: f64,
    /// Avionics power, W (>= 0).
    pub avionics_power: f64,
    /// Payload power, W (>= 0).
    pub payload_power: f64,
    /// The tether's conductors.
    pub conductors: ConductorsSpec,
    /// Mass per metre of everything in the tether that is not conductor (insulation, strength
    /// member, jacket), kg/m (>= 0).
    pub jacket_linear_density: f64,
    /// Whether the cable's mass per metre is the lumped tether's.
    pub tether_mass: TetherMassSpec,
    /// Which length of conductor is in the circuit.
    pub circuit: CircuitSpec,
    /// Supply voltage at the winch, V (> 0).
    pub supply_voltage: f64,
    /// The vehicle's DC-DC converter.
    pub converter: ConverterSpec,
    /// The onboard buffer battery, or none.
    pub battery: BatterySpec,
}

/// Identical rotor discs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotorDiscsSpec {
    /// How many (with `vehicle.rotors` an airframe: its rotor count; without, the discs that
    /// share the total thrust equally), at least 1.
    pub count: usize,
    /// Disc diameter, m (> 0).
    pub diameter: f64,
    /// Figure of merit, ideal over actual hover power, in (0, 1].
    pub figure_of_merit: f64,
}

/// Equal conductors, half carrying the current up and half back.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConductorsSpec {
    /// How many (even, at least 2).
    pub count: u32,
    /// Cross-section of one conductor, m^2 (> 0).
    pub cross_section: f64,
    /// Resistivity of the metal, ohm m (> 0; copper 1.72e-8).
    pub resistivity: f64,
    /// Density of the metal, kg/m^3 (> 0; copper 8960).
    pub density: f64,
}

/// Whether the power cable's mass per metre (conductors plus jacket) is the tether's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TetherMassSpec {
    /// The lumped tether is this cable: `tether.linear_density` must be the conductors' mass
    /// per metre plus the jacket's (checked to 1e-9 relative; the error states the sum), so a
    /// conductor choice shows up in the mechanics too. Needs a `lumped_mass` tether.
    FromCable,
    /// The tether's mass is as `tether` gives it (a massless viscoelastic tether, or a cable
    /// whose mass is modelled separately); the cable's is only reported.
    AsGiven,
}

/// Which length of conductor is in the circuit.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum CircuitSpec {
    /// The deployed length only: the supply feeds the tether where it leaves the drum.
    DeployedLength,
    /// The whole cable: the supply feeds the drum's slip ring, so the turns on the drum carry
    /// the current too.
    WholeCable(WholeCableSpec),
}

tagged_enum!(CircuitSpec {
    "deployed_length" => DeployedLength,
    "whole_cable" => WholeCable(WholeCableSpec),
});

/// A cable wound on the drum and deployed together.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WholeCableSpec {
    /// Its whole length, m (> 0; with a lumped tether at least the drum's `max_length`).
    pub cable_length: f64,
}

/// The vehicle's converter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConverterSpec {
    /// Lowest input voltage at which it runs, V (> 0, at most `supply_voltage`).
    pub min_input_voltage: f64,
    /// Output over input power, in (0, 1].
    pub efficiency: f64,
}

/// The onboard buffer battery.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum BatterySpec {
    /// No battery: what the tether cannot deliver is not there.
    None,
    /// A battery that covers what the tether cannot deliver until it is empty.
    Buffer(BufferBatterySpec),
}

tagged_enum!(BatterySpec { "none" => None, "buffer" => Buffer(BufferBatterySpec) });

/// A buffer battery.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BufferBatterySpec {
    /// Usable energy, J (> 0; Wh times 3600).
    pub capacity: f64,
    /// Largest power it gives, W (> 0).
    pub max_discharge_power: f64,
    /// Its charge at t = 0 as a fraction of the capacity, in [0, 1].
    pub initial_state_of_charge: f64,
}

/// What the power section's rules need of the rest of the scenario.
pub(crate) struct PowerContext {
    /// The airframe's rotor count, with `vehicle.rotors` an airframe.
    pub(crate) airframe_rotors: Option<usize>,
    /// Whether the scenario has a tether.
    pub(crate) tethered: bool,
    /// A lumped tether's mass per metre and drum capacity, m.
    pub(crate) lumped: Option<(f64, f64)>,
    /// `environment.air_density`, kg/m^3.
    pub(crate) air_density: f64,
}

/// A tether's mass per metre may differ from the cable's by this much, relative: a file
/// writes the sum to a dozen digits, the sum in f64 differs in the last.
const DENSITY_TOLERANCE: f64 = 1e-9;

/// Validates `power`; `None` without power or when a rule was broken.
pub(crate) fn validate(
    c: &mut Checker,
    spec: &crate::spec::PowerSpec,
    context: &PowerContext,
) -> Option<PowerPlant> {
    let PowerSpec::Tethered(p) = spec else { return None };
    if !context.tethered {
        c.fail(
            "power",
            "must be none in free flight: power through the tether needs a tether (tether.kind is none)",
        );
    }
    if let Some(rotors) = context.airframe_rotors
        && rotors != p.rotors.count
    {
        c.fail(
            "power.rotors.count",
            format!(
                "must be the airframe's rotor count {rotors} (vehicle.rotors), got {}",
                p.rotors.count
            ),
        );
    }
    if p.rotors.count == 0 {
        c.fail("power.rotors.count", "must be at least 1, got 0");
    }
    let disc =
        power(c, RotorDisc::from_diameter(p.rotors.diameter, p.rotors.figure_of_merit), "rotors.");
    let demand = disc.and_then(|disc| {
        let model = VehiclePowerModel::equal_rotors(
            p.rotors.count.max(1),
            disc,
            p.drive_efficiency,
            p.avionics_power,
            p.payload_power,
        );
        power(c, model, "")
    });
    let conductors = &p.conductors;
    let conductors = power(
        c,
        Conductors::new(
            conductors.count,
            conductors.cross_section,
            conductors.resistivity,
            conductors.density,
        ),
        "",
    );
    let cable = conductors.and_then(|k| power(c, TetherCable::new(k, p.jacket_linear_density), ""));
    if p.tether_mass == TetherMassSpec::FromCable {
        match (cable, context.lumped) {
            (Some(cable), Some((linear_density, _))) => cable_mass_rule(c, cable, linear_density),
            (_, None) => c.fail(
                "power.tether_mass",
                "must be as_given unless tether.kind is lumped_mass: only the lumped tether has a mass per metre to take from the cable",
            ),
            (None, Some(_)) => {}
        }
    }
    let circuit = match &p.circuit {
        CircuitSpec::DeployedLength => SpoolCircuit::DeployedOnly,
        CircuitSpec::WholeCable(WholeCableSpec { cable_length }) => {
            if let Some((_, drum)) = context.lumped
                && *cable_length < drum
            {
                c.fail(
                    "power.circuit.cable_length",
                    format!("must be at least the drum's capacity tether.drum.max_length = {drum} m (the cable is on the drum or deployed), got {cable_length} m"),
                );
            }
            SpoolCircuit::WholeCable { cable_length: *cable_length }
        }
    };
    let electrics = conductors.and_then(|conductors| {
        let config = ElectricsConfig {
            conductors,
            circuit,
            supply_voltage: p.supply_voltage,
            converter: Converter {
                min_input_voltage: p.converter.min_input_voltage,
                efficiency: p.converter.efficiency,
            },
        };
        power(c, TetherElectrics::new(config), "")
    });
    let battery = battery(c, &p.battery);
    Some(PowerPlant {
        demand: demand?,
        system: PowerSystem { electrics: electrics?, battery: battery?.map(|(b, _)| b) },
        air_density: context.air_density,
        initial_battery: battery?.map(|(_, state)| state),
    })
}

/// The battery and its state at t = 0; `Some(None)` without one, `None` when refused.
fn battery(
    c: &mut Checker,
    spec: &BatterySpec,
) -> Option<Option<(Battery, tmav_power::BatteryState)>> {
    let BatterySpec::Buffer(b) = spec else { return Some(None) };
    let charge = b.initial_state_of_charge;
    let charge_ok = (0.0..=1.0).contains(&charge);
    if !charge_ok {
        c.fail(
            "power.battery.initial_state_of_charge",
            format!("must lie in [0, 1], got {charge}"),
        );
    }
    let battery = power(c, Battery::new(b.capacity, b.max_discharge_power), "")?;
    let state = charge_ok.then(|| battery.charged_to(charge).ok()).flatten()?;
    Some(Some((battery, state)))
}

/// With a lumped tether, the cable's conductors and jacket are the tether's mass per metre:
/// the file states both, and they must agree.
fn cable_mass_rule(c: &mut Checker, cable: TetherCable, linear_density: f64) {
    let cable_density = cable.linear_density();
    if (cable_density - linear_density).abs() > DENSITY_TOLERANCE * cable_density {
        let metal = cable.conductors().linear_density();
        c.fail(
            "tether.linear_density",
            format!(
                "must be, with power.tether_mass from_cable, the power cable's mass per metre: the conductors' {metal} kg/m plus power.jacket_linear_density {} kg/m = {cable_density} kg/m (power.conductors: count x cross_section x density), got {linear_density} kg/m",
                cable_density - metal
            ),
        );
    }
}

/// The model's value, or its refusal reported at `power.<prefix><field>`.
fn power<T>(c: &mut Checker, result: Result<T, PowerError>, prefix: &str) -> Option<T> {
    match result {
        Ok(value) => Some(value),
        Err(error) => {
            let field = match &error {
                PowerError::NotPositive { field, .. }
                | PowerError::Negative { field, .. }
                | PowerError::OutOfRange { field, .. }
                | PowerError::AboveBound { field, .. }
                | PowerError::CountMismatch { field, .. } => *field,
                PowerError::MinimumInputAboveSupply { .. } => "converter.min_input_voltage",
                _ => "",
            };
            let text = error.to_string();
            let rule = text.strip_prefix(field).map_or(text.as_str(), str::trim_start);
            c.fail(format!("power.{prefix}{field}"), rule.to_owned());
            None
        }
    }
}
