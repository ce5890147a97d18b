//! Parameters, state and Newton-Euler derivative.

use glam::{DQuat, DVec3};
use tmav_integrate::OdeState;

/// Why rigid-body parameters were refused.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum ParamsError {
    /// The mass is not a positive finite number (kg).
    Mass(f64),
    /// A principal moment of inertia is not a positive finite number (kg m^2).
    Inertia(DVec3),
    /// The thrust axis is not a finite unit vector (within 1e-9).
    ThrustAxis(DVec3),
    /// The principal moments violate the triangle inequality (`Ix + Iy >= Iz` and cyclic),
    /// which every physical body satisfies.
    InertiaTriangle(DVec3),
}

impl std::fmt::Display for ParamsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ParamsError::Mass(m) => write!(f, "mass must be positive and finite, got {m} kg"),
            ParamsError::Inertia(i) => {
                write!(f, "each principal inertia must be positive and finite, got {i} kg m^2")
            }
            ParamsError::ThrustAxis(a) => {
                write!(
                    f,
                    "the thrust axis must be a unit vector in body axes, got {a} (length {})",
                    a.length()
                )
            }
            ParamsError::InertiaTriangle(i) => write!(
                f,
                "principal inertias must satisfy the triangle inequality (Ix + Iy >= Iz and cyclic), got {i} kg m^2"
            ),
        }
    }
}

impl std::error::Error for ParamsError {}

/// Mass and principal inertia of the vehicle (body axes are its principal axes, eq. 6).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidBodyParams {
    mass: f64,
    inertia: DVec3,
    inverse_inertia: DVec3,
    thrust_axis_body: DVec3,
}

impl RigidBodyParams {
    /// Validates mass (kg) and the diagonal of the inertia matrix (kg m^2).
    pub fn new(mass: f64, inertia: DVec3) -> Result<Self, ParamsError> {
        if !(mass.is_finite() && mass > 0.0) {
            return Err(ParamsError::Mass(mass));
        }
        if !(inertia.is_finite() && inertia.min_element() > 0.0) {
            return Err(ParamsError::Inertia(inertia));
        }
        let [ix, iy, iz] = inertia.to_array();
        // A small relative slack so that a thin plate (Ix + Iy = Iz exactly) is accepted.
        let slack = 1e-12 * inertia.max_element();
        if ix + iy + slack < iz || iy + iz + slack < ix || iz + ix + slack < iy {
            return Err(ParamsError::InertiaTriangle(inertia));
        }
        Ok(Self { mass, inertia, inverse_inertia: inertia.recip(), thrust_axis_body: DVec3::Z })
    }

    /// The same body with the rotors' thrust along the unit vector `axis` (body axes) instead
    /// of body Z (D6), for canted or tilted rotor arrangements.
    pub fn with_thrust_axis(self, axis: DVec3) -> Result<Self, ParamsError> {
        if !(axis.is_finite() && (axis.length() - 1.0).abs() <= 1e-9) {
            return Err(ParamsError::ThrustAxis(axis));
        }
        Ok(Self { thrust_axis_body: axis, ..self })
    }

    /// Direction of the total thrust in body axes (body Z unless set otherwise).
    #[must_use]
    pub fn thrust_axis_body(&self) -> DVec3 {
        self.thrust_axis_body
    }

    /// Mass, kg.
    #[must_use]
    pub fn mass(&self) -> f64 {
        self.mass
    }

    /// Principal moments `[Ix, Iy, Iz]`, kg m^2.
    #[must_use]
    pub fn inertia(&self) -> DVec3 {
        self.inertia
    }

    /// Angular momentum `q * (I omega)` of a state, in the inertial frame (N m s).
    #[must_use]
    pub fn angular_momentum_world(&self, state: &RigidBodyState) -> DVec3 {
        state.attitude * (self.inertia * state.rate_body)
    }

    /// Rotational kinetic energy `1/2 omega . I omega`, J.
    #[must_use]
    pub fn rotational_energy(&self, state: &RigidBodyState) -> f64 {
        0.5 * state.rate_body.dot(self.inertia * state.rate_body)
    }
}

