//! Why a run stopped before its end.

use crate::readable::Readable;

/// A run stopped before its end: when, and which state or command.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum RunError {
    /// A state became non-finite or left its admissible range.
    Diverged {
        /// Simulated time at which it was detected, s.
        time: f64,
        /// The state's name (`vehicle.velocity.z`, `tether.length`).
        state: &'static str,
        /// Its value.
        value: f64,
        /// Why that value is refused.
        reason: &'static str,
    },
    /// The lumped-mass tether refused a step: a segment passed the strain limit (the tether
    /// would break, or the step diverged) or the vehicle flew out of its reach.
    Tether {
        /// Simulated time at the step's start, s.
        time: f64,
        /// What the tether model reported.
        error: tmav_tether::lumped::LumpedError,
    },
    /// A controller returned a command the plant cannot apply: not a finite number, a
    /// direction that is not a unit vector, or at a level the plant does not take.
    Command {
        /// Simulated time of the step, s.
        time: f64,
        /// The command's name (`thrust`, `normal.x`, `reel_in_speed`, `flight`).
        name: &'static str,
        /// Its value, when the rule is about a number.
        value: Option<f64>,
        /// The rule it broke.
        rule: String,
    },
    /// A controller panicked; the run stopped at that step.
    ControllerPanicked {
        /// Simulated time of the step, s.
        time: f64,
        /// The panic's message.
        message: String,
    },
}

impl std::fmt::Display for RunError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RunError::Diverged { time, state, value, reason } => {
                let value = Readable(*value);
                write!(f, "simulation diverged at t = {time} s: state {state} = {value} ({reason})")
            }
            RunError::Tether { time, error } => {
                write!(f, "the lumped-mass tether stopped the run at t = {time} s: {error}")
            }
            RunError::Command { time, name, value: Some(value), rule } => {
                let value = Readable(*value);
                write!(f, "controller returned {name} = {value} at t = {time:.3} s ({rule})")
            }
            RunError::Command { time, name, value: None, rule } => {
                write!(f, "controller's command at t = {time:.3} s: {name}: {rule}")
            }
            RunError::ControllerPanicked { time, message } => {
                write!(f, "the controller panicked at t = {time:.3} s: {message}")
            }
        }
    }
}

impl std::error::Error for RunError {}

#[cfg(test)]
mod tests {
    use super::RunError;

    /// A diverged state of 1e300 prints as `-1e300`, not 301 digits; ordinary values and
    /// NaN print as before.
    #[test]
    fn huge_values_print_in_scientific_form() {
        let diverged = |value| RunError::Diverged {
            time: 2.5,
            state: "tether.length",
            value,
            reason: "must stay finite",
        };
        assert_eq!(
            diverged(-1e300).to_string(),
            "simulation diverged at t = 2.5 s: state tether.length = -1e300 (must stay finite)"
        );
        assert!(diverged(12.75).to_string().contains("= 12.75 ("));
        assert!(diverged(0.0).to_string().contains("= 0 ("));
        assert!(diverged(f64::NAN).to_string().contains("= NaN ("));
        assert!(diverged(3e-9).to_string().contains("= 3e-9 ("));
        let command = RunError::Command {
            time: 1.0,
            name: "reel_in_speed",
            value: Some(2.5e17),
            rule: "must be within the winch's range".to_owned(),
        };
        assert!(command.to_string().starts_with("controller returned reel_in_speed = 2.5e17 at"));
    }
}
