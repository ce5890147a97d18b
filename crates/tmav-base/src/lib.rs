//! Moving bases for tethered aerial vehicles: the pose of the thing the winch stands on, as a
//! function of time, and the exact motion of any point fixed on it. Nothing here knows about
//! tethers or vehicles: a base is a rigid frame moving in time.
//!
//! - [`BaseMotion`]: fixed (its frame is the inertial frame), a ground vehicle driven along a
//!   path ([`GroundPath`]: straight lines and turns joined by transition spirals, at a speed
//!   profile of bounded acceleration), or a ship in waves ([`ShipMotion`]: surge, sway, heave,
//!   roll, pitch and yaw as sums of sinusoids, listed or drawn from a wave spectrum through
//!   response amplitude operators, [`waves`]).
//! - [`BaseState`]: the frame's position, velocity, acceleration, attitude, angular velocity
//!   and angular acceleration at an instant; [`BaseState::point`] gives a point fixed on the
//!   base (a winch at an offset) its position, velocity and acceleration by rigid-body
//!   kinematics. All of it is analytic: no finite differences anywhere.
//! - The base's *track* ([`BaseMotion::track_at`]) is its motion without the waves: the path
//!   and its heading for a ground vehicle, the mean position, speed and heading for a ship.
//!   References "relative to the base" are relative to it, so a vehicle holds station over a
//!   ship rather than mirroring the deck's heave.
//!
//! The base frame: origin at the base's reference point, x forward (the heading), y to the
//! left, z up when the base is level.
//!
//! ```
//! use tmav_base::glam::{DVec2, DVec3};
//! use tmav_base::{BaseMotion, GroundPath, PathConfig, PathPoint};
//! // A truck from rest, 10 m/s by 100 m on, a 90-degree left turn, then on at 10 m/s.
//! let point = |x, y, speed| PathPoint { position: DVec2::new(x, y), speed };
//! let path = GroundPath::new(PathConfig {
//!     points: vec![point(0.0, 0.0, 0.0), point(200.0, 0.0, 10.0), point(200.0, 200.0, 10.0)],
//!     height: 1.0,
//!     turn_radius: 30.0,
//!     transition_length: 20.0,
//!     max_acceleration: 1.5,
//!     start_time: 5.0,
//! })?;
//! let base = BaseMotion::GroundVehicle(path);
//! assert_eq!(base.state_at(4.0).velocity, DVec3::ZERO);
//! let winch = base.point_at(60.0, DVec3::new(-2.0, 0.0, 1.5));
//! assert!((winch.velocity.length() - 10.0).abs() < 1e-9, "driving at 10 m/s by then");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod error;
mod path;
mod ship;
mod state;
pub mod waves;

/// The vector types of this crate's API, re-exported so callers need no glam dependency of
/// their own.
pub use glam;

pub use error::BaseError;
pub use path::{GroundPath, MAX_START_TIME, PathConfig, PathPoint};
pub use ship::{ShipConfig, ShipMotion, ShipMotions, Sinusoid, amplitude_bound};
pub use state::{BaseState, PointMotion};

use glam::DVec3;

/// What the winch stands on.
#[derive(Clone, Debug, PartialEq)]
pub enum BaseMotion {
    /// Nothing moves: the base's frame is the inertial frame.
    Fixed,
    /// A ground vehicle driven along a path.
    GroundVehicle(GroundPath),
    /// A ship in waves.
    Ship(ShipMotion),
}

impl BaseMotion {
    /// Whether the base is fixed.
    #[must_use]
    #[inline]
    pub fn is_fixed(&self) -> bool {
        matches!(self, Self::Fixed)
    }

    /// The base at `t`.
    #[must_use]
    pub fn state_at(&self, t: f64) -> BaseState {
        match self {
            Self::Fixed => BaseState::INERTIAL,
            Self::GroundVehicle(path) => path.state_at(t),
            Self::Ship(ship) => ship.state_at(t),
        }
    }

    /// The base's track at `t`: its motion without the waves (the same as
    /// [`BaseMotion::state_at`] but for a ship).
    #[must_use]
    pub fn track_at(&self, t: f64) -> BaseState {
        match self {
            Self::Fixed => BaseState::INERTIAL,
            Self::GroundVehicle(path) => path.state_at(t),
            Self::Ship(ship) => ship.track_at(t),
        }
    }

    /// The point at `offset` (m, base axes) fixed on the base, at `t`; on a fixed base the
    /// offset itself, at rest.
    #[must_use]
    #[inline]
    pub fn point_at(&self, t: f64, offset: DVec3) -> PointMotion {
        match self {
            Self::Fixed => PointMotion::at_rest(offset),
            _ => self.state_at(t).point(offset),
        }
    }

    /// A lower bound on the height the point at `offset` (base axes) reaches over all time, m
    /// (exact for a fixed base and a ground vehicle, whose frame stays level).
    #[must_use]
    pub fn lowest_height(&self, offset: DVec3) -> f64 {
        match self {
            Self::Fixed => offset.z,
            Self::GroundVehicle(path) => path.config().height + offset.z,
            Self::Ship(ship) => ship.lowest_height(offset),
        }
    }
}
