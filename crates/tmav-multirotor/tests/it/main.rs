//! Integration tests of tmav-multirotor: conservation laws of the torque-free body, analytic
//! trajectories under constant forces, Euler's equations written out, parameter validation
//! and the ground contact; the rotors: D15's wrench computed rotor by rotor against the
//! effectiveness matrix, the layouts of D16 by hand, the motor of D17 against its closed form
//! and RK4, the refusals, and the paper's airframe (D18).

mod finiteness;
mod ground;
mod layouts;
mod motors;
mod paper_airframe;
mod params;
mod rotation;
mod translation;
mod validation;
mod wrench;
