//! Rigid-body dynamics of a multirotor (the paper's eqs. 5-10) and its rotors (D15-D17).
//!
//! - [`RigidBodyParams`]: mass and principal inertia, validated once.
//! - [`RigidBodyState`]: position and velocity (inertial, Z up), attitude (body to inertial
//!   unit quaternion) and body rate (body axes). It is its own rate type for
//!   [`tmav_integrate::OdeState`].
//! - [`Wrench`]: what acts on the body: thrust magnitude along the body Z axis (the rotor
//!   normal `n`), body torque, and external inertial forces (tether, disturbance).
//! - [`state_derivative`]: Newton-Euler, `m r_ddot = f n + F_ext - m g e_z` and
//!   `I omega_dot = tau - omega x I omega`.
//! - [`GroundPlane`]: a horizontal ground the vehicle rests on and cannot sink through.
//!
//! Rotors as data (`docs/model.md`, "Rotors, motors and airframes"):
//! - [`Rotor`]: hub position and thrust axis in the body frame (FLU), [`Spin`] (`s = +1`
//!   counter-clockwise from above), and [`RotorProperties`]: `T = kT w^2`, drag torque
//!   `-s kQ w^2 a`, speed range `[w_min, w_max]`, a first-order [`MotorLag`] with different
//!   time constants up and down, optional [`RotorDrag`].
//! - [`Airframe`]: a validated rotor set (rank-deficient sets are refused with the reason) with
//!   its effectiveness matrix (rotor thrusts to `[f, tau_x, tau_y, tau_z]`), the wrench of given
//!   thrusts summed rotor by rotor ([`RotorWrench`]), rotor drag, and the motors advanced together.
//!   Layouts: [`Airframe::octo_x`], [`Airframe::octo_plus`], [`Airframe::coaxial_x8`],
//!   [`Airframe::ring`], or any list through [`Airframe::new`].
//! - [`RotorCondition`]: a rotor that has lost effectiveness (`eta` in `[0, 1]`) or is stuck.
//!
//! Motors under a held command: [`RotorProperties::speed_after`] is the exact solution
//! `w_cmd + (w0 - w_cmd) exp(-t/tau)`. A loop under the zero-order hold (D14) should keep the
//! speeds outside its RK4 state and, at each stage, evaluate the speed at that stage's time offset
//! with it (then [`Airframe::advance_motors`] once at the end of the step): it is exact, costs no
//! state, and is stable for any step, where RK4 on `w_dot` has an error of order `(h/tau)^5` and
//! diverges for `h > 2.8 tau`. [`RotorProperties::speed_rate`] (and [`Airframe::motor_rates`]) is
//! there for loops whose commands change within a step (continuous control timing).
//!
//! ```
//! use tmav_multirotor::glam::{DQuat, DVec3};
//! use tmav_multirotor::{RigidBodyParams, RigidBodyState, Wrench, state_derivative};
//!
//! let params = RigidBodyParams::new(2.0, DVec3::new(0.03, 0.03, 0.05))?;
//! let hover = Wrench { thrust: 2.0 * 9.81, ..Wrench::ZERO };
//! let rate = state_derivative(&params, 9.81, &RigidBodyState::at_rest(DVec3::Z), &hover);
//! assert!(rate.velocity.length() < 1e-12);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod airframe;
mod airframe_error;
mod body;
mod ground;
mod layouts;
mod rotor;

pub use airframe::{Airframe, RotorWrench};
pub use airframe_error::{AirframeError, RankDeficiency};

/// The vector and quaternion types of this crate's API, re-exported so callers need no glam
/// dependency of their own (and cannot pick a different version).
pub use glam;

pub use body::{ParamsError, RigidBodyParams, RigidBodyState, Wrench, state_derivative};
pub use ground::GroundPlane;
pub use rotor::{
    MAX_MOTOR_TIME_CONSTANT, MotorDecay, MotorLag, Rotor, RotorCondition, RotorDrag,
    RotorProperties, Spin,
};
