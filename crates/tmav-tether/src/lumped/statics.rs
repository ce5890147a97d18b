//! The exact static equilibrium of the discrete tether, by pseudo-transient continuation.
//!
//! At rest each segment's inner element is relaxed and the tension is the static one,
//! `T = (q E1 E2/(E1 + E2)) strain` (zero when slack). Equilibrium minimises the potential
//! energy (springs plus gravity) subject to `z >= 0`; the ground is taken as frictionless here,
//! because with friction the resting shape depends on the history. Each iteration solves
//! `(c M + K) dx = F` (`K` the tangent stiffness, `F` the out-of-balance force, `c = 1/tau^2`),
//! a damped Newton step that stays well posed where segments are slack and `K` is singular
//! (a tether piled at the winch); `tau` grows as the steps succeed, so the iteration ends as
//! Newton's method. Convergence is judged on the force residual, never on the step size.

use glam::{DMat3, DVec3};

use super::block_tridiagonal::BlockTridiagonal;
use super::state::{Contact, LumpedState};
use super::{LumpedError, LumpedParams};

/// When the static solver stops.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StaticSettings {
    /// Largest out-of-balance force on any free node accepted as equilibrium, N (positive).
    pub force_tolerance: f64,
    /// Most iterations (at least 1). From [`LumpedState::straight`] a few hundred are typical
    /// (155 to 1e-9 N for 20 segments of a 12-m tether from a top point 8 m out and 6 m up);
    /// the crate's tests allow 2000 to 20 000, and too few is an error, never a wrong shape.
    pub max_iterations: usize,
}

/// How the static solver ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StaticReport {
    /// Iterations taken.
    pub iterations: usize,
    /// Largest out-of-balance force on a free node, N.
    pub residual: f64,
}

/// Moves the free nodes of `state` to the static equilibrium with its anchor and attachment
/// point where they are, at its deployed length, on a frictionless ground; then sets the
/// velocities to zero, relaxes every inner element and puts the grounded nodes at rest.
/// Errors with [`LumpedError::OutOfRange`] naming `statics` if the residual does not fall
/// below the tolerance within the iterations.
pub fn settle(
    params: &LumpedParams,
    state: &mut LumpedState,
    settings: StaticSettings,
) -> Result<StaticReport, LumpedError> {
    if !(settings.force_tolerance.is_finite() && settings.force_tolerance > 0.0) {
        return Err(LumpedError::NotPositive("force_tolerance", settings.force_tolerance));
    }
    let n = state.segment_count();
    let lengths: Vec<f64> = (0..n).map(|j| state.segment_unstretched_length(params, j)).collect();
    let masses: Vec<f64> = (0..=n).map(|i| state.node_mass(params, i)).collect();
    let model = StaticModel {
        rigidity: params.static_rigidity(),
        gravity: params.config().gravity,
        lengths: &lengths,
        masses: &masses,
    };
    let mut x = state.positions.clone();
    let mut forces = vec![DVec3::ZERO; n + 1];
    let mut residual = model.forces(&x, &mut forces);
    let mut energy = model.energy(&x);
    let mut system = BlockTridiagonal::default();
    let mut step = Vec::new();
    let mut trial = x.clone();
    // Start with a pseudo time step of the order of a segment's axial period.
    let stiffest = model.rigidity / lengths.iter().cloned().fold(f64::INFINITY, f64::min);
    let lightest = masses[1..n].iter().cloned().fold(f64::INFINITY, f64::min).max(1e-300);
    let initial_regularisation = stiffest / lightest;
    let mut regularisation = initial_regularisation;
    let mut iterations = 0;
    while residual > settings.force_tolerance && iterations < settings.max_iterations {
        iterations += 1;
        model.assemble(&x, &forces, regularisation, &mut system);
        system.solve(&mut step);
        let mut accepted = false;
        let mut scale = 1.0;
        for _ in 0..30 {
            for i in 1..n {
                trial[i] = x[i] + scale * step[i - 1];
                trial[i].z = trial[i].z.max(0.0);
            }
            let trial_energy = model.energy(&trial);
            if trial_energy <= energy + 1e-14 * energy.abs().max(1.0) {
                accepted = true;
                energy = trial_energy;
                break;
            }
            scale *= 0.5;
        }
        if accepted {
            x.clone_from(&trial);
            residual = model.forces(&x, &mut forces);
            regularisation *= if scale == 1.0 { 0.25 } else { 2.0 };
            // A floor keeps slack nodes in the air (zero stiffness) solvable.
            regularisation = regularisation.max(1e-12 * initial_regularisation);
        } else {
            regularisation = (regularisation * 16.0).min(1e6 * initial_regularisation);
        }
    }
    if residual > settings.force_tolerance {
        return Err(LumpedError::OutOfRange {
            name: "statics",
            value: residual,
            rule: "reach the force tolerance within max_iterations (out-of-balance force shown, N)",
        });
    }
    let (ea1, _, _) = params.rigidities();
    for i in 1..n {
        state.positions[i] = x[i];
        state.velocities[i] = DVec3::ZERO;
        state.accelerations[i] = DVec3::ZERO;
        state.earlier_accelerations[i] = DVec3::ZERO;
        if x[i].z <= 0.0 {
            state.contact[i] = Contact::Ground;
            state.normal_force[i] = -forces[i].z.min(0.0);
        } else {
            state.contact[i] = Contact::Free;
            state.normal_force[i] = 0.0;
        }
    }
    for j in 0..n {
        let t = model.tension(&x, j);
        state.tension[j] = t;
        state.inner_strain[j] = t / ea1;
    }
    Ok(StaticReport { iterations, residual })
}

