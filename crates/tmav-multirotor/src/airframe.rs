//! A validated set of rotors: the effectiveness matrix, the wrench of given rotor thrusts (D15),
//! rotor drag, and the motors of all rotors advanced together.

use glam::{DMat4, DQuat, DVec3, DVec4};

use crate::Wrench;
use crate::airframe_error::{AirframeError, RankDeficiency};
use crate::rotor::{Rotor, RotorCondition, RotorDrag, RotorProperties};

/// Force and torque the rotors exert on the body, about the centre of mass, in body axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotorWrench {
    /// Total force, body axes, N.
    pub force_body: DVec3,
    /// Total torque about the centre of mass, body axes, N m.
    pub torque_body: DVec3,
}

impl RotorWrench {
    /// Nothing acting.
    pub const ZERO: Self = Self { force_body: DVec3::ZERO, torque_body: DVec3::ZERO };

    /// The rigid body's [`Wrench`] for a body at `attitude` whose thrust axis (the one
    /// `RigidBodyParams` was built with) is `thrust_axis_body`: the force's component along that
    /// axis is the `thrust`, the rest (from tilted rotors or rotor drag) is rotated into the
    /// inertial frame and added to `external_force_world`.
    ///
    /// ```
    /// use tmav_multirotor::glam::{DQuat, DVec3};
    /// use tmav_multirotor::RotorWrench;
    /// let rotors = RotorWrench { force_body: DVec3::new(0.5, 0.0, 20.0), torque_body: DVec3::X };
    /// let wrench = rotors.to_wrench(DQuat::IDENTITY, DVec3::Z, DVec3::new(0.0, 0.0, -3.0));
    /// assert_eq!(wrench.thrust, 20.0);
    /// assert_eq!(wrench.force_world, DVec3::new(0.5, 0.0, -3.0));
    /// assert_eq!(wrench.torque_body, DVec3::X);
    /// ```
    #[must_use]
    #[inline]
    pub fn to_wrench(
        &self,
        attitude: DQuat,
        thrust_axis_body: DVec3,
        external_force_world: DVec3,
    ) -> Wrench {
        let thrust = self.force_body.dot(thrust_axis_body);
        let off_axis_body = self.force_body - thrust * thrust_axis_body;
        Wrench {
            thrust,
            torque_body: self.torque_body,
            force_world: external_force_world + attitude * off_axis_body,
        }
    }
}

impl std::ops::Add for RotorWrench {
    type Output = Self;
    fn add(self, other: Self) -> Self {
        Self {
            force_body: self.force_body + other.force_body,
            torque_body: self.torque_body + other.torque_body,
        }
    }
}

/// A validated rotor set with its effectiveness matrix.
///
/// Column `k` of the effectiveness matrix is what one newton of rotor `k`'s thrust adds to
/// `[f, tau_x, tau_y, tau_z]`: `f` the force along the airframe's thrust axis
/// ([`Airframe::thrust_axis_body`], body Z for untilted rotors) and `tau` the body torque
/// `p_k x a_k - s_k (kQ/kT) a_k` (D15). The full force of rotor `k` is `T_k a_k`
/// (`rotors()[k].thrust_axis_body`), which has parts off the thrust axis when rotors are tilted.
///
/// Validation refuses rotor sets whose matrix has rank below 4 (they cannot set thrust and all
/// three torques independently), with the reason.
///
/// ```
/// use tmav_multirotor::glam::DVec3;
/// use tmav_multirotor::*;
/// let properties = RotorProperties {
///     thrust_coefficient: 5.57e-6, torque_coefficient: 1.36e-7, speed_min: 212.0, speed_max: 948.0,
///     motor: MotorLag { time_constant_up: 0.02, time_constant_down: 0.04 }, drag: RotorDrag::None,
/// };
/// let airframe = Airframe::octo_x(0.30, &properties)?;
/// // Equal thrusts: the torques of the symmetric layout cancel.
/// let wrench = airframe.wrench(&[2.6; 8]);
/// assert!((wrench.force_body - DVec3::new(0.0, 0.0, 20.8)).length() < 1e-12);
/// assert!(wrench.torque_body.length() < 1e-12);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Airframe {
    rotors: Vec<Rotor>,
    thrust_axis_body: DVec3,
    effectiveness: Vec<[f64; 4]>,
    torque_per_thrust: Vec<DVec3>,
}

