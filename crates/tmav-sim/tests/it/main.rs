//! Integration tests of tmav-sim: the plant stepped by hand, bad commands refused; the auto
//! traits, error types and re-exports the API promises.

mod api;
mod commands;
