//! A tether-aware position law: the saturated PD law written as a desired force, with the
//! measured tether force vector compensated in every axis and an optional integral term.
//!
//! The paper's tethered height law (eq. 26) adds the whole tension to the thrust, although
//! only the vertical part of the tether's pull acts on height, and leaves its horizontal
//! part to the PD law as a steady offset. This law instead asks for a total force
//! `F_d = m (a + g e_z) - F_t`, where `a` is the PD (and integral) acceleration and `F_t` the
//! tether force the caller wants compensated (measured, or its nominal part), and then finds
//! the thrust `f` and the normal `n` that realise `F_d` as well as the bounds allow
//! ([`allocate_force`]). Unsaturated, `f n + F_t = m (a + g e_z)` exactly, so every channel
//! obeys the designed second-order response whatever the tether pulls.

use glam::{DVec2, DVec3};

use crate::error::{ControlError, non_negative, positive};
use crate::position::{PositionGains, PositionLimits};
use crate::saturation::clamp_norm;

/// The integral term of [`ForceVectorController`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum IntegralAction {
    /// A pure PD law.
    None,
    /// `a -= k_i * integral(position error)`, with conditional integration as anti-windup
    /// (a saturated channel only integrates errors that drive it out of saturation) and the
    /// integral's authority bounded by `max_acceleration`.
    Conditional {
        /// `k_i` of the height channel, 1/s^3.
        height_gain: f64,
        /// `k_i` of the two horizontal channels, 1/s^3.
        horizontal_gain: f64,
        /// Largest acceleration the integral term may contribute per axis, m/s^2.
        max_acceleration: f64,
    },
}

/// Everything that configures a [`ForceVectorController`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceVectorConfig {
    /// Vehicle mass the law assumes, kg.
    pub mass: f64,
    /// Gravity the law assumes, m/s^2.
    pub gravity: f64,
    /// `k1..k4`, as in the paper's law.
    pub gains: PositionGains,
    /// Thrust and tilt bounds.
    pub limits: PositionLimits,
    /// The optional integral term.
    pub integral: IntegralAction,
    /// The largest speed towards or away from the anchor the law asks for, m/s (`None`: no
    /// limit). A winch can only pay out and reel in so fast; a vehicle that outruns it snaps
    /// the tether taut.
    pub radial_speed_limit: Option<f64>,
}

/// What the force-vector law measures.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceVectorFeedback {
    /// Position of the centre of mass, inertial, m.
    pub position: DVec3,
    /// Velocity, inertial, m/s.
    pub velocity: DVec3,
    /// The tether force on the vehicle the law compensates, inertial, N (zero in free flight).
    pub tether_force: DVec3,
    /// Unit vector from the anchor towards the vehicle (zero in free flight): the direction
    /// the radial speed limit applies along.
    pub away_from_anchor: DVec3,
    /// The velocity of the desired position, inertial, m/s (zero for a held waypoint; a
    /// [`crate::ReferenceShaper`]'s velocity for a shaped one): fed forward, so the law
    /// damps the velocity error rather than the velocity.
    pub reference_velocity: DVec3,
    /// The acceleration of the desired position, inertial, m/s^2 (zero for a held waypoint; a
    /// reference carried by a moving base): fed forward, added to the acceleration asked for.
    pub reference_acceleration: DVec3,
}

/// Which bound an allocated force hit in the vertical channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VerticalSaturation {
    /// The vertical force was realised.
    None,
    /// More vertical force was asked for than the thrust limit gives.
    Upper,
    /// Less was asked for than the minimum thrust (inside the tilt cone) gives.
    Lower,
}

/// Thrust and normal that realise a desired force within the bounds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceAllocation {
    /// Total thrust `f` in `[fmin, fmax]`, N.
    pub thrust: f64,
    /// Unit rotor normal `n` with tilt `<= phi_max`.
    pub normal: DVec3,
    /// Which vertical bound, if any, was active.
    pub vertical: VerticalSaturation,
    /// Whether the horizontal force was cut back (tilt or thrust limit).
    pub horizontal: bool,
}

