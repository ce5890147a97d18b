//! The vehicle's electrical power demand: its rotors through their drives, plus the constant
//! loads (avionics, payload).

use crate::bounds::{POWER, at_most};
use crate::error::{PowerError, fraction, non_negative};
use crate::momentum::{DiscInflow, RotorDisc};

/// What the vehicle draws from its power bus (the converter's output), with its parts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PowerDemand {
    /// Sum of the rotors' shaft power, W.
    pub shaft: f64,
    /// Electrical power of the rotor drives (motors and controllers), `shaft / drive_efficiency`, W.
    pub rotors: f64,
    /// Avionics and payload, W.
    pub onboard: f64,
    /// `rotors + onboard`, W.
    pub total: f64,
}

/// The vehicle's power model: one [`RotorDisc`] per rotor, the drives' efficiency (motor and
/// speed controller, electrical to shaft power) and the constant avionics and payload power.
#[derive(Clone, Debug, PartialEq)]
pub struct VehiclePowerModel {
    rotors: Vec<RotorDisc>,
    drive_efficiency: f64,
    avionics_power: f64,
    payload_power: f64,
}

impl VehiclePowerModel {
    /// Validates the model: at least one rotor, `drive_efficiency` in `(0, 1]`, non-negative
    /// avionics and payload power (W).
    pub fn new(
        rotors: Vec<RotorDisc>,
        drive_efficiency: f64,
        avionics_power: f64,
        payload_power: f64,
    ) -> Result<Self, PowerError> {
        if rotors.is_empty() {
            return Err(PowerError::OutOfRange {
                field: "rotors",
                value: 0.0,
                rule: "list at least one rotor",
            });
        }
        fraction("drive_efficiency", drive_efficiency)?;
        non_negative("avionics_power", avionics_power)?;
        at_most("avionics_power", avionics_power, POWER)?;
        non_negative("payload_power", payload_power)?;
        at_most("payload_power", payload_power, POWER)?;
        Ok(Self { rotors, drive_efficiency, avionics_power, payload_power })
    }

    /// `count` identical rotors (for a vehicle whose rotors are not modelled one by one).
    pub fn equal_rotors(
        count: usize,
        disc: RotorDisc,
        drive_efficiency: f64,
        avionics_power: f64,
        payload_power: f64,
    ) -> Result<Self, PowerError> {
        Self::new(vec![disc; count], drive_efficiency, avionics_power, payload_power)
    }

    /// The rotors' discs.
    #[must_use]
    pub fn rotors(&self) -> &[RotorDisc] {
        &self.rotors
    }

    /// Drive efficiency, electrical to shaft power.
    #[must_use]
    pub fn drive_efficiency(&self) -> f64 {
        self.drive_efficiency
    }

    /// Avionics plus payload power, W.
    #[must_use]
    pub fn onboard_power(&self) -> f64 {
        self.avionics_power + self.payload_power
    }

    /// The demand with rotor `k` producing `rotor_thrusts[k]` (N), every rotor in the same
    /// inflow (their thrust axes parallel), in air of density `air_density` (kg/m^3).
    ///
    /// # Panics
    /// If `rotor_thrusts` does not have one entry per rotor (a programming error: the list
    /// comes from the same airframe as the model).
    #[must_use]
    pub fn demand(
        &self,
        rotor_thrusts: &[f64],
        air_density: f64,
        inflow: DiscInflow,
    ) -> PowerDemand {
        assert_eq!(rotor_thrusts.len(), self.rotors.len(), "one thrust per rotor");
        let shaft = self
            .rotors
            .iter()
            .zip(rotor_thrusts)
            .map(|(disc, &thrust)| disc.shaft_power(thrust, air_density, inflow))
            .sum();
        self.with_shaft_power(shaft)
    }

    /// The demand with the total thrust `total_thrust` (N) shared equally by the rotors.
    ///
    /// ```
    /// use tmav_power::{DiscInflow, RotorDisc, VehiclePowerModel};
    /// let disc = RotorDisc::new(0.05, 0.7)?;
    /// let model = VehiclePowerModel::equal_rotors(8, disc, 0.8, 10.0, 5.0)?;
    /// let demand = model.demand_from_total_thrust(40.0, 1.225, DiscInflow::HOVER);
    /// let per_rotor = disc.shaft_power(5.0, 1.225, DiscInflow::HOVER);
    /// assert!((demand.total - (8.0 * per_rotor / 0.8 + 15.0)).abs() < 1e-9);
    /// # Ok::<(), tmav_power::PowerError>(())
    /// ```
    #[must_use]
    pub fn demand_from_total_thrust(
        &self,
        total_thrust: f64,
        air_density: f64,
        inflow: DiscInflow,
    ) -> PowerDemand {
        let share = total_thrust / self.rotors.len() as f64;
        let shaft =
            self.rotors.iter().map(|disc| disc.shaft_power(share, air_density, inflow)).sum();
        self.with_shaft_power(shaft)
    }

    fn with_shaft_power(&self, shaft: f64) -> PowerDemand {
        let rotors = shaft / self.drive_efficiency;
        let onboard = self.onboard_power();
        PowerDemand { shaft, rotors, onboard, total: rotors + onboard }
    }
}
