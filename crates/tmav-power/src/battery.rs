//! The onboard buffer battery: it covers the bus power the tether cannot deliver, up to its
//! discharge limit, until it is empty. It feeds the bus directly (its own losses are in its
//! usable capacity) and is not recharged in flight: how a charger would share the tether's
//! headroom is a design of the power electronics that the model does not guess.

use crate::bounds::{ENERGY, at_most};
use crate::error::{PowerError, non_negative, positive};

/// A buffer battery: usable energy and the largest power it can give.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Battery {
    capacity: f64,
    max_discharge_power: f64,
}

/// The battery's state between steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BatteryState {
    /// Usable energy left, J (between 0 and the capacity).
    pub energy: f64,
}

/// What the battery did over one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BatteryStep {
    /// Energy it gave the bus, J.
    pub energy_supplied: f64,
    /// Its mean power over the step, W.
    pub mean_power: f64,
    /// Energy of the shortfall it did not cover (beyond its discharge limit, or once empty), J.
    pub unmet_energy: f64,
    /// When within the step it ran empty, s from the step's start (`None` if it did not).
    pub empty_after: Option<f64>,
    /// Its state at the end of the step.
    pub next: BatteryState,
}

impl Battery {
    /// A battery of usable `capacity` (J, positive; Wh times 3600) that gives at most
    /// `max_discharge_power` (W, positive). Errors name `battery.capacity` or
    /// `battery.max_discharge_power`.
    pub fn new(capacity: f64, max_discharge_power: f64) -> Result<Self, PowerError> {
        positive("battery.capacity", capacity)?;
        at_most("battery.capacity", capacity, ENERGY)?;
        positive("battery.max_discharge_power", max_discharge_power)?;
        Ok(Self { capacity, max_discharge_power })
    }

    /// Usable capacity, J.
    #[must_use]
    pub fn capacity(&self) -> f64 {
        self.capacity
    }

    /// Largest discharge power, W.
    #[must_use]
    pub fn max_discharge_power(&self) -> f64 {
        self.max_discharge_power
    }

    /// Fully charged.
    #[must_use]
    pub fn full(&self) -> BatteryState {
        BatteryState { energy: self.capacity }
    }

    /// Charged to `state_of_charge` (in [0, 1]); errors name `battery.state_of_charge`.
    pub fn charged_to(&self, state_of_charge: f64) -> Result<BatteryState, PowerError> {
        non_negative("battery.state_of_charge", state_of_charge)?;
        if state_of_charge > 1.0 {
            return Err(PowerError::OutOfRange {
                field: "battery.state_of_charge",
                value: state_of_charge,
                rule: "lie in [0, 1]",
            });
        }
        Ok(BatteryState { energy: state_of_charge * self.capacity })
    }

    /// State of charge of `state`, in [0, 1].
    #[must_use]
    pub fn state_of_charge(&self, state: BatteryState) -> f64 {
        state.energy / self.capacity
    }

    /// Covers a `shortfall` (W, held constant over the step) for a step of `dt` (s), exactly:
    /// it gives `min(shortfall, max_discharge_power)` until its energy runs out, at the
    /// instant `energy / power`, and nothing after.
    ///
    /// ```
    /// use tmav_power::Battery;
    /// let battery = Battery::new(100.0, 50.0)?;
    /// let step = battery.discharge(battery.full(), 80.0, 3.0);
    /// // 50 W for 2 s empties it; the 30 W beyond the limit and everything after go unmet.
    /// assert_eq!(step.empty_after, Some(2.0));
    /// assert!((step.energy_supplied - 100.0).abs() < 1e-12 && (step.unmet_energy - 140.0).abs() < 1e-12);
    /// # Ok::<(), tmav_power::PowerError>(())
    /// ```
    #[must_use]
    pub fn discharge(&self, state: BatteryState, shortfall: f64, dt: f64) -> BatteryStep {
        debug_assert!(dt > 0.0);
        let wanted = shortfall.max(0.0);
        let power = wanted.min(self.max_discharge_power);
        let energy = state.energy.clamp(0.0, self.capacity);
        let (energy_supplied, empty_after) =
            if power * dt <= energy { (power * dt, None) } else { (energy, Some(energy / power)) };
        BatteryStep {
            energy_supplied,
            mean_power: energy_supplied / dt,
            unmet_energy: wanted * dt - energy_supplied,
            empty_after,
            next: BatteryState { energy: energy - energy_supplied },
        }
    }
}
