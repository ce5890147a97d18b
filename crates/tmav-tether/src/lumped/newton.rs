//! The Newton passes of one implicit tether step: the segments' linear models, the rows of the
//! block-tridiagonal system, the ground contacts and the acceptance test.
//!
//! A pass solves the linear system built from one linear model per segment (its force and
//! Jacobian at some linearisation point), the nodes' inertia, the drag (linear in the nodes'
//! velocities, frozen about the predictor) and the ground's friction and constraints. The step is
//! accepted when every segment's exact force at the solution matches its linear model within
//! `tension_tolerance` and no contact changed: the solution then satisfies the nonlinear step
//! equations to within that tolerance on each segment, wherever each model was linearised.
//! That freedom makes the passes after the first cheap: a segment whose model still holds keeps
//! it, only the segments whose models failed are linearised again at the new iterate, and only
//! the rows they (and the ground's nodes) touch are rebuilt; as the rows are eliminated from the
//! top, a change at the winch or on the ground (the bottom) is eliminated again from the highest
//! changed row down. See `docs/lumped-tether.md` ("Newton passes") and docs/performance.md.

use glam::{DMat3, DVec3};

use super::row_system::{Row, RowSystem};
use super::state::Contact;
use super::step::{AirVelocity, FRICTION_SLIP_SPEED, SegmentLaw, outer};

/// Newton passes taken as full steps before backtracking guards against cycling.
const FULL_NEWTON_PASSES: usize = 3;

/// A segment whose linear model is off by more than this fraction of the tolerance at an
/// iterate that is not accepted is linearised again there (the others keep their models).
const REFRESH_FRACTION: f64 = 0.25;

/// A segment slack at the start of the step whose chord is at least this fraction of its
/// unstretched length is linearised on its taut branch until a pass finds it slack.
const NEAR_TAUT: f64 = 0.99;

/// One segment's linear model: force on its lower node
/// `force + stiffness (change - linearised_change)`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct SegmentModel {
    force: DVec3,
    stiffness: DMat3,
    linearised_change: DVec3,
    /// `force - stiffness linearised_change`: the model's constant part, N.
    known: DVec3,
}

impl Default for SegmentModel {
    fn default() -> Self {
        Self {
            force: DVec3::ZERO,
            stiffness: DMat3::ZERO,
            linearised_change: DVec3::ZERO,
            known: DVec3::ZERO,
        }
    }
}

/// A grounded node's friction model: `force - block (d - point)` for its displacement `d`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct FrictionModel {
    /// The friction limit `mu_f N` the model was built with, N.
    limit: f64,
    point: DVec3,
    force: DVec3,
    block: DMat3,
}

/// What a node's row holds that stays fixed over the step: inertia and gravity, and the drag of
/// the two segments beside it (linear in the displacements with the model frozen).
#[derive(Clone, Copy, Debug, PartialEq)]
struct FixedRow {
    diagonal: DMat3,
    rhs: DVec3,
}

/// Reusable buffers of a step (kept in the state so a step does not allocate).
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Scratch {
    system: RowSystem,
    /// The rows without the ground's constraints: the ground's reactions and the residual.
    unconstrained: Vec<Row>,
    pub(super) solution: Vec<DVec3>,
    pub(super) delta: Vec<DVec3>,
    pub(super) mass: Vec<f64>,
    models: Vec<SegmentModel>,
    /// Each segment's force law over the step.
    pub(super) laws: Vec<SegmentLaw>,
    pub(super) start_direction: Vec<DVec3>,
    pub(super) start_length: Vec<f64>,
    fixed: Vec<FixedRow>,
    /// Each node's friction model (grounded nodes only).
    friction: Vec<FrictionModel>,
    /// Each segment's drag Jacobian in its end nodes' displacements (a quarter on each pair).
    drag_block: Vec<DMat3>,
    /// Each node's alpha-point velocity at the predictor (the drag's linearisation point).
    node_velocity: Vec<DVec3>,
    previous: Vec<DVec3>,
    /// Contact changes of each node in the current step.
    flips: Vec<u8>,
    /// Segments linearised on their taut branch even where the iterate has them slack.
    taut_hint: Vec<bool>,
    /// Segments to linearise again before the next pass.
    stale: Vec<bool>,
    /// Rows to rebuild before the next pass.
    dirty: Vec<bool>,
    pub(super) contact: Vec<Contact>,
    pub(super) normal: Vec<f64>,
    pub(super) positions: Vec<DVec3>,
    pub(super) velocities: Vec<DVec3>,
    pub(super) accelerations: Vec<DVec3>,
    pub(super) inner_strain: Vec<f64>,
    pub(super) tension: Vec<f64>,
}

