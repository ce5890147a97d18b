//! One rotor: where it sits and which way it pushes and turns (D15), its thrust and drag-torque
//! coefficients, its first-order motor (D17), an optional rotor-drag term, and its failure modes.

use glam::DVec3;

/// The slowest motor, s: a first-order lag of 1000 s is ten thousand times a real motor's
/// 0.02-0.1 s, and would not reach its command within any flight.
pub const MAX_MOTOR_TIME_CONSTANT: f64 = 1e3;

/// Which way a rotor turns, seen from above (looking down body -Z in the FLU body frame).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Spin {
    /// Counter-clockwise from above, `s = +1`. Its drag torque yaws the body clockwise.
    CounterClockwise,
    /// Clockwise from above, `s = -1`. Its drag torque yaws the body counter-clockwise.
    Clockwise,
}

impl Spin {
    /// `s_k` of D15: `+1` counter-clockwise, `-1` clockwise.
    ///
    /// ```
    /// use tmav_multirotor::Spin;
    /// assert_eq!(Spin::CounterClockwise.sign(), 1.0);
    /// assert_eq!(Spin::Clockwise.opposite(), Spin::CounterClockwise);
    /// ```
    #[must_use]
    pub fn sign(self) -> f64 {
        match self {
            Spin::CounterClockwise => 1.0,
            Spin::Clockwise => -1.0,
        }
    }

    /// The other direction.
    #[must_use]
    pub fn opposite(self) -> Self {
        match self {
            Spin::CounterClockwise => Spin::Clockwise,
            Spin::Clockwise => Spin::CounterClockwise,
        }
    }
}

/// First-order motor lag in rotor speed (D17): `w_dot = (w_cmd - w) / tau`, with `tau` the
/// spin-up constant while the command is above the speed and the spin-down constant below it
/// (an ESC without active braking slows a rotor more slowly than it speeds it up). A time
/// constant of zero is a lag-free motor: the speed is the command at once (the paper's limit
/// case of ideal rotors).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotorLag {
    /// Time constant while speeding up, s (not negative; zero: no lag).
    pub time_constant_up: f64,
    /// Time constant while slowing down, s (not negative; zero: no lag).
    pub time_constant_down: f64,
}

/// The rotor's in-plane drag (the "H-force").
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RotorDrag {
    /// No rotor drag (the paper's model).
    None,
    /// `F = -c w v_perp` at the hub: proportional to the rotor speed `w` and opposite to the
    /// hub's velocity through the air in the rotor plane, `v_perp` (Martin and Salaün, "The true
    /// role of accelerometer feedback in quadrotor control", ICRA 2010; the form used by RotorS'
    /// and PX4's Gazebo motor model and by RotorPy).
    Linear {
        /// `c`, N per (m/s) per (rad/s), not negative.
        coefficient: f64,
    },
}

/// What makes a rotor a rotor, apart from where it sits: coefficients, speed range, motor, drag.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotorProperties {
    /// `kT` in `T = kT w^2`, N/(rad/s)^2 (positive).
    pub thrust_coefficient: f64,
    /// `kQ` in `Q = kQ w^2`, N m/(rad/s)^2 (positive).
    pub torque_coefficient: f64,
    /// Lowest speed the motor holds while armed (idle), rad/s (not negative).
    pub speed_min: f64,
    /// Highest speed, rad/s (above `speed_min`).
    pub speed_max: f64,
    /// The motor's lag.
    pub motor: MotorLag,
    /// The rotor drag term.
    pub drag: RotorDrag,
}

impl RotorProperties {
    /// `T = kT w^2`, N, at the speed `speed` (rad/s).
    #[must_use]
    #[inline]
    pub fn thrust(&self, speed: f64) -> f64 {
        self.thrust_coefficient * speed * speed
    }

    /// `kQ / kT`, m: the drag torque per newton of thrust.
    #[must_use]
    #[inline]
    pub fn torque_per_thrust(&self) -> f64 {
        self.torque_coefficient / self.thrust_coefficient
    }

