//! Why a power model was refused.

/// A power parameter broke a rule. Every variant names the field by its path in the power
/// configuration (`converter.efficiency`, `conductors.cross_section`), the value and the rule.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum PowerError {
    /// `field` must be a positive finite number.
    NotPositive {
        /// The field's path.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// `field` must be a finite number no less than zero.
    Negative {
        /// The field's path.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// `field` is outside its range.
    OutOfRange {
        /// The field's path.
        field: &'static str,
        /// Its value.
        value: f64,
        /// The rule it breaks, completing "must ...".
        rule: &'static str,
    },
    /// The converter's minimum input voltage is above the supply voltage: the tether could
    /// never deliver anything.
    MinimumInputAboveSupply {
        /// `converter.min_input_voltage`, V.
        min_input_voltage: f64,
        /// `supply_voltage`, V.
        supply_voltage: f64,
    },
    /// `field` is above its physical bound (the `tmav_power::MAX_*` constant named `bound`).
    AboveBound {
        /// The field's path.
        field: &'static str,
        /// Its value.
        value: f64,
        /// The bound, in `unit`.
        limit: f64,
        /// The unit of the value and the bound.
        unit: &'static str,
        /// The constant's name, as in `MAX_VOLTAGE`.
        bound: &'static str,
    },
    /// Two lists that must be as long as each other are not.
    CountMismatch {
        /// The field's path.
        field: &'static str,
        /// Entries expected.
        expected: usize,
        /// Entries given.
        got: usize,
    },
}

impl std::fmt::Display for PowerError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PowerError::NotPositive { field, value } => {
                write!(f, "{field} must be positive and finite, got {value}")
            }
            PowerError::Negative { field, value } => {
                write!(f, "{field} must be finite and not negative, got {value}")
            }
            PowerError::OutOfRange { field, value, rule } => {
                write!(f, "{field} must {rule}, got {value}")
            }
            PowerError::MinimumInputAboveSupply { min_input_voltage, supply_voltage } => write!(
                f,
                "converter.min_input_voltage must not exceed supply_voltage, got {min_input_voltage} V > {supply_voltage} V"
            ),
            PowerError::AboveBound { field, value, limit, unit, bound } => write!(
                f,
                "{field} must be at most {limit:e} {unit} (tmav_power::{bound}), got {value:e} {unit}"
            ),
            PowerError::CountMismatch { field, expected, got } => {
                write!(f, "{field} must have {expected} entries, got {got}")
            }
        }
    }
}

impl std::error::Error for PowerError {}

pub(crate) fn positive(field: &'static str, value: f64) -> Result<(), PowerError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(PowerError::NotPositive { field, value })
    }
}

pub(crate) fn non_negative(field: &'static str, value: f64) -> Result<(), PowerError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(PowerError::Negative { field, value })
    }
}

/// `value` in `(0, 1]`: an efficiency or a figure of merit.
pub(crate) fn fraction(field: &'static str, value: f64) -> Result<(), PowerError> {
    if value > 0.0 && value <= 1.0 {
        Ok(())
    } else {
        Err(PowerError::OutOfRange { field, value, rule: "lie in (0, 1]" })
    }
}
