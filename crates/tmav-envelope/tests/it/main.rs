//! Integration tests of tmav-envelope: the steady tether against the elastic catenary and the
//! lumped model's dynamics, the trim against closed forms, each limit named where it binds,
//! monotonicity, determinism, the CSV text, bad input, and the auto traits and re-exports the
//! API promises.

mod api;
mod closed_forms;
mod documented;
mod errors;
mod limits;
mod lumped;
mod monotonicity;
mod output;
#[path = "../../benches/support.rs"]
mod paper;
mod support;