    /// `[kT w_min^2, kT w_max^2]`, N: the thrusts a healthy rotor can hold.
    #[must_use]
    pub fn thrust_range(&self) -> [f64; 2] {
        [self.thrust(self.speed_min), self.thrust(self.speed_max)]
    }

    /// The speed (rad/s) whose thrust is `thrust` (N), within `[w_min, w_max]`: what to command
    /// the motor for a thrust an allocator asked for. A non-finite or negative thrust gives `w_min`.
    ///
    /// ```
    /// # use tmav_multirotor::*;
    /// let rotor = RotorProperties {
    ///     thrust_coefficient: 1e-5, torque_coefficient: 2e-7, speed_min: 100.0, speed_max: 1000.0,
    ///     motor: MotorLag { time_constant_up: 0.02, time_constant_down: 0.04 }, drag: RotorDrag::None,
    /// };
    /// assert!((rotor.speed_for_thrust(2.5) - 500.0).abs() < 1e-9);
    /// assert_eq!(rotor.speed_for_thrust(50.0), 1000.0);
    /// ```
    #[must_use]
    #[inline]
    pub fn speed_for_thrust(&self, thrust: f64) -> f64 {
        let speed = (thrust.max(0.0) / self.thrust_coefficient).sqrt();
        // NaN fails both comparisons of `clamp`'s contract, so it is mapped explicitly.
        if speed.is_nan() { self.speed_min } else { self.clamp_speed(speed) }
    }

    /// `speed` within `[w_min, w_max]`.
    #[must_use]
    #[inline]
    pub fn clamp_speed(&self, speed: f64) -> f64 {
        speed.clamp(self.speed_min, self.speed_max)
    }

    fn time_constant(&self, speed: f64, command: f64) -> f64 {
        if command >= speed { self.motor.time_constant_up } else { self.motor.time_constant_down }
    }

    /// The motor's `w_dot` (rad/s^2) at speed `speed` under the command `command` (both clamped to
    /// `[w_min, w_max]` first), for a loop that integrates the speed in its RK4 state. It is
    /// continuous in `speed` (both branches vanish at `speed = command`), so RK4 keeps its order.
    /// A lag-free motor has no rate to integrate (its speed is set, [`Self::speed_after`]): 0.
    #[must_use]
    #[inline]
    pub fn speed_rate(&self, speed: f64, command: f64) -> f64 {
        let speed = self.clamp_speed(speed);
        let command = self.clamp_speed(command);
        let tau = self.time_constant(speed, command);
        if tau == 0.0 { 0.0 } else { (command - speed) / tau }
    }

    /// The speed after `elapsed` seconds under a command held constant, exactly:
    /// `w(t) = w_cmd + (w0 - w_cmd) exp(-t / tau)`. The exponential never crosses the command, so
    /// one time constant holds over the whole interval; starting in `[w_min, w_max]` with a
    /// clamped command, the speed stays in it.
    ///
    /// ```
    /// # use tmav_multirotor::*;
    /// let rotor = RotorProperties {
    ///     thrust_coefficient: 1e-5, torque_coefficient: 2e-7, speed_min: 100.0, speed_max: 1000.0,
    ///     motor: MotorLag { time_constant_up: 0.02, time_constant_down: 0.04 }, drag: RotorDrag::None,
    /// };
    /// // One spin-up time constant covers 1 - 1/e of the way.
    /// let speed = rotor.speed_after(400.0, 600.0, 0.02);
    /// assert!((speed - (600.0 - 200.0 / std::f64::consts::E)).abs() < 1e-9);
    /// ```
    #[must_use]
    #[inline]
    pub fn speed_after(&self, speed: f64, command: f64, elapsed: f64) -> f64 {
        let speed = self.clamp_speed(speed);
        let command = self.clamp_speed(command);
        let tau = self.time_constant(speed, command);
        if tau == 0.0 {
            // Lag-free: at the command from the moment it is given.
            return command;
        }
        let decay = (-elapsed / tau).exp();
        command + (speed - command) * decay
    }
}