/// The integrated state of the rigid body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidBodyState {
    /// Centre of mass in the inertial frame, m.
    pub position: DVec3,
    /// Velocity of the centre of mass, inertial frame, m/s.
    pub velocity: DVec3,
    /// Body-to-inertial unit quaternion. In a rate, this slot holds `q_dot`.
    pub attitude: DQuat,
    /// Angular rate in body axes, rad/s.
    pub rate_body: DVec3,
}

impl RigidBodyState {
    /// Level, at rest, at `position`.
    #[must_use]
    pub fn at_rest(position: DVec3) -> Self {
        Self { position, velocity: DVec3::ZERO, attitude: DQuat::IDENTITY, rate_body: DVec3::ZERO }
    }

    /// The all-zero value, used as the rate of a body that does not move.
    pub const ZERO_RATE: Self = Self {
        position: DVec3::ZERO,
        velocity: DVec3::ZERO,
        attitude: DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0),
        rate_body: DVec3::ZERO,
    };

    /// Whether every component is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        // A sum is finite only if every term is (an infinity or a NaN carries through it), so
        // one test covers the thirteen components at every step; a sum of finite terms that
        // overflows goes to the exact test.
        let sum = self.position.element_sum()
            + self.velocity.element_sum()
            + (self.attitude.x + self.attitude.y + self.attitude.z + self.attitude.w)
            + self.rate_body.element_sum();
        sum.is_finite()
            || (self.position.is_finite()
                && self.velocity.is_finite()
                && self.attitude.is_finite()
                && self.rate_body.is_finite())
    }

    /// The name and value of the first non-finite component, for divergence reports.
    #[must_use]
    pub fn first_non_finite(&self) -> Option<(&'static str, f64)> {
        let named: [(&'static str, f64); 13] = [
            ("position.x", self.position.x),
            ("position.y", self.position.y),
            ("position.z", self.position.z),
            ("velocity.x", self.velocity.x),
            ("velocity.y", self.velocity.y),
            ("velocity.z", self.velocity.z),
            ("attitude.x", self.attitude.x),
            ("attitude.y", self.attitude.y),
            ("attitude.z", self.attitude.z),
            ("attitude.w", self.attitude.w),
            ("rate_body.x", self.rate_body.x),
            ("rate_body.y", self.rate_body.y),
            ("rate_body.z", self.rate_body.z),
        ];
        named.into_iter().find(|(_, v)| !v.is_finite())
    }
}

impl OdeState for RigidBodyState {
    #[inline]
    fn advanced(&self, rate: &Self, h: f64) -> Self {
        Self {
            position: self.position + rate.position * h,
            velocity: self.velocity + rate.velocity * h,
            attitude: self.attitude + rate.attitude * h,
            rate_body: self.rate_body + rate.rate_body * h,
        }
    }
}

/// Everything that acts on the body during a derivative evaluation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wrench {
    /// Total rotor thrust along the body thrust axis (body Z by default; the normal `n`), N.
    pub thrust: f64,
    /// Torque about the centre of mass, body axes, N m.
    pub torque_body: DVec3,
    /// Sum of external forces at the centre of mass (tether, disturbance), inertial frame, N.
    pub force_world: DVec3,
}

impl Wrench {
    /// Nothing acting.
    pub const ZERO: Self = Self { thrust: 0.0, torque_body: DVec3::ZERO, force_world: DVec3::ZERO };
}

/// The rate of a rigid-body state under `wrench` and gravity `gravity` (m/s^2, along -Z):
/// eq. 10 for translation (with external forces), eqs. 5-9 for rotation, and the quaternion
/// kinematics for the attitude.
///
/// The attitude is used as given; callers integrating it re-normalise after each step.
#[must_use]
#[inline]
pub fn state_derivative(
    params: &RigidBodyParams,
    gravity: f64,
    state: &RigidBodyState,
    wrench: &Wrench,
) -> RigidBodyState {
    let normal = state.attitude * params.thrust_axis_body;
    let acceleration =
        (normal * wrench.thrust + wrench.force_world) / params.mass - DVec3::new(0.0, 0.0, gravity);
    let omega = state.rate_body;
    let momentum = params.inertia * omega;
    let angular_acceleration =
        (wrench.torque_body - omega.cross(momentum)) * params.inverse_inertia;
    RigidBodyState {
        position: state.velocity,
        velocity: acceleration,
        attitude: tmav_attitude::quat_derivative(state.attitude, omega),
        rate_body: angular_acceleration,
    }
}
