//! Integration tests of tmav-control: gain design against the simulated second-order step
//! response, the position law's bounds for any input and its exact linear closed loop when
//! unsaturated, the attitude loop on the rigid-body plant, the tension law and the errors;
//! the tether-aware force-vector and feedforward winch laws against closed forms and their
//! bounds for any input; control allocation against an LP oracle, the pseudo-inverse and
//! Dykstra's projection, with failed rotors; the auto traits and error types the API promises.

mod allocation;
mod api;
mod attitude;
mod errors;
mod force_vector;
mod gains;
mod lp_oracle;
mod position;
mod reference_shaping;
mod tension;
mod winch_law;