/// Everything that stays fixed during one step.
pub(super) struct Step<'a> {
    pub(super) positions: &'a [DVec3],
    pub(super) velocities: &'a [DVec3],
    pub(super) accelerations: &'a [DVec3],
    pub(super) tension: &'a [f64],
    pub(super) air: &'a AirVelocity<'a>,
    pub(super) n: usize,
    pub(super) h: f64,
    pub(super) alpha_m: f64,
    pub(super) alpha_f: f64,
    pub(super) gamma: f64,
    pub(super) beta: f64,
    /// `(1 - alpha_m) / (beta h^2)`: inertia per unit mass and displacement, 1/s^2.
    pub(super) inertia: f64,
    /// `(1 - alpha_f) gamma / (beta h)`: alpha-point velocity per unit displacement, 1/s.
    pub(super) velocity_gain: f64,
    /// `1 / (beta h^2)`: end-of-step acceleration per unit displacement, 1/s^2.
    pub(super) newmark_scale: f64,
    /// The drag's normal and tangential coefficients per unit length of segment,
    /// `rho Cn d / 2` and `rho Ct pi d / 2`, kg/m^2.
    pub(super) drag_per_length: (f64, f64),
    pub(super) bottom_length: f64,
    pub(super) nominal_length: f64,
    pub(super) gravity: DVec3,
    pub(super) friction: f64,
    pub(super) top_velocity_alpha: DVec3,
    /// The anchor's alpha-point velocity (zero for a fixed winch).
    pub(super) bottom_velocity_alpha: DVec3,
    pub(super) drag_on: bool,
    pub(super) tolerance: f64,
    pub(super) max_iterations: usize,
}