/// Below this `det(B B^T) / prod(diag(B B^T))` the effectiveness matrix counts as rank-deficient.
/// Dependent rows give rounding-level values (1e-16); any airframe a person would fly is far above.
const HADAMARD_RATIO_MIN: f64 = 1e-10;

impl Airframe {
    /// Validates every rotor (positive coefficients, `0 <= w_min < w_max`, positive time
    /// or zero (lag-free) time constants, non-negative drag, finite positions, unit axes) and the set (a thrust
    /// direction, rank 4).
    pub fn new(rotors: Vec<Rotor>) -> Result<Self, AirframeError> {
        if rotors.is_empty() {
            return Err(AirframeError::NoRotors);
        }
        for (index, rotor) in rotors.iter().enumerate() {
            validate_rotor(index, rotor)?;
        }
        let axis_sum: DVec3 = rotors.iter().map(|r| r.thrust_axis_body).sum();
        if axis_sum.length() <= 1e-9 * rotors.len() as f64 {
            return Err(AirframeError::NoThrustDirection);
        }
        let thrust_axis_body = axis_sum.normalize();
        let torque_per_thrust: Vec<DVec3> = rotors
            .iter()
            .map(|r| {
                r.position_body.cross(r.thrust_axis_body)
                    - r.spin.sign() * r.properties.torque_per_thrust() * r.thrust_axis_body
            })
            .collect();
        let effectiveness: Vec<[f64; 4]> = rotors
            .iter()
            .zip(&torque_per_thrust)
            .map(|(r, tau)| [r.thrust_axis_body.dot(thrust_axis_body), tau.x, tau.y, tau.z])
            .collect();
        let ratio = hadamard_ratio(&effectiveness);
        // A NaN ratio (non-finite entries cannot reach here, but be safe) counts as deficient.
        if ratio.is_nan() || ratio < HADAMARD_RATIO_MIN {
            return Err(AirframeError::RankDeficient(diagnose(&rotors, ratio)));
        }
        Ok(Self { rotors, thrust_axis_body, effectiveness, torque_per_thrust })
    }

    /// The rotors, in D15's order (rotor `k` at index `k - 1`).
    #[must_use]
    pub fn rotors(&self) -> &[Rotor] {
        &self.rotors
    }

    /// How many rotors.
    #[must_use]
    pub fn rotor_count(&self) -> usize {
        self.rotors.len()
    }

    /// Unit direction of the total thrust at equal rotor thrusts (`sum a_k`, normalised), body axes.
    #[must_use]
    pub fn thrust_axis_body(&self) -> DVec3 {
        self.thrust_axis_body
    }

    /// The effectiveness matrix, one column `[f, tau_x, tau_y, tau_z]` per rotor, per newton of
    /// that rotor's thrust (see the type's docs).
    #[must_use]
    pub fn effectiveness(&self) -> &[[f64; 4]] {
        &self.effectiveness
    }

    /// `p_k x a_k - s_k (kQ/kT) a_k` per rotor: body torque per newton of thrust, N m/N.
    #[must_use]
    pub fn torque_per_thrust(&self) -> &[DVec3] {
        &self.torque_per_thrust
    }

    /// The wrench of the rotor thrusts `thrusts` (N, actual, one per rotor), summed rotor by
    /// rotor as D15 writes it: `f = sum T_k a_k`, `tau = sum (p_k x T_k a_k - s_k (kQ/kT) T_k a_k)`.
    ///
    /// # Panics
    /// In debug builds, if `thrusts` does not have one entry per rotor.
    #[must_use]
    #[inline]
    pub fn wrench(&self, thrusts: &[f64]) -> RotorWrench {
        debug_assert_eq!(thrusts.len(), self.rotors.len(), "one thrust per rotor");
        // The torque per newton, `p_k x a_k - s_k (kQ/kT) a_k`, is the same at every call: from
        // the table built with the airframe (it runs at every integrator stage).
        let mut total = RotorWrench::ZERO;
        for ((rotor, torque), &thrust) in
            self.rotors.iter().zip(&self.torque_per_thrust).zip(thrusts)
        {
            total.force_body += thrust * rotor.thrust_axis_body;
            total.torque_body += thrust * *torque;
        }
        total
    }

