//! Reference shaping: the waypoint the vehicle is sent to, turned into a path it can follow
//! within a speed and an acceleration limit.
//!
//! The paper's waypoints are steps: the PD law then asks for the largest acceleration the
//! thrust and tilt bounds allow, and the vehicle crosses 8.5 m at 5-6 m/s. A free vehicle
//! does not mind; a heavy tether dragged sideways that fast lags, bows and then snaps
//! straight as the vehicle brakes (docs/control.md §6). The shaper moves a reference point
//! towards the waypoint instead, never faster than `max_speed` and never accelerating faster
//! than `max_acceleration`, and hands the position law both the point and its velocity (the
//! law's velocity feedforward).
//!
//! Each step of `dt` the shaper
//! 1. aims at the velocity `v_aim` pointing at the waypoint whose speed is the smaller of
//!    `max_speed` and the braking speed: the speed `k a dt` from which `k` steps of
//!    deceleration `a dt` each stop the point exactly on the waypoint, `a dt^2 k (k + 1) / 2`
//!    being the distance they cover, so `k = sqrt(1/4 + 2 d / (a dt^2)) - 1/2`;
//! 2. changes its velocity towards `v_aim` by at most `a dt` (as a vector);
//! 3. moves by the new velocity times `dt`.
//!
//! The velocity moves along the segment from the old velocity to `v_aim`, so its norm never
//! exceeds `max_speed` once it starts within it; the change per step is at most `a dt`; and
//! from rest the point follows the time-optimal trapezoid (or triangle) of speed to the
//! waypoint, arriving at rest within a step or two of `D / v + v / a` (`D >= v^2 / a`).
//! A waypoint that changes while the point is moving is handled the same way: the point
//! brakes and turns within the acceleration limit.
//!
//! ```
//! use tmav_control::glam::DVec3;
//! use tmav_control::{ReferenceLimits, ReferenceShaper, ShapedReference};
//!
//! let shaper = ReferenceShaper::new(ReferenceLimits { max_speed: 2.0, max_acceleration: 1.0 })?;
//! let waypoint = DVec3::new(0.0, -8.5, 0.0);
//! let mut reference = ShapedReference::at_rest(DVec3::ZERO);
//! let mut steps = 0;
//! while reference != ShapedReference::at_rest(waypoint) {
//!     reference = shaper.step(&reference, waypoint, 0.002);
//!     assert!(reference.velocity.length() <= 2.0);
//!     steps += 1;
//! }
//! // The trapezoid: 8.5 m / 2 m/s + 2 m/s / 1 m/s^2 = 6.25 s.
//! assert!((steps as f64 * 0.002 - 6.25).abs() < 0.01);
//! # Ok::<(), tmav_control::ControlError>(())
//! ```

use glam::DVec3;

use crate::error::{ControlError, positive};

/// The limits of a [`ReferenceShaper`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceLimits {
    /// Largest speed of the shaped reference, m/s.
    pub max_speed: f64,
    /// Largest acceleration of the shaped reference, m/s^2.
    pub max_acceleration: f64,
}

/// The shaped reference at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ShapedReference {
    /// Where the vehicle should be, m.
    pub position: DVec3,
    /// How fast that point moves, m/s.
    pub velocity: DVec3,
}

impl ShapedReference {
    /// A reference at rest at `position`.
    #[must_use]
    pub fn at_rest(position: DVec3) -> Self {
        Self { position, velocity: DVec3::ZERO }
    }
}

/// Moves a reference point towards a waypoint within speed and acceleration limits (see the
/// module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceShaper {
    limits: ReferenceLimits,
}

impl ReferenceShaper {
    /// Validates: both limits positive and finite.
    pub fn new(limits: ReferenceLimits) -> Result<Self, ControlError> {
        positive("reference_shaping.max_speed", limits.max_speed)?;
        positive("reference_shaping.max_acceleration", limits.max_acceleration)?;
        Ok(Self { limits })
    }

    /// The validated limits.
    #[must_use]
    pub fn limits(&self) -> &ReferenceLimits {
        &self.limits
    }

    /// The shaped reference one step of `dt` seconds after `current`, heading for `waypoint`.
    /// For finite inputs and `dt > 0`: `|velocity| <= max(|current.velocity|, max_speed)` and
    /// `|velocity - current.velocity| <= max_acceleration * dt`; a reference at rest on the
    /// waypoint stays there.
    #[must_use]
    #[inline]
    pub fn step(&self, current: &ShapedReference, waypoint: DVec3, dt: f64) -> ShapedReference {
        let ReferenceLimits { max_speed, max_acceleration } = self.limits;
        let offset = waypoint - current.position;
        let distance = offset.length();
        let speed_step = max_acceleration * dt;
        let aim = if distance > 0.0 && speed_step > 0.0 {
            let steps_to_stop = (0.25 + 2.0 * distance / (speed_step * dt)).sqrt() - 0.5;
            // Never aim past the waypoint within the step.
            let speed = (steps_to_stop * speed_step).min(max_speed).min(distance / dt);
            offset * (speed / distance)
        } else {
            DVec3::ZERO
        };
        let change = aim - current.velocity;
        let change_norm = change.length();
        let velocity = if change_norm > speed_step {
            current.velocity + change * (speed_step / change_norm)
        } else {
            aim
        };
        ShapedReference { position: current.position + velocity * dt, velocity }
    }
}