struct StaticModel<'a> {
    rigidity: f64,
    gravity: f64,
    lengths: &'a [f64],
    masses: &'a [f64],
}

impl StaticModel<'_> {
    fn tension(&self, x: &[DVec3], j: usize) -> f64 {
        let stretched = (x[j + 1] - x[j]).length();
        (self.rigidity * (stretched / self.lengths[j] - 1.0)).max(0.0)
    }

    fn energy(&self, x: &[DVec3]) -> f64 {
        let n = self.lengths.len();
        let mut e = 0.0;
        for j in 0..n {
            let strain = ((x[j + 1] - x[j]).length() / self.lengths[j] - 1.0).max(0.0);
            e += 0.5 * self.rigidity * self.lengths[j] * strain * strain;
        }
        for i in 1..n {
            e += self.masses[i] * self.gravity * x[i].z;
        }
        e
    }

    /// Out-of-balance forces on the free nodes (the ground supports a grounded node that is
    /// pushed down) and their largest magnitude.
    fn forces(&self, x: &[DVec3], forces: &mut [DVec3]) -> f64 {
        let n = self.lengths.len();
        for (i, f) in forces.iter_mut().enumerate() {
            *f = DVec3::new(0.0, 0.0, -self.masses[i] * self.gravity);
        }
        for j in 0..n {
            let d = x[j + 1] - x[j];
            let length = d.length();
            if length > 0.0 {
                let pull = self.tension(x, j) / length * d;
                forces[j] += pull;
                forces[j + 1] -= pull;
            }
        }
        let mut largest: f64 = 0.0;
        for i in 1..n {
            let mut f = forces[i];
            if x[i].z <= 0.0 && f.z < 0.0 {
                f.z = 0.0;
            }
            largest = largest.max(f.length());
        }
        largest
    }

    fn assemble(&self, x: &[DVec3], forces: &[DVec3], c: f64, system: &mut BlockTridiagonal) {
        let n = self.lengths.len();
        system.reset(n - 1);
        for i in 1..n {
            system.diagonal[i - 1] = DMat3::from_diagonal(DVec3::splat(c * self.masses[i]));
            system.rhs[i - 1] = forces[i];
        }
        for j in 0..n {
            let d = x[j + 1] - x[j];
            let length = d.length();
            let t = self.tension(x, j);
            if length <= 0.0 || t <= 0.0 {
                continue;
            }
            let e = d / length;
            let axial = self.rigidity / self.lengths[j];
            let geometric = t / length;
            let k = DMat3::from_diagonal(DVec3::splat(geometric))
                + DMat3::from_cols(e * e.x, e * e.y, e * e.z) * (axial - geometric);
            let (a, b) = (j, j + 1);
            if a >= 1 {
                system.diagonal[a - 1] += k;
            }
            if b < n {
                system.diagonal[b - 1] += k;
            }
            if a >= 1 && b < n {
                system.upper[a - 1] -= k;
                system.lower[a - 1] -= k;
            }
        }
        for i in 1..n {
            if x[i].z <= 0.0 && forces[i].z <= 0.0 {
                system.prescribe(i - 1, 2, 0.0);
            }
        }
    }
}
