//! Integration tests of tmav-tether: the viscoelastic element against its closed-form
//! responses and transfer function, the paper's Table 1, the span geometry against finite
//! differences, and the winch; the lumped-mass tether (`lumped`); the auto traits and errors
//! the API promises.

mod api;
mod coefficients;
mod frequency;
mod geometry;
mod lumped;
mod time_response;
mod winch;
mod winch_dynamics;

use tmav_tether::{TetherMaterial, ViscoelasticCoefficients};

/// The paper's Table 1 tether: `dC = 10 mm`, `E1 = 0.194 GPa`, `E2 = 0.543 GPa`, `eta = 0.096 GPa s`.
pub(crate) fn table_1_material() -> TetherMaterial {
    TetherMaterial::new(10e-3, 0.194e9, 0.543e9, 0.096e9).expect("Table 1 is valid")
}

/// Table 1 at the initial deployed length, 10 m.
pub(crate) fn table_1_coefficients() -> ViscoelasticCoefficients {
    table_1_material().coefficients(10.0)
}
