//! Integration tests of tmav-power: momentum theory against its closed forms, the tether's
//! power balance and its limits, the battery's energy bookkeeping, bad input, and the auto
//! traits and re-exports the API promises.

mod api;
mod battery;
mod demand;
mod electrics;
mod errors;
mod momentum;
