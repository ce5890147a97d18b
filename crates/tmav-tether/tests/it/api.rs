//! What the crate promises a user at the type level: the tether models and their states can
//! be sent to and shared between threads (a sweep runs one per thread), cloned and printed,
//! and every error is a `std::error::Error`. Compile-time checks, no tolerance involved.

use tmav_tether::lumped::{
    CatenarySolution, ElasticCatenary, LumpedError, LumpedParams, LumpedState, StaticReport,
    TetherOutput,
};
use tmav_tether::{
    MaterialError, Span, StateSpace, TetherMaterial, ViscoelasticCoefficients, Winch, WinchError,
};

fn send_sync_clone_debug<T: Send + Sync + Clone + std::fmt::Debug>() {}
fn error<E: std::error::Error + Send + Sync + 'static>() {}

#[test]
fn main_types_are_send_sync_clone_and_debug() {
    send_sync_clone_debug::<TetherMaterial>();
    send_sync_clone_debug::<ViscoelasticCoefficients>();
    send_sync_clone_debug::<StateSpace>();
    send_sync_clone_debug::<Span>();
    send_sync_clone_debug::<Winch>();
    send_sync_clone_debug::<LumpedParams>();
    send_sync_clone_debug::<LumpedState>();
    send_sync_clone_debug::<TetherOutput>();
    send_sync_clone_debug::<ElasticCatenary>();
    send_sync_clone_debug::<CatenarySolution>();
    send_sync_clone_debug::<StaticReport>();
    error::<MaterialError>();
    error::<WinchError>();
    error::<LumpedError>();
}
