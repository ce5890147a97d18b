//! Why an airframe was refused.

use glam::DVec3;

/// Why a set of rotors cannot produce every combination of thrust and body torque.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum RankDeficiency {
    /// Fewer than four rotors cannot set four independent quantities.
    TooFewRotors {
        /// How many there are.
        count: usize,
    },
    /// Every hub lies on one line and every thrust axis is parallel: no torque about that line.
    AllOnALine,
    /// Every rotor spins the same way with parallel axes and equal `kQ/kT`: the yaw torque is
    /// tied to the thrust.
    AllSpinTheSameWay,
    /// Some other dependency among the rows `[thrust, tau_x, tau_y, tau_z]`; `hadamard_ratio` is
    /// `det(B B^T) / prod(diag(B B^T))`, 1 for independent orthogonal rows, 0 for dependent ones.
    Dependent {
        /// The ratio measured.
        hadamard_ratio: f64,
    },
}

impl std::fmt::Display for RankDeficiency {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RankDeficiency::TooFewRotors { count } => {
                write!(
                    f,
                    "{count} rotors cannot set thrust and three torques independently (need at least 4)"
                )
            }
            RankDeficiency::AllOnALine => write!(
                f,
                "all rotors lie on one line with parallel thrust axes, so none produces a torque about that line"
            ),
            RankDeficiency::AllSpinTheSameWay => write!(
                f,
                "all rotors spin the same way with parallel axes and equal kQ/kT, so the yaw torque cannot be set apart from the thrust"
            ),
            RankDeficiency::Dependent { hadamard_ratio } => write!(
                f,
                "the rows [thrust, tau_x, tau_y, tau_z] of the effectiveness matrix are dependent (det(B B^T)/prod diag = {hadamard_ratio:e})"
            ),
        }
    }
}

/// An airframe or rotor parameter broke a rule. Rotor `index` is 0-based (rotor `index + 1` in
/// D15's numbering, which the messages use).
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum AirframeError {
    /// An airframe needs rotors.
    NoRotors,
    /// A rotor's motor time constant is above [`crate::MAX_MOTOR_TIME_CONSTANT`].
    SlowMotor {
        /// The rotor, 0-based.
        index: usize,
        /// `motor.time_constant_up` or `motor.time_constant_down`.
        field: &'static str,
        /// Its value, s.
        value: f64,
    },
    /// A rotor's `field` must be positive and finite.
    NotPositive {
        /// 0-based rotor index.
        index: usize,
        /// The field's name.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// A rotor's `field` must be finite and not negative.
    Negative {
        /// 0-based rotor index.
        index: usize,
        /// The field's name.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// A rotor's speed range is empty: `speed_min` must be below `speed_max`.
    SpeedRange {
        /// 0-based rotor index.
        index: usize,
        /// `speed_min`, rad/s.
        speed_min: f64,
        /// `speed_max`, rad/s.
        speed_max: f64,
    },
    /// A rotor's hub position is not finite.
    Position {
        /// 0-based rotor index.
        index: usize,
        /// The position given.
        position: DVec3,
    },
    /// A rotor's thrust axis is not a finite unit vector (within 1e-9).
    ThrustAxis {
        /// 0-based rotor index.
        index: usize,
        /// The axis given.
        axis: DVec3,
    },
    /// The rotors' thrust axes cancel, so the airframe has no thrust direction.
    NoThrustDirection,
    /// The rotors cannot produce some combination of thrust and torque.
    RankDeficient(RankDeficiency),
    /// A layout's arm length must be positive and finite, m.
    ArmLength(f64),
    /// A coaxial layout's rotor separation must be finite and not negative, m.
    RotorSeparation(f64),
    /// A coaxial layout's lower-rotor efficiency must lie in `(0, 1]`.
    LowerRotorEfficiency(f64),
    /// A rotor effectiveness must lie in `[0, 1]`.
    Effectiveness {
        /// The value given.
        value: f64,
    },
}

impl std::fmt::Display for AirframeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AirframeError::NoRotors => write!(f, "an airframe needs at least one rotor"),
            AirframeError::SlowMotor { index, field, value } => write!(
                f,
                "rotor {}: {field} must be at most {:e} s (tmav_multirotor::MAX_MOTOR_TIME_CONSTANT), got {value:e} s",
                index + 1,
                crate::MAX_MOTOR_TIME_CONSTANT
            ),
            AirframeError::NotPositive { index, field, value } => {
                write!(f, "rotor {}: {field} must be positive and finite, got {value}", index + 1)
            }
            AirframeError::Negative { index, field, value } => {
                write!(
                    f,
                    "rotor {}: {field} must be finite and not negative, got {value}",
                    index + 1
                )
            }
            AirframeError::SpeedRange { index, speed_min, speed_max } => write!(
                f,
                "rotor {}: speed_min must be below speed_max, got speed_min = {speed_min} rad/s, speed_max = {speed_max} rad/s",
                index + 1
            ),
            AirframeError::Position { index, position } => {
                write!(f, "rotor {}: position_body must be finite, got {position}", index + 1)
            }
            AirframeError::ThrustAxis { index, axis } => write!(
                f,
                "rotor {}: thrust_axis_body must be a unit vector, got {axis} (length {})",
                index + 1,
                axis.length()
            ),
            AirframeError::NoThrustDirection => {
                write!(f, "the rotors' thrust axes cancel: the airframe has no thrust direction")
            }
            AirframeError::RankDeficient(reason) => {
                write!(f, "these rotors cannot control the vehicle: {reason}")
            }
            AirframeError::ArmLength(value) => {
                write!(f, "arm_length must be positive and finite, got {value} m")
            }
            AirframeError::RotorSeparation(value) => {
                write!(f, "rotor_separation must be finite and not negative, got {value} m")
            }
            AirframeError::LowerRotorEfficiency(value) => {
                write!(f, "lower_rotor_efficiency must lie in (0, 1], got {value}")
            }
            AirframeError::Effectiveness { value } => {
                write!(f, "a rotor's effectiveness must lie in [0, 1], got {value}")
            }
        }
    }
}

impl std::error::Error for AirframeError {}