    /// The actual thrust of each rotor, `eta_k kT w_k^2`, into `thrusts`.
    ///
    /// # Panics
    /// In debug builds, if a slice does not have one entry per rotor.
    pub fn rotor_thrusts(
        &self,
        conditions: &[RotorCondition],
        speeds: &[f64],
        thrusts: &mut [f64],
    ) {
        self.check_lengths(&[conditions.len(), speeds.len(), thrusts.len()]);
        for (((rotor, condition), &speed), thrust) in
            self.rotors.iter().zip(conditions).zip(speeds).zip(thrusts.iter_mut())
        {
            *thrust = condition.effectiveness() * rotor.properties.thrust(speed);
        }
    }

    /// The rotor drag of every rotor with [`RotorDrag::Linear`]: at hub `k`, `F_k = -eta_k c_k w_k
    /// v_perp,k`, where `v_perp,k` is the hub's velocity through the air in its rotor plane,
    /// `v_hub - v_air = omega x p_k - air_velocity_body` minus its component along `a_k`; the force
    /// acts at the hub, so it adds the torque `p_k x F_k`.
    ///
    /// `air_velocity_body` is the air's velocity relative to the centre of mass, in body axes
    /// (`R^T (v_wind - v)`); `rate_body` the body rate.
    ///
    /// # Panics
    /// In debug builds, if a slice does not have one entry per rotor.
    #[must_use]
    pub fn rotor_drag(
        &self,
        conditions: &[RotorCondition],
        speeds: &[f64],
        air_velocity_body: DVec3,
        rate_body: DVec3,
    ) -> RotorWrench {
        self.check_lengths(&[conditions.len(), speeds.len()]);
        let mut total = RotorWrench::ZERO;
        for ((rotor, condition), &speed) in self.rotors.iter().zip(conditions).zip(speeds) {
            let RotorDrag::Linear { coefficient } = rotor.properties.drag else { continue };
            let axis = rotor.thrust_axis_body;
            let hub_through_air = rate_body.cross(rotor.position_body) - air_velocity_body;
            let in_plane = hub_through_air - hub_through_air.dot(axis) * axis;
            let force = -condition.effectiveness() * coefficient * speed.abs() * in_plane;
            total.force_body += force;
            total.torque_body += rotor.position_body.cross(force);
        }
        total
    }

    /// Advances every motor exactly over `elapsed` seconds under the held speed commands
    /// `commands` (rad/s), with [`RotorProperties::speed_after`]; a stuck rotor keeps its speed.
    /// This is the update a loop under the zero-order hold (D14) should use, also at each RK4
    /// stage's time offset (see the crate docs).
    ///
    /// # Panics
    /// In debug builds, if a slice does not have one entry per rotor.
    pub fn advance_motors(
        &self,
        conditions: &[RotorCondition],
        speeds: &mut [f64],
        commands: &[f64],
        elapsed: f64,
    ) {
        self.check_lengths(&[conditions.len(), speeds.len(), commands.len()]);
        for (((rotor, condition), speed), &command) in
            self.rotors.iter().zip(conditions).zip(speeds.iter_mut()).zip(commands)
        {
            if !condition.is_stuck() {
                *speed = rotor.properties.speed_after(*speed, command, elapsed);
            }
        }
    }

    /// Every motor's `w_dot` (rad/s^2) into `rates`, with [`RotorProperties::speed_rate`]; zero
    /// for a stuck rotor. For loops that integrate the speeds inside their RK4 state.
    ///
    /// # Panics
    /// In debug builds, if a slice does not have one entry per rotor.
    pub fn motor_rates(
        &self,
        conditions: &[RotorCondition],
        speeds: &[f64],
        commands: &[f64],
        rates: &mut [f64],
    ) {
        self.check_lengths(&[conditions.len(), speeds.len(), commands.len(), rates.len()]);
        for ((((rotor, condition), &speed), &command), rate) in
            self.rotors.iter().zip(conditions).zip(speeds).zip(commands).zip(rates.iter_mut())
        {
            *rate = if condition.is_stuck() {
                0.0
            } else {
                rotor.properties.speed_rate(speed, command)
            };
        }
    }

