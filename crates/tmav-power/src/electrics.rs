//! Power through the tether: a supply of voltage `U` at the winch, the conductors' loop
//! resistance `R`, and the vehicle's converter drawing `P` (its output divided by its
//! efficiency) at the vehicle-side voltage `U_v`.
//!
//! The power balance `U_v (U - U_v) / R = P` has the high root
//! `U_v = (U + sqrt(U^2 - 4 P R)) / 2` (D20), the stable operating point of a constant-power
//! load. The tether can deliver at most `U^2 / 4R`, at `U_v = U / 2` (maximum power transfer);
//! a converter that stops below `U_min > U / 2` limits it further to `U_min (U - U_min) / R`.
//! Above its limit the converter is taken to cap its input there (input current limiting), so
//! the tether runs at the limit and the rest is a shortfall on the vehicle's bus.

use crate::bounds::{CABLE_LENGTH, VOLTAGE, at_most};
use crate::conductors::Conductors;
use crate::error::{PowerError, fraction, positive};

/// Which length of conductor is in the circuit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SpoolCircuit {
    /// Only the deployed length: the supply feeds the tether where it leaves the drum (D20's
    /// `R = 2 rho_e L / A_c`, the issue's model).
    DeployedOnly,
    /// The whole cable, wound or deployed: the supply feeds the drum's slip ring at the hub,
    /// so the turns on the drum carry the current too and `R` does not change as the winch
    /// reels (the deployed length counts instead if it is longer).
    WholeCable {
        /// Length of the cable on the drum and deployed together, m (positive).
        cable_length: f64,
    },
}

/// The vehicle's DC-DC converter, as given (validated by [`TetherElectrics::new`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Converter {
    /// Lowest input voltage at which it runs (its under-voltage lockout), V (positive, at most
    /// the supply voltage).
    pub min_input_voltage: f64,
    /// Output over input power, in `(0, 1]`.
    pub efficiency: f64,
}

/// Everything that defines the tether's electrics, as given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElectricsConfig {
    /// The conductors.
    pub conductors: Conductors,
    /// Which length of conductor counts.
    pub circuit: SpoolCircuit,
    /// Supply voltage at the winch, V (positive).
    pub supply_voltage: f64,
    /// The vehicle's converter.
    pub converter: Converter,
}

/// Which limit caps the power the tether can deliver.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum DeliveryLimit {
    /// Maximum power transfer, `U^2 / 4R` at `U_v = U / 2`.
    MaximumPowerTransfer,
    /// The converter's minimum input voltage `U_min > U / 2`: `U_min (U - U_min) / R`.
    ConverterMinimumVoltage,
}

/// The most the tether can deliver to the converter at a given loop resistance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Capacity {
    /// Converter input power at the limit, W (infinite for a zero resistance).
    pub power: f64,
    /// Vehicle-side voltage at the limit, V.
    pub vehicle_voltage: f64,
    /// Which limit it is.
    pub limit: DeliveryLimit,
}

/// The electrical operating point for one demand.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PowerFlow {
    /// Bus power the vehicle asked for, W.
    pub demand: f64,
    /// Power the converter draws from the tether at the vehicle, W (at most `capacity.power`).
    pub converter_input: f64,
    /// Bus power the tether provides through the converter, W.
    pub converter_output: f64,
    /// Voltage at the vehicle's end of the tether, V.
    pub vehicle_voltage: f64,
    /// Current in the tether, A.
    pub current: f64,
    /// Loop resistance, ohm.
    pub loop_resistance: f64,
    /// Power lost in the conductors, `I^2 R`, W.
    pub tether_loss: f64,
    /// Power drawn from the supply at the winch, `U I`, W.
    pub supply_power: f64,
    /// What the tether could deliver, and which limit that is.
    pub capacity: Capacity,
    /// Whether the demand exceeded the capacity.
    pub limited: bool,
    /// Bus power the tether could not provide, `demand - converter_output`, W (0 unless limited).
    pub shortfall: f64,
}

/// Validated tether electrics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TetherElectrics {
    config: ElectricsConfig,
}