/// The decays `exp(-t / tau_up)` and `exp(-t / tau_down)` of a motor over a fixed time `t`
/// (zero for a lag-free motor): a loop with a fixed step computes them once, not every step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotorDecay {
    /// While speeding up.
    pub up: f64,
    /// While slowing down.
    pub down: f64,
}

impl RotorProperties {
    /// The motor's decays over `elapsed` seconds.
    #[must_use]
    pub fn decay(&self, elapsed: f64) -> MotorDecay {
        let factor = |tau: f64| if tau == 0.0 { 0.0 } else { (-elapsed / tau).exp() };
        MotorDecay {
            up: factor(self.motor.time_constant_up),
            down: factor(self.motor.time_constant_down),
        }
    }

    /// As [`Self::speed_after`] over the time `decay` was computed for: the same result, bit
    /// for bit, without the exponential.
    #[must_use]
    #[inline]
    pub fn speed_after_decay(&self, speed: f64, command: f64, decay: &MotorDecay) -> f64 {
        let speed = self.clamp_speed(speed);
        let command = self.clamp_speed(command);
        let (tau, factor) = if command >= speed {
            (self.motor.time_constant_up, decay.up)
        } else {
            (self.motor.time_constant_down, decay.down)
        };
        if tau == 0.0 {
            return command;
        }
        command + (speed - command) * factor
    }
}

/// One rotor of an airframe (D15): placement in the body frame (FLU, origin at the centre of
/// mass), spin, and properties.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rotor {
    /// Hub position `p_k`, body axes, m.
    pub position_body: DVec3,
    /// Unit thrust direction `a_k`, body axes (usually `+Z`).
    pub thrust_axis_body: DVec3,
    /// Spin direction `s_k`.
    pub spin: Spin,
    /// Coefficients, speed range, motor and drag.
    pub properties: RotorProperties,
}

/// The health of one rotor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RotorCondition {
    /// Works as its properties say.
    Nominal,
    /// Thrust, drag torque and rotor drag scaled by `effectiveness` in `[0, 1]` (D17's `eta_k`;
    /// 0 is a rotor that has stopped pushing, e.g. a lost propeller). The motor still follows
    /// its command. Build it with [`RotorCondition::degraded`], which checks the range; a value
    /// outside it is clamped.
    Degraded {
        /// `eta_k`.
        effectiveness: f64,
    },
    /// The motor no longer follows its command: the rotor keeps the speed it had when it stuck
    /// (a seized ESC), with full effectiveness.
    Stuck,
}

impl RotorCondition {
    /// A rotor with effectiveness `effectiveness`, refused unless it lies in `[0, 1]`.
    ///
    /// ```
    /// use tmav_multirotor::RotorCondition;
    /// assert_eq!(RotorCondition::degraded(0.0)?.effectiveness(), 0.0);
    /// assert!(RotorCondition::degraded(1.5).is_err());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn degraded(effectiveness: f64) -> Result<Self, crate::AirframeError> {
        if (0.0..=1.0).contains(&effectiveness) {
            Ok(RotorCondition::Degraded { effectiveness })
        } else {
            Err(crate::AirframeError::Effectiveness { value: effectiveness })
        }
    }

    /// `eta_k`: 1 unless degraded.
    #[must_use]
    #[inline]
    pub fn effectiveness(&self) -> f64 {
        match *self {
            RotorCondition::Nominal | RotorCondition::Stuck => 1.0,
            // A NaN (only reachable by building the variant by hand) means no thrust, not NaN thrust.
            RotorCondition::Degraded { effectiveness } if effectiveness.is_nan() => 0.0,
            RotorCondition::Degraded { effectiveness } => effectiveness.clamp(0.0, 1.0),
        }
    }

    /// Whether the motor ignores its commands.
    #[must_use]
    #[inline]
    pub fn is_stuck(&self) -> bool {
        matches!(self, RotorCondition::Stuck)
    }
}
