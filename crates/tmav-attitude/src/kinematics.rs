//! Quaternion kinematics and attitude error.

use glam::{DQuat, DVec3};

/// The time derivative of a body-to-inertial unit quaternion under body rate `omega_body`:
/// `q_dot = 1/2 * q (x) [omega_body, 0]` (Hamilton product, pure quaternion on the right
/// because the rate is expressed in the body frame).
///
/// The result is not a unit quaternion; it is tangent to the unit sphere at `q`
/// (`q . q_dot = 0`), so integrating it keeps the norm to within the integrator's error.
///
/// ```
/// use tmav_attitude::glam::{DQuat, DVec3};
/// let q_dot = tmav_attitude::quat_derivative(DQuat::IDENTITY, DVec3::new(0.0, 0.0, 2.0));
/// assert!((q_dot.z - 1.0).abs() < 1e-15 && q_dot.w.abs() < 1e-15);
/// ```
#[must_use]
pub fn quat_derivative(q: DQuat, omega_body: DVec3) -> DQuat {
    let rate = DQuat::from_xyzw(omega_body.x, omega_body.y, omega_body.z, 0.0);
    (q * rate) * 0.5
}

/// The attitude reached from `q` by turning at a constant body rate for `dt` seconds:
/// the exact exponential map, `q (x) exp(omega dt / 2)`, re-normalised.
#[must_use]
pub fn integrate_rate(q: DQuat, omega_body: DVec3, dt: f64) -> DQuat {
    let rotation = DQuat::from_scaled_axis(omega_body * dt);
    (q * rotation).normalize()
}

/// The rotation vector (axis times angle, radians, in **body** axes of the actual attitude)
/// of the error rotation `q_desired^-1 (x) q_actual`, taken the short way round (angle in
/// `[0, pi]`). Zero when the attitudes agree; an attitude controller drives it to zero with a
/// torque along `-error`.
///
/// ```
/// use tmav_attitude::glam::{DQuat, DVec3};
/// let actual = DQuat::from_rotation_x(0.2);
/// let e = tmav_attitude::attitude_error(actual, DQuat::IDENTITY);
/// assert!((e - DVec3::new(0.2, 0.0, 0.0)).length() < 1e-12);
/// ```
#[must_use]
pub fn attitude_error(actual: DQuat, desired: DQuat) -> DVec3 {
    let mut error = desired.conjugate() * actual;
    // q and -q are the same attitude: pick the representative with w >= 0 so the angle is the short one.
    if error.w < 0.0 {
        error = -error;
    }
    let vector = DVec3::new(error.x, error.y, error.z);
    let sin_half = vector.length();
    if sin_half < 1e-12 {
        // Near zero the rotation vector is 2 * vector to first order (angle = 2 asin(sin_half)).
        return vector * 2.0;
    }
    let angle = 2.0 * sin_half.atan2(error.w);
    vector * (angle / sin_half)
}