/// Height-priority allocation of a desired force `desired` (N) to a thrust and a normal:
/// 1. the vertical thrust `f_z = clamp(F_z, fmin cos(phi_max), fmax)`;
/// 2. the horizontal thrust `h = clamp_norm(F_xy, min(f_z tan(phi_max), sqrt(fmax^2 - f_z^2)))`,
///    the most the tilt and thrust limits leave once height is served;
/// 3. `f = max(|(h, f_z)|, fmin)` along `n = (h, f_z)/|(h, f_z)|`.
///
/// So `fmin <= f <= fmax`, `|n| = 1` and `nz >= cos(phi_max)` for every finite `desired`, and
/// `f n = desired` whenever `desired` lies inside those bounds.
///
/// ```
/// use tmav_control::glam::DVec3;
/// use tmav_control::{PositionLimits, allocate_force};
/// let limits = PositionLimits { thrust_min: 2.0, thrust_max: 40.0, tilt_max: 30f64.to_radians() };
/// let inside = DVec3::new(3.0, -4.0, 20.0);
/// let a = allocate_force(inside, &limits);
/// assert!((a.normal * a.thrust - inside).length() < 1e-12);
/// let sideways = allocate_force(DVec3::new(100.0, 0.0, 20.0), &limits);
/// assert!(sideways.horizontal && (sideways.normal.z - 30f64.to_radians().cos()).abs() < 1e-12);
/// ```
#[must_use]
#[inline]
pub fn allocate_force(desired: DVec3, limits: &PositionLimits) -> ForceAllocation {
    let (sin_tilt, cos_tilt) = limits.tilt_max.sin_cos();
    let floor = limits.thrust_min * cos_tilt;
    let (vertical_thrust, mut vertical) = if desired.z.is_nan() {
        // Only reachable when opposite infinities meet; any bound is then as good as the other.
        (limits.thrust_max, VerticalSaturation::Upper)
    } else if desired.z > limits.thrust_max {
        (limits.thrust_max, VerticalSaturation::Upper)
    } else if desired.z < floor {
        (floor, VerticalSaturation::Lower)
    } else {
        (desired.z, VerticalSaturation::None)
    };
    let by_tilt = vertical_thrust * sin_tilt / cos_tilt;
    let by_thrust =
        (limits.thrust_max * limits.thrust_max - vertical_thrust * vertical_thrust).max(0.0).sqrt();
    let horizontal_limit = by_tilt.min(by_thrust);
    let wanted = DVec2::new(desired.x, desired.y);
    let horizontal_thrust = clamp_norm(wanted, horizontal_limit);
    let horizontal = horizontal_thrust != wanted;
    let force = DVec3::new(horizontal_thrust.x, horizontal_thrust.y, vertical_thrust);
    let magnitude = force.length();
    let normal = force / magnitude;
    let thrust = if magnitude < limits.thrust_min {
        vertical = VerticalSaturation::Lower;
        limits.thrust_min
    } else {
        magnitude.min(limits.thrust_max)
    };
    ForceAllocation { thrust, normal, vertical, horizontal }
}

/// The output of the force-vector law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceVectorCommand {
    /// Total thrust `f` in `[fmin, fmax]`, N.
    pub thrust: f64,
    /// Commanded unit rotor normal `n`, with `acos(nz) <= phi_max`.
    pub normal: DVec3,
    /// The force the thrust was asked for, `m (a + g e_z) - F_t`, N.
    pub desired_force: DVec3,
    /// Which vertical bound was active.
    pub vertical: VerticalSaturation,
    /// Whether the horizontal force was cut back.
    pub horizontal: bool,
}

/// The force-vector position law (see the module docs), with the integral of the position
/// error as an explicit state the caller keeps (updated once per control step by
/// [`ForceVectorController::integral_after`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceVectorController {
    config: ForceVectorConfig,
}

impl ForceVectorController {
    /// Validates the configuration: positive mass, gravity and gains, `0 < fmin < fmax`,
    /// `0 < phi_max < pi/2`, non-negative integral gains and a positive integral authority.
    pub fn new(config: ForceVectorConfig) -> Result<Self, ControlError> {
        crate::position::check_plant_gains_and_limits(
            config.mass,
            config.gravity,
            &config.gains,
            &config.limits,
        )?;
        if let IntegralAction::Conditional { height_gain, horizontal_gain, max_acceleration } =
            config.integral
        {
            non_negative("integral.height_gain", height_gain)?;
            non_negative("integral.horizontal_gain", horizontal_gain)?;
            positive("integral.max_acceleration", max_acceleration)?;
        }
        if let Some(limit) = config.radial_speed_limit {
            positive("radial_speed_limit", limit)?;
        }
        Ok(Self { config })
    }

    /// The validated configuration.
    #[must_use]
    pub fn config(&self) -> &ForceVectorConfig {
        &self.config
    }

    /// The integral gains `[k_i_xy, k_i_xy, k_i_z]` (zero without integral action).
    #[must_use]
    pub fn integral_gains(&self) -> DVec3 {
        match self.config.integral {
            IntegralAction::None => DVec3::ZERO,
            IntegralAction::Conditional { height_gain, horizontal_gain, .. } => {
                DVec3::new(horizontal_gain, horizontal_gain, height_gain)
            }
        }
    }