impl TetherElectrics {
    /// Validates the electrics. Errors name `supply_voltage` (positive),
    /// `circuit.cable_length` (positive), `converter.efficiency` (in `(0, 1]`),
    /// `converter.min_input_voltage` (positive, at most `supply_voltage`).
    pub fn new(config: ElectricsConfig) -> Result<Self, PowerError> {
        positive("supply_voltage", config.supply_voltage)?;
        at_most("supply_voltage", config.supply_voltage, VOLTAGE)?;
        if let SpoolCircuit::WholeCable { cable_length } = config.circuit {
            positive("circuit.cable_length", cable_length)?;
            at_most("circuit.cable_length", cable_length, CABLE_LENGTH)?;
        }
        fraction("converter.efficiency", config.converter.efficiency)?;
        positive("converter.min_input_voltage", config.converter.min_input_voltage)?;
        if config.converter.min_input_voltage > config.supply_voltage {
            return Err(PowerError::MinimumInputAboveSupply {
                min_input_voltage: config.converter.min_input_voltage,
                supply_voltage: config.supply_voltage,
            });
        }
        Ok(Self { config })
    }

    /// The configuration as validated.
    #[must_use]
    pub fn config(&self) -> &ElectricsConfig {
        &self.config
    }

    /// Loop resistance with `deployed_length` (m, non-negative) deployed, ohm.
    #[must_use]
    pub fn loop_resistance(&self, deployed_length: f64) -> f64 {
        debug_assert!(deployed_length >= 0.0);
        let length = match self.config.circuit {
            SpoolCircuit::DeployedOnly => deployed_length.max(0.0),
            SpoolCircuit::WholeCable { cable_length } => cable_length.max(deployed_length),
        };
        self.config.conductors.loop_resistance_per_length() * length
    }

    /// The most the tether can deliver to the converter at loop resistance `resistance` (ohm).
    #[must_use]
    pub fn capacity(&self, resistance: f64) -> Capacity {
        let u = self.config.supply_voltage;
        let u_min = self.config.converter.min_input_voltage;
        let (vehicle_voltage, limit) = if u_min > 0.5 * u {
            (u_min, DeliveryLimit::ConverterMinimumVoltage)
        } else {
            (0.5 * u, DeliveryLimit::MaximumPowerTransfer)
        };
        let power = if resistance > 0.0 {
            vehicle_voltage * (u - vehicle_voltage) / resistance
        } else {
            f64::INFINITY
        };
        Capacity { power, vehicle_voltage, limit }
    }

    /// The operating point when the vehicle's bus asks for `demand` (W, non-negative) with
    /// `deployed_length` (m) deployed.
    ///
    /// ```
    /// use tmav_power::{Conductors, Converter, ElectricsConfig, SpoolCircuit, TetherElectrics};
    /// let electrics = TetherElectrics::new(ElectricsConfig {
    ///     conductors: Conductors::new(2, 0.5e-6, 1.72e-8, 8960.0)?,
    ///     circuit: SpoolCircuit::DeployedOnly,
    ///     supply_voltage: 400.0,
    ///     converter: Converter { min_input_voltage: 150.0, efficiency: 0.95 },
    /// })?;
    /// let flow = electrics.solve(500.0, 50.0);
    /// // The balance at the winch: supply = loss + what reaches the converter.
    /// assert!((flow.supply_power - flow.tether_loss - flow.converter_input).abs() < 1e-9);
    /// assert!(!flow.limited && flow.vehicle_voltage > 390.0);
    /// # Ok::<(), tmav_power::PowerError>(())
    /// ```
    #[must_use]
    pub fn solve(&self, demand: f64, deployed_length: f64) -> PowerFlow {
        let demand = demand.max(0.0);
        let u = self.config.supply_voltage;
        let efficiency = self.config.converter.efficiency;
        let resistance = self.loop_resistance(deployed_length);
        let capacity = self.capacity(resistance);
        let wanted = demand / efficiency;
        let limited = wanted > capacity.power;
        let (converter_input, vehicle_voltage) = if limited {
            (capacity.power, capacity.vehicle_voltage)
        } else {
            let discriminant = (u * u - 4.0 * wanted * resistance).max(0.0);
            (wanted, 0.5 * (u + discriminant.sqrt()))
        };
        // I = P / U_v rather than (U - U_v) / R, which cancels when R is small.
        let current = converter_input / vehicle_voltage;
        let converter_output = efficiency * converter_input;
        PowerFlow {
            demand,
            converter_input,
            converter_output,
            vehicle_voltage,
            current,
            loop_resistance: resistance,
            tether_loss: current * current * resistance,
            supply_power: u * current,
            capacity,
            limited,
            shortfall: if limited { (demand - converter_output).max(0.0) } else { 0.0 },
        }
    }
}
