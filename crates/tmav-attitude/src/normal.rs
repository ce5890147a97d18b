//! Attitudes defined by the rotor normal `n`: the paper's eqs. 14 and 24.

use glam::{DQuat, DVec3};

/// The rotor-plane normal `n = R(q) e_z` in the inertial frame.
#[must_use]
pub fn normal(q: DQuat) -> DVec3 {
    q * DVec3::Z
}

/// The inclination `phi = acos(nz)` of the rotor normal from the vertical (eq. 14), radians.
#[must_use]
pub fn tilt(q: DQuat) -> f64 {
    normal(q).z.clamp(-1.0, 1.0).acos()
}

/// The attitude with zero heading whose body Z axis is the unit vector `n` (eq. 24).
///
/// It is the rotation by `phi = acos(nz)` about the horizontal unit axis
/// `e = (e_z x n)/|e_z x n|`, proportional to `[-ny, nx, 0]`: the smallest rotation that turns
/// `e_z` into `n`. For `n = e_z` it is the identity. `n` must be a unit vector and not point
/// straight down (the axis is then undefined; a rotation about X by pi is returned).
///
/// ```
/// use tmav_attitude::glam::DVec3;
/// use tmav_attitude::attitude_from_normal;
/// let q = attitude_from_normal(DVec3::X);
/// assert!((q * DVec3::Z - DVec3::X).length() < 1e-12);
/// ```
#[must_use]
pub fn attitude_from_normal(n: DVec3) -> DQuat {
    // Half-angle form of the rotation by phi about e: q = [e sin(phi/2), cos(phi/2)] is
    // proportional to [e_z x n, 1 + e_z . n]; one square root, no trigonometry (it runs every
    // control step).
    let w = 1.0 + n.z;
    if w < 1e-12 {
        return DQuat::from_rotation_x(std::f64::consts::PI);
    }
    DQuat::from_xyzw(-n.y, n.x, 0.0, w).normalize()
}