    fn check_lengths(&self, lengths: &[usize]) {
        debug_assert!(
            lengths.iter().all(|&n| n == self.rotors.len()),
            "one entry per rotor ({}), got {lengths:?}",
            self.rotors.len()
        );
    }
}

fn validate_rotor(index: usize, rotor: &Rotor) -> Result<(), AirframeError> {
    if !rotor.position_body.is_finite() {
        return Err(AirframeError::Position { index, position: rotor.position_body });
    }
    let axis = rotor.thrust_axis_body;
    if !(axis.is_finite() && (axis.length() - 1.0).abs() <= 1e-9) {
        return Err(AirframeError::ThrustAxis { index, axis });
    }
    validate_properties(index, &rotor.properties)
}

fn validate_properties(index: usize, p: &RotorProperties) -> Result<(), AirframeError> {
    let positive = |field, value: f64| {
        if value.is_finite() && value > 0.0 {
            Ok(())
        } else {
            Err(AirframeError::NotPositive { index, field, value })
        }
    };
    positive("thrust_coefficient", p.thrust_coefficient)?;
    positive("torque_coefficient", p.torque_coefficient)?;
    for (field, value) in [
        ("motor.time_constant_up", p.motor.time_constant_up),
        ("motor.time_constant_down", p.motor.time_constant_down),
    ] {
        if !(value.is_finite() && value >= 0.0) {
            return Err(AirframeError::Negative { index, field, value });
        }
        if value > crate::MAX_MOTOR_TIME_CONSTANT {
            return Err(AirframeError::SlowMotor { index, field, value });
        }
    }
    if !(p.speed_min.is_finite() && p.speed_min >= 0.0) {
        return Err(AirframeError::Negative { index, field: "speed_min", value: p.speed_min });
    }
    if !(p.speed_max.is_finite() && p.speed_max > p.speed_min) {
        return Err(AirframeError::SpeedRange {
            index,
            speed_min: p.speed_min,
            speed_max: p.speed_max,
        });
    }
    if let RotorDrag::Linear { coefficient } = p.drag
        && !(coefficient.is_finite() && coefficient >= 0.0)
    {
        return Err(AirframeError::Negative {
            index,
            field: "drag.coefficient",
            value: coefficient,
        });
    }
    Ok(())
}

/// `det(G) / prod(diag(G))` for `G = B B^T`: invariant to scaling the rows (thrust in N, torques in
/// N m), 1 for orthogonal rows and 0 for dependent ones (Hadamard's inequality).
fn hadamard_ratio(columns: &[[f64; 4]]) -> f64 {
    let mut gram = DMat4::ZERO;
    for column in columns {
        let b = DVec4::from_array(*column);
        gram += DMat4::from_cols(b * b.x, b * b.y, b * b.z, b * b.w);
    }
    let diagonal = [gram.x_axis.x, gram.y_axis.y, gram.z_axis.z, gram.w_axis.w];
    let product: f64 = diagonal.iter().product();
    if product > 0.0 { gram.determinant() / product } else { 0.0 }
}

fn diagnose(rotors: &[Rotor], hadamard_ratio: f64) -> RankDeficiency {
    if rotors.len() < 4 {
        return RankDeficiency::TooFewRotors { count: rotors.len() };
    }
    let first_axis = rotors[0].thrust_axis_body;
    let axes_parallel =
        rotors.iter().all(|r| r.thrust_axis_body.cross(first_axis).length() <= 1e-9);
    if axes_parallel && hubs_on_a_line(rotors) {
        return RankDeficiency::AllOnALine;
    }
    let first_spin = rotors[0].spin;
    if axes_parallel && rotors.iter().all(|r| r.spin == first_spin) {
        return RankDeficiency::AllSpinTheSameWay;
    }
    RankDeficiency::Dependent { hadamard_ratio }
}

fn hubs_on_a_line(rotors: &[Rotor]) -> bool {
    let origin = rotors[0].position_body;
    let farthest = rotors
        .iter()
        .map(|r| r.position_body - origin)
        .max_by(|a, b| a.length_squared().total_cmp(&b.length_squared()))
        .unwrap_or(DVec3::ZERO);
    let scale = farthest.length();
    if scale == 0.0 {
        return true;
    }
    let direction = farthest / scale;
    rotors.iter().all(|r| (r.position_body - origin).cross(direction).length() <= 1e-9 * scale)
}
