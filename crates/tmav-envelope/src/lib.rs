//! The flight envelope of a tethered multirotor: where can it hold station, in which wind,
//! and what stops it where it cannot. No IO, no serialization; SI units, radians.
//!
//! A point of the envelope is a steady state: the vehicle still at horizontal distance `d`
//! (along +x) and height `h` from the winch, in a steady mean wind (given at a reference
//! height, with a direction and a vertical shear), the winch holding its tension set point
//! `T*`. The tether's steady shape under its weight and its drag ([`SteadyCable`], an
//! extensible cable with Morison drag solved by shooting) gives its pull at the vehicle and
//! the deployed length; the vehicle's trim is the thrust that balances gravity, that pull and
//! the wind's drag on the body (the tether is attached at the centre of mass, so no torque is
//! needed and identical rotors share the thrust equally); with a power model, the demand and
//! the tether's electrical operating point follow (`tmav_power`). Every limit gets a margin,
//! and the point is feasible or names the [`Limit`] that binds.
//!
//! - [`EnvelopeConfig`] / [`Envelope`]: the vehicle, tether, wind, grid, optional power and
//!   solver settings, validated.
//! - [`Envelope::compute`]: the grid as a `Vec` of [`EnvelopePoint`]s (deterministic order,
//!   parallel over columns); [`Envelope::point`], [`Envelope::max_height`].
//! - [`summarize`], [`write_points_csv`], [`write_summary_csv`]: aggregates and CSV text.
//!
//! The model, its checks and a table for the paper's vehicle are in `docs/power.md`.
//!
//! ```
//! use tmav_envelope::glam::DVec2;
//! use tmav_envelope::tmav_tether::TetherMaterial;
//! use tmav_envelope::tmav_wind::ShearProfile;
//! use tmav_envelope::{
//!     CableSettings, Envelope, EnvelopeConfig, Grid, Limit, TetherLimits, VehicleLimits, WindShape,
//! };
//!
//! let envelope = Envelope::new(EnvelopeConfig {
//!     gravity: 9.796,
//!     air_density: 1.225,
//!     vehicle: VehicleLimits {
//!         mass: 2.132,
//!         drag_area: 0.1,
//!         thrust_min: 2.0,
//!         thrust_max: 40.0,
//!         tilt_max: 30f64.to_radians(),
//!         rotors: None,
//!     },
//!     tether: TetherLimits {
//!         material: TetherMaterial::new(10e-3, 0.194e9, 0.543e9, 0.096e9)?,
//!         linear_density: 0.08,
//!         normal_drag_coefficient: 1.2,
//!         tangential_drag_coefficient: 0.01,
//!         winch_tension: 5.0,
//!         max_tension: 500.0,
//!         max_length: f64::INFINITY,
//!     },
//!     wind: WindShape {
//!         direction: DVec2::X,
//!         reference_height: 10.0,
//!         profile: ShearProfile::PowerLaw { exponent: 1.0 / 7.0 },
//!     },
//!     grid: Grid {
//!         horizontal_distances: vec![0.0, 5.0],
//!         heights: vec![5.0, 10.0, 25.0],
//!         wind_speeds: vec![0.0],
//!     },
//!     power: None,
//!     solver: CableSettings { steps: 40, position_tolerance: 1e-9, max_iterations: 50 },
//! })?;
//! let points = envelope.compute();
//! // Directly above the winch in still air: thrust = m g + T* + the tether's weight.
//! let above = points[1].state.unwrap();
//! let weight = 0.08 * 9.796 * above.tether.length;
//! assert!((above.trim.thrust - (2.132 * 9.796 + 5.0 + weight)).abs() < 1e-9);
//! // 25 m of this tether is too heavy for 40 N.
//! assert!(!points[2].feasible && points[2].binding == Limit::Thrust);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

/// The crates whose types this one's configuration holds (glam's `DVec2`/`DVec3`,
/// [`tmav_tether::TetherMaterial`], [`tmav_wind::ShearProfile`], `tmav_power`'s demand and
/// electrics models), re-exported so callers need no dependency of their own on them (and
/// cannot pick a different version).
pub use glam;
pub use tmav_power;
pub use tmav_tether;
pub use tmav_wind;

mod cable;
mod config;
mod csv;
mod error;
mod grid;
mod point;
mod summary;

pub use cable::{CableSettings, CableUnknowns, SteadyCable, SteadyTether};
pub use config::{
    Envelope, EnvelopeConfig, Grid, PowerLimits, RotorLimits, TetherLimits, VehicleLimits,
    WindShape,
};
pub use csv::{POINT_COLUMNS, SUMMARY_COLUMNS, write_points_csv, write_summary_csv};
pub use error::EnvelopeError;
pub use grid::HeightLimit;
pub use point::{EnvelopePoint, Limit, Margins, PointPower, SteadyState, Trim};
pub use summary::{WindSummary, summarize};
