//! Euler angles, for display only.

use glam::{DQuat, EulerRot};

/// Intrinsic Z-Y-X Euler angles (radians): rotate by `yaw` about Z, then `pitch` about the new
/// Y, then `roll` about the newest X. `q = Rz(yaw) Ry(pitch) Rx(roll)`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EulerZyx {
    /// Rotation about body X, radians, in `[-pi, pi]`.
    pub roll: f64,
    /// Rotation about body Y, radians, in `[-pi/2, pi/2]`.
    pub pitch: f64,
    /// Rotation about inertial Z, radians, in `[-pi, pi]`.
    pub yaw: f64,
}

impl EulerZyx {
    /// The angles of a unit quaternion. At `pitch = +-pi/2` (gimbal lock) roll and yaw are
    /// not separable; a split of their difference (or sum) is returned, which still
    /// rebuilds the attitude.
    ///
    /// ```
    /// use tmav_attitude::glam::DQuat;
    /// use tmav_attitude::EulerZyx;
    /// let e = EulerZyx::from_quat(DQuat::from_rotation_z(0.3) * DQuat::from_rotation_y(0.2));
    /// assert!((e.yaw - 0.3).abs() < 1e-12 && (e.pitch - 0.2).abs() < 1e-12 && e.roll.abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn from_quat(q: DQuat) -> Self {
        // The closed form for Z-Y-X (about ten times cheaper than going through a rotation
        // matrix; it runs at every recorded sample).
        let (x, y, z, w) = (q.x, q.y, q.z, q.w);
        // With half angles c = cos(pitch/2), s = sin(pitch/2):
        // (w + y, z - x) = (c + s) (cos, sin)((yaw - roll)/2) and
        // (w - y, z + x) = (c - s) (cos, sin)((yaw + roll)/2). Each pair vanishes only at its
        // own gimbal lock, where the attitude no longer depends on the combination it loses,
        // so the angles rebuild the attitude to rounding error right up to the lock (the
        // rotation-matrix formulas lose ~eps/cos(pitch) there and split at random at it).
        // The product of the two lengths, c^2 - s^2, is cos(pitch): no asin needed either.
        let (difference_cos, difference_sin) = (w + y, z - x);
        let (sum_cos, sum_sin) = (w - y, z + x);
        let cos_pitch = (difference_cos * difference_cos + difference_sin * difference_sin).sqrt()
            * (sum_cos * sum_cos + sum_sin * sum_sin).sqrt();
        let pitch = (2.0 * (w * y - x * z)).atan2(cos_pitch);
        let difference = 2.0 * difference_sin.atan2(difference_cos);
        let sum = 2.0 * sum_sin.atan2(sum_cos);
        let wrap = |angle: f64| {
            if angle > std::f64::consts::PI {
                angle - std::f64::consts::TAU
            } else if angle < -std::f64::consts::PI {
                angle + std::f64::consts::TAU
            } else {
                angle
            }
        };
        Self { roll: wrap(0.5 * (sum - difference)), pitch, yaw: wrap(0.5 * (sum + difference)) }
    }

    /// The unit quaternion `Rz(yaw) Ry(pitch) Rx(roll)`.
    #[must_use]
    pub fn to_quat(self) -> DQuat {
        DQuat::from_euler(EulerRot::ZYX, self.yaw, self.pitch, self.roll)
    }
}

/// An intrinsic Euler order for display. The angles are always reported as rotations about
/// the body X (roll), Y (pitch) and Z (yaw) axes, whatever the order of application.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EulerOrder {
    /// Yaw, pitch, roll (aerospace standard; the default, D3).
    Zyx,
    /// Yaw, roll, pitch.
    Zxy,
    /// Roll, pitch, yaw.
    Xyz,
    /// Pitch, roll, yaw.
    Yxz,
    /// Roll, yaw, pitch.
    Xzy,
    /// Pitch, yaw, roll.
    Yzx,
}

/// Roll, pitch and yaw (radians) of `q` in the given intrinsic order, as `[roll, pitch, yaw]`.
#[must_use]
pub fn euler_angles(q: DQuat, order: EulerOrder) -> [f64; 3] {
    match order {
        EulerOrder::Zyx => {
            let e = EulerZyx::from_quat(q);
            [e.roll, e.pitch, e.yaw]
        }
        EulerOrder::Zxy => {
            let (z, x, y) = q.to_euler(EulerRot::ZXY);
            [x, y, z]
        }
        EulerOrder::Xyz => {
            let (x, y, z) = q.to_euler(EulerRot::XYZ);
            [x, y, z]
        }
        EulerOrder::Yxz => {
            let (y, x, z) = q.to_euler(EulerRot::YXZ);
            [x, y, z]
        }
        EulerOrder::Xzy => {
            let (x, z, y) = q.to_euler(EulerRot::XZY);
            [x, y, z]
        }
        EulerOrder::Yzx => {
            let (y, z, x) = q.to_euler(EulerRot::YZX);
            [x, y, z]
        }
    }
}