impl Step<'_> {
    #[inline]
    pub(super) fn length_new(&self, j: usize) -> f64 {
        if j == 0 { self.bottom_length } else { self.nominal_length }
    }

    /// Velocity and acceleration at the end of the step of free node `i` displaced by `d`.
    #[inline]
    pub(super) fn newmark(&self, i: usize, d: DVec3) -> (DVec3, DVec3) {
        let (h, beta) = (self.h, self.beta);
        let (v, a) = (self.velocities[i], self.accelerations[i]);
        let a_new = (d - h * v - h * h * (0.5 - beta) * a) * self.newmark_scale;
        (v + h * ((1.0 - self.gamma) * a + self.gamma * a_new), a_new)
    }

    #[inline(always)]
    fn velocity_alpha(&self, i: usize, d: DVec3) -> DVec3 {
        if i == 0 {
            self.bottom_velocity_alpha
        } else if i == self.n {
            self.top_velocity_alpha
        } else {
            let (v_new, _) = self.newmark(i, d);
            self.alpha_f * self.velocities[i] + (1.0 - self.alpha_f) * v_new
        }
    }

    /// Runs the passes from the predictor in `s.delta`; leaves the accepted (or last) iterate
    /// in `s.delta` and returns the number of passes and whether the step converged.
    pub(super) fn solve(&self, s: &mut Scratch) -> (usize, bool) {
        let n = self.n;
        if n == 1 {
            return (0, true);
        }
        self.prepare(s);
        self.project(s);
        self.fix_rows(s);
        self.relinearise_all(s, false);
        let mut passes = 0;
        while passes < self.max_iterations {
            passes += 1;
            let mut solution = std::mem::take(&mut s.solution);
            s.system.back_substitute(&mut solution);
            let contact_changed = self.update_contacts(s, &solution, passes);
            let holds = self.mark_stale_models(s, &solution);
            if !contact_changed && holds {
                s.delta[1..n].copy_from_slice(&solution);
                s.solution = solution;
                return (passes, true);
            }
            if contact_changed || passes < FULL_NEWTON_PASSES {
                s.delta[1..n].copy_from_slice(&solution);
                self.project(s);
                self.relinearise_stale(s);
            } else {
                self.backtrack(s, &solution);
            }
            s.solution = solution;
        }
        (passes, false)
    }

    /// Sizes the buffers and sets the first linearisation's taut hints.
    fn prepare(&self, s: &mut Scratch) {
        let n = self.n;
        s.system.resize(n - 1);
        s.unconstrained.resize(n - 1, Row::default());
        s.models.clear();
        s.models.resize(n, SegmentModel::default());
        s.flips.clear();
        s.flips.resize(n + 1, 0);
        s.stale.clear();
        s.stale.resize(n, false);
        s.dirty.clear();
        s.dirty.resize(n + 1, false);
        s.friction.clear();
        s.friction.resize(n + 1, FrictionModel::default());
        s.taut_hint.clear();
        for j in 0..n {
            let near_taut = s.start_length[j] >= NEAR_TAUT * self.length_new(j);
            s.taut_hint.push(self.tension[j] > 0.0 || near_taut);
        }
    }

    /// Puts the grounded nodes of the iterate on the ground.
    fn project(&self, s: &mut Scratch) {
        for i in 1..self.n {
            if s.contact[i].on_ground() {
                s.delta[i].z = -self.positions[i].z;
            }
        }
    }

    /// Inertia, gravity and drag of every node's row (drag linearised in the nodes'
    /// alpha-point velocities about the predictor, its direction frozen over the step: the
    /// passes keep that linear model, whose error is of the order of the square of the
    /// predictor's velocity error).
    fn fix_rows(&self, s: &mut Scratch) {
        let n = self.n;
        let (am, beta, h) = (self.alpha_m, self.beta, self.h);
        let velocity_scale = (1.0 - am) / (beta * h);
        let acceleration_scale = (1.0 - am) * (0.5 - beta) / beta - am;
        s.fixed.clear();
        s.fixed.push(FixedRow { diagonal: DMat3::ZERO, rhs: DVec3::ZERO });
        for i in 1..n {
            let mi = s.mass[i];
            let (v, a) = (self.velocities[i], self.accelerations[i]);
            let rhs = mi * (velocity_scale * v + acceleration_scale * a + self.gravity);
            let diagonal = DMat3::from_diagonal(DVec3::splat(self.inertia * mi));
            s.fixed.push(FixedRow { diagonal, rhs });
        }
        s.drag_block.clear();
        s.drag_block.resize(n, DMat3::ZERO);
        if !self.drag_on {
            return;
        }
        s.node_velocity.clear();
        for i in 0..=n {
            s.node_velocity.push(self.velocity_alpha(i, s.delta[i]));
        }
        let scale = 0.25 * self.velocity_gain;
        for j in 0..n {
            let (a, b) = (j, j + 1);
            let relative = 0.5 * (s.node_velocity[a] + s.node_velocity[b]) - self.air.segment(j);
            let (force, block) =
                self.linearised_drag(s.start_direction[j], s.start_length[j], relative, scale);
            // Half the drag on each end node, `F0 - J (relative - relative_0)`, moved to the
            // unknowns: `0.5 F0 + block (d_a0 + d_b0)` stays on the right (free nodes only).
            let (a_free, b_free) = (a >= 1, b < n);
            let mut displaced = DVec3::ZERO;
            if a_free {
                displaced += s.delta[a];
            }
            if b_free {
                displaced += s.delta[b];
            }
            let rhs = 0.5 * force + block * displaced;
            if a_free {
                s.fixed[a].diagonal += block;
                s.fixed[a].rhs += rhs;
            }
            if b_free {
                s.fixed[b].diagonal += block;
                s.fixed[b].rhs += rhs;
            }
            s.drag_block[j] = block;
        }
    }

    /// The drag of a segment (direction, stretched length) moving at `relative` to the air, and
    /// `scale` times its Jacobian in `relative` (negated), as `segment_drag` but built from its
    /// three symmetric terms: `J = p I + (2 c_t |u_t| - p) t t^T + (c_n / |u_n|) u_n u_n^T`,
    /// `p = c_n |u_n|`.
    #[inline]
    fn linearised_drag(
        &self,
        direction: DVec3,
        length: f64,
        relative: DVec3,
        scale: f64,
    ) -> (DVec3, DMat3) {
        let (normal_coefficient, tangential_coefficient) =
            (self.drag_per_length.0 * length, self.drag_per_length.1 * length);
        let along = relative.dot(direction);
        let normal = relative - along * direction;
        let normal_speed = normal.length();
        let along_speed = along.abs();
        let force = -(normal_coefficient * normal_speed) * normal
            - (tangential_coefficient * along_speed * along) * direction;
        let isotropic = scale * normal_coefficient * normal_speed;
        let axial = scale * 2.0 * tangential_coefficient * along_speed - isotropic;
        let transverse =
            if normal_speed > 1e-12 { scale * normal_coefficient / normal_speed } else { 0.0 };
        let (t, u) = (direction * axial, normal * transverse);
        let (xy, xz, yz) = (
            t.x * direction.y + u.x * normal.y,
            t.x * direction.z + u.x * normal.z,
            t.y * direction.z + u.y * normal.z,
        );
        let block = DMat3::from_cols(
            DVec3::new(isotropic + t.x * direction.x + u.x * normal.x, xy, xz),
            DVec3::new(xy, isotropic + t.y * direction.y + u.y * normal.y, yz),
            DVec3::new(xz, yz, isotropic + t.z * direction.z + u.z * normal.z),
        );
        (force, block)
    }

    /// Linearises segment `j` at the iterate `s.delta`.
    fn linearise(&self, s: &mut Scratch, j: usize) {
        let change = s.delta[j + 1] - s.delta[j];
        let (force, stiffness) =
            s.laws[j].force_and_jacobian(change, 1.0 - self.alpha_f, s.taut_hint[j]);
        let model = &mut s.models[j];
        model.force = force;
        model.stiffness = stiffness;
        model.linearised_change = change;
        model.known = force - stiffness * change;
    }

    /// Every segment and row anew at `s.delta`, eliminated from the top; with
    /// `keep_unconstrained`, every row is kept without the ground's constraints too (for the
    /// residual).
    fn relinearise_all(&self, s: &mut Scratch, keep_unconstrained: bool) {
        let n = self.n;
        for j in 0..n {
            self.linearise(s, j);
        }
        for i in 1..n {
            self.build_row(s, i, keep_unconstrained);
        }
        s.system.eliminate_from(n - 2);
    }

    /// The stale segments anew at `s.delta`, the rows they, the ground's nodes and the changed
    /// contacts touch rebuilt, and the rows from the highest of them down eliminated again.
    fn relinearise_stale(&self, s: &mut Scratch) {
        let n = self.n;
        for j in 0..n {
            if s.stale[j] {
                // A segment whose model failed is linearised where it is: slack there, slack.
                s.taut_hint[j] = false;
                self.linearise(s, j);
                s.dirty[j] = true;
                s.dirty[j + 1] = true;
                s.stale[j] = false;
            }
        }
        let mut top = None;
        for i in 1..n {
            if s.dirty[i] || s.contact[i].on_ground() {
                self.build_row(s, i, false);
                top = Some(i - 1);
            }
            s.dirty[i] = false;
        }
        s.dirty[0] = false;
        s.dirty[n] = false;
        if let Some(top) = top {
            s.system.eliminate_from(top);
        }
    }

    /// Builds free node `i`'s row from its fixed part, the models of the segments beside it and
    /// the friction at the iterate, with the ground's constraints, and keeps it without them for
    /// a grounded node (its reaction) or with `keep_unconstrained` (the backtracking's residual,
    /// after every row is rebuilt).
    fn build_row(&self, s: &mut Scratch, i: usize, keep_unconstrained: bool) {
        let n = self.n;
        let (below_model, above_model) = (&s.models[i - 1], &s.models[i]);
        let fixed = s.fixed[i];
        let mut diagonal = fixed.diagonal + below_model.stiffness + above_model.stiffness;
        let mut rhs = fixed.rhs - below_model.known + above_model.known;
        let below = if i >= 2 {
            s.drag_block[i - 1] - below_model.stiffness
        } else {
            // A moving winch below, displaced by a known amount (a fixed one adds nothing, and
            // is left out so its results keep their bits).
            if s.delta[0] != DVec3::ZERO {
                rhs += below_model.stiffness * s.delta[0];
            }
            DMat3::ZERO
        };
        let above = if i + 1 < n {
            s.drag_block[i] - above_model.stiffness
        } else {
            // The attachment point above, displaced by a known amount.
            rhs += above_model.stiffness * s.delta[n];
            DMat3::ZERO
        };
        if s.contact[i].on_ground() {
            let model = self.friction_model(s, i);
            diagonal += model.block;
            rhs += model.force + model.block * model.point;
            s.friction[i] = model;
        }
        let row = Row { diagonal, below, above, rhs };
        if keep_unconstrained || s.contact[i].on_ground() {
            s.unconstrained[i - 1] = row;
        }
        s.system.rows[i - 1] = self.constrained(s, i, row);
    }

    /// Coulomb friction on grounded node `i`, regularised below `FRICTION_SLIP_SPEED`, at the
    /// alpha-point velocity of the iterate `X`, linearised: `F(d) = F(X) - C kappa (d - X)`.
    fn friction_model(&self, s: &Scratch, i: usize) -> FrictionModel {
        let limit = self.friction * s.normal[i].max(0.0);
        let point = s.delta[i];
        if limit <= 0.0 {
            return FrictionModel { limit, point, ..FrictionModel::default() };
        }
        let sliding = super::step::horizontal(self.velocity_alpha(i, point));
        let speed = (sliding.length_squared() + FRICTION_SLIP_SPEED.powi(2)).sqrt();
        let flat = DMat3::from_diagonal(DVec3::new(1.0, 1.0, 0.0));
        let damping = (flat / speed - outer(sliding, sliding) / speed.powi(3)) * limit;
        let block = damping * self.velocity_gain;
        FrictionModel { limit, point, force: -limit * sliding / speed, block }
    }

    /// The regularised friction of limit `limit` on free node `i` displaced by `d`.
    fn friction_force(&self, i: usize, limit: f64, d: DVec3) -> DVec3 {
        let sliding = super::step::horizontal(self.velocity_alpha(i, d));
        let speed = (sliding.length_squared() + FRICTION_SLIP_SPEED.powi(2)).sqrt();
        -limit * sliding / speed
    }

    /// Row `row` of node `i` with the ground's constraints: a grounded node's vertical
    /// displacement is prescribed (its equation becomes the identity and its column moves to
    /// the right-hand sides), so the ground's reaction is the multiplier.
    fn constrained(&self, s: &Scratch, i: usize, mut row: Row) -> Row {
        let n = self.n;
        let prescribed = |node: usize| -self.positions[node].z;
        if i >= 2 && s.contact[i - 1].on_ground() {
            row.rhs -= row.below.z_axis * prescribed(i - 1);
            row.below.z_axis = DVec3::ZERO;
        }
        if i + 1 < n && s.contact[i + 1].on_ground() {
            row.rhs -= row.above.z_axis * prescribed(i + 1);
            row.above.z_axis = DVec3::ZERO;
        }
        if s.contact[i].on_ground() {
            let value = prescribed(i);
            row.rhs -= row.diagonal.z_axis * value;
            row.diagonal.z_axis = DVec3::ZERO;
            for m in [&mut row.diagonal, &mut row.below, &mut row.above] {
                m.x_axis.z = 0.0;
                m.y_axis.z = 0.0;
                m.z_axis.z = 0.0;
            }
            row.diagonal.z_axis = DVec3::Z;
            row.rhs.z = value;
        }
        row
    }

    /// Largest out-of-balance force on a free degree of freedom at `s.delta`, with every
    /// segment linearised there, N.
    fn residual(&self, s: &Scratch) -> f64 {
        let free = &s.delta[1..self.n];
        let mut largest: f64 = 0.0;
        for i in 1..self.n {
            let mut r = s.unconstrained[i - 1].residual(i - 1, free);
            if s.contact[i].on_ground() {
                r.z = 0.0;
            }
            largest = largest.max(r.length());
        }
        largest
    }

    /// Backtracking on the largest out-of-balance force, from `s.delta` towards the pass's
    /// `solution`: Newton on the piecewise-smooth tension law can cycle where segments go taut
    /// and slack in turn. Every trial point is linearised afresh.
    fn backtrack(&self, s: &mut Scratch, solution: &[DVec3]) {
        let n = self.n;
        self.relinearise_all(s, true);
        let start = self.residual(s);
        s.previous.clone_from(&s.delta);
        let mut scale = 1.0;
        loop {
            for i in 1..n {
                s.delta[i] = s.previous[i] + scale * (solution[i - 1] - s.previous[i]);
            }
            self.project(s);
            self.relinearise_all(s, true);
            if self.residual(s) <= (1.0 - 1e-4 * scale) * start || scale < 1.0 / 64.0 {
                break;
            }
            scale *= 0.5;
        }
    }

    /// Updates the contact of every free node from the pass's solution `y` (free nodes only):
    /// touch-down where a node would go below the ground, lift-off where the ground would have
    /// to pull, and the normal force that sets the friction. Returns whether anything changed
    /// enough to need another pass (and marks the rows to rebuild). A node may touch down or
    /// lift off at most twice in a step, and the normal force is refined only in the first
    /// three passes, so a grazing node cannot make the passes cycle.
    fn update_contacts(&self, s: &mut Scratch, y: &[DVec3], pass: usize) -> bool {
        let mut changed = false;
        for i in 1..self.n {
            if s.flips[i] >= 2 {
                continue;
            }
            if !s.contact[i].on_ground() {
                if self.positions[i].z + y[i - 1].z < 0.0 {
                    s.contact[i] = Contact::Ground;
                    s.flips[i] += 1;
                    changed = true;
                    s.dirty[i - 1..=i + 1].fill(true);
                }
                continue;
            }
            let normal = s.unconstrained[i - 1].residual(i - 1, y).z;
            if normal < 0.0 {
                s.contact[i] = Contact::Free;
                s.normal[i] = 0.0;
                s.flips[i] += 1;
                changed = true;
                s.dirty[i - 1..=i + 1].fill(true);
                continue;
            }
            if pass <= 3 && self.friction * (normal - s.normal[i]).abs() > self.tolerance {
                changed = true;
            }
            s.normal[i] = normal;
        }
        changed
    }

    /// Whether every segment's exact force, and every grounded node's friction, at `y` (free
    /// nodes) matches its model within the tolerance (then `y` solves the nonlinear step);
    /// marks the segment models to linearise again.
    fn mark_stale_models(&self, s: &mut Scratch, y: &[DVec3]) -> bool {
        let n = self.n;
        let tolerance_squared = self.tolerance * self.tolerance;
        let refresh_squared = tolerance_squared * REFRESH_FRACTION * REFRESH_FRACTION;
        let one_af = 1.0 - self.alpha_f;
        let mut holds = true;
        let mut lower = s.delta[0];
        for j in 0..n {
            let upper = if j + 1 == n { s.delta[n] } else { y[j] };
            let change = upper - lower;
            lower = upper;
            let exact = s.laws[j].force(change, one_af);
            let model = &s.models[j];
            let error = (exact - model.known - model.stiffness * change).length_squared();
            holds &= error <= tolerance_squared;
            s.stale[j] = error > refresh_squared;
        }
        // The friction models too: rebuilt at every pass, they must hold at the solution.
        for i in 1..n {
            let model = &s.friction[i];
            if s.contact[i].on_ground() && model.limit > 0.0 {
                let d = y[i - 1];
                let linear = model.force - model.block * (d - model.point);
                let exact = self.friction_force(i, model.limit, d);
                holds &= (exact - linear).length_squared() <= tolerance_squared;
            }
        }
        holds
    }
}