    /// The acceleration the law asks for: PD on the error plus `-k_i * integral`, m/s^2.
    ///
    /// The PD part is written as a velocity loop, `a = k_d (v_d - v)` per axis with
    /// `v_d = v_ref - (k_p / k_d) e` (`v_ref` the reference's velocity, zero for a held
    /// waypoint); with a radial speed limit the component of `v_d` along the
    /// anchor direction is clamped to `[-limit, limit]` first, so the law never asks to move
    /// towards or away from the anchor faster than the limit, and is the plain PD law
    /// whenever the clamp is inactive.
    #[must_use]
    #[inline]
    pub fn desired_acceleration(
        &self,
        feedback: &ForceVectorFeedback,
        reference: DVec3,
        integral: DVec3,
    ) -> DVec3 {
        let g = self.config.gains;
        let error = feedback.position - reference;
        let v = feedback.velocity;
        let v_ref = feedback.reference_velocity;
        let pd = DVec3::new(
            -g.k3 * error.x - g.k4 * (v.x - v_ref.x),
            -g.k3 * error.y - g.k4 * (v.y - v_ref.y),
            -g.k1 * error.z - g.k2 * (v.z - v_ref.z),
        );
        let damping = DVec3::new(g.k4, g.k4, g.k2);
        let pd = match self.config.radial_speed_limit {
            Some(limit) if feedback.away_from_anchor != DVec3::ZERO => {
                let wanted = v_ref
                    + DVec3::new(
                        -g.k3 / g.k4 * error.x,
                        -g.k3 / g.k4 * error.y,
                        -g.k1 / g.k2 * error.z,
                    );
                let radial = wanted.dot(feedback.away_from_anchor);
                let excess = radial - radial.clamp(-limit, limit);
                if excess == 0.0 {
                    pd
                } else {
                    damping * (wanted - feedback.away_from_anchor * excess - v)
                }
            }
            _ => pd,
        };
        let asked = pd - self.integral_gains() * integral;
        // Adding a zero would turn a -0 into +0: a held reference's results keep their bits.
        if feedback.reference_acceleration == DVec3::ZERO {
            asked
        } else {
            asked + feedback.reference_acceleration
        }
    }

    /// Thrust and normal for the feedback, the desired position `reference` and the current
    /// `integral` of the position error (m s; zero without integral action). For every
    /// finite input `fmin <= f <= fmax`, `|n| = 1` and `nz >= cos(phi_max)`.
    #[must_use]
    #[inline]
    pub fn command(
        &self,
        feedback: &ForceVectorFeedback,
        reference: DVec3,
        integral: DVec3,
    ) -> ForceVectorCommand {
        let c = &self.config;
        let acceleration = self.desired_acceleration(feedback, reference, integral);
        let desired_force =
            (acceleration + DVec3::new(0.0, 0.0, c.gravity)) * c.mass - feedback.tether_force;
        let a = allocate_force(desired_force, &c.limits);
        ForceVectorCommand {
            thrust: a.thrust,
            normal: a.normal,
            desired_force,
            vertical: a.vertical,
            horizontal: a.horizontal,
        }
    }

    /// The integral after one control step of `dt` seconds, given the command computed at
    /// its start. Conditional integration: an unsaturated channel integrates the position
    /// error; a saturated one only when that lowers its demand (the vertical channel at its
    /// upper bound only integrates positive errors, at its lower bound negative ones; the
    /// horizontal pair only errors along the horizontal force it was refused). Each axis is
    /// then clamped so `|k_i * integral| <= max_acceleration`. Without integral action the
    /// integral stays zero.
    #[must_use]
    #[inline]
    pub fn integral_after(
        &self,
        integral: DVec3,
        feedback: &ForceVectorFeedback,
        reference: DVec3,
        command: &ForceVectorCommand,
        dt: f64,
    ) -> DVec3 {
        let IntegralAction::Conditional { height_gain, horizontal_gain, max_acceleration } =
            self.config.integral
        else {
            return DVec3::ZERO;
        };
        let error = feedback.position - reference;
        let mut next = integral;
        let integrate_z = match command.vertical {
            VerticalSaturation::None => true,
            VerticalSaturation::Upper => error.z > 0.0,
            VerticalSaturation::Lower => error.z < 0.0,
        };
        if integrate_z {
            next.z += error.z * dt;
        }
        let force_xy = DVec2::new(command.desired_force.x, command.desired_force.y);
        let error_xy = DVec2::new(error.x, error.y);
        // A positive error lowers the commanded force (a = ... - k_i integral), so errors
        // along the refused force shrink it.
        if !command.horizontal || force_xy.dot(error_xy) > 0.0 {
            next.x += error.x * dt;
            next.y += error.y * dt;
        }
        let bound = |gain: f64| if gain > 0.0 { max_acceleration / gain } else { 0.0 };
        let (bound_xy, bound_z) = (bound(horizontal_gain), bound(height_gain));
        DVec3::new(
            next.x.clamp(-bound_xy, bound_xy),
            next.y.clamp(-bound_xy, bound_xy),
            next.z.clamp(-bound_z, bound_z),
        )
    }
}
