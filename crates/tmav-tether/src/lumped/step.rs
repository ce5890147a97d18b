//! One step of the lumped-mass tether: generalised-alpha in time, Newton with an active set for
//! slack segments and ground contact, one block-tridiagonal solve per pass (O(n)).
//!
//! The unknowns are the displacements `dr` of the free nodes over the step. The nodes obey
//! `M a_(n+1-am) = F(r_(n+1-af), v_(n+1-af))` with the Newmark updates of Chung and Hulbert;
//! each segment's inner strain follows the trapezoidal rule, which is linear in the segment's
//! end-of-step strain and so is eliminated segment by segment: the tension at the end of the
//! step is `K_eps strain - B` (taut) with `K_eps` between `q E2` (short steps) and the static
//! rigidity (long ones). See `docs/lumped-tether.md` for the derivation and its limits.

use glam::{DMat3, DVec3};

use super::newton::Step;
use super::state::{LumpedState, check_top};
use super::{LumpedError, LumpedParams, winch};

/// The prescribed motion of an end node at the end of a step: the attachment point (the top
/// node), or a moving winch (the anchor, [`AnchorMotion`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TopMotion {
    /// Position, inertial, m.
    pub position: DVec3,
    /// Velocity, inertial, m/s.
    pub velocity: DVec3,
}

/// The prescribed motion of the anchor node (a winch on a moving base) at the end of a step.
pub type AnchorMotion = TopMotion;

/// The air's velocity over the tether during a step (wind), inertial, m/s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AirVelocity<'a> {
    /// The same everywhere.
    Uniform(DVec3),
    /// One value per node, anchor first (as many as the tether has nodes at the step's start);
    /// a segment sees the mean of its two nodes'.
    PerNode(&'a [DVec3]),
}

impl AirVelocity<'_> {
    fn check(&self, nodes: usize) -> Result<(), LumpedError> {
        match self {
            AirVelocity::Uniform(w) => {
                if w.is_finite() {
                    Ok(())
                } else {
                    Err(LumpedError::NotFinite("air velocity"))
                }
            }
            AirVelocity::PerNode(values) => {
                if values.len() != nodes {
                    return Err(LumpedError::AirVelocityCount {
                        expected: nodes,
                        got: values.len(),
                    });
                }
                if values.iter().any(|w| !w.is_finite()) {
                    return Err(LumpedError::NotFinite("air velocity"));
                }
                Ok(())
            }
        }
    }

    #[inline]
    pub(super) fn segment(&self, j: usize) -> DVec3 {
        match self {
            AirVelocity::Uniform(w) => *w,
            AirVelocity::PerNode(values) => 0.5 * (values[j] + values[j + 1]),
        }
    }

    #[inline]
    fn top_segment(&self) -> DVec3 {
        match self {
            AirVelocity::Uniform(w) => *w,
            AirVelocity::PerNode(values) => {
                let n = values.len();
                0.5 * (values[n - 2] + values[n - 1])
            }
        }
    }
}

/// What the tether does to its ends after a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TetherOutput {
    /// Force on the attachment point, inertial, N: the top segment's tension, the weight of
    /// the top node's mass and its share of the top segment's drag. The top node's inertia is
    /// not included: its mass, [`TetherOutput::attached_mass`], moves with the attachment point.
    pub force_on_attachment: DVec3,
    /// Tension at the winch, N: what a load cell there reads, the bottom segment's tension
    /// extrapolated to the anchor along the line, `max(0, T0 - m_anchor g t0_z)`.
    pub tension_winch: f64,
    /// Tension at the vehicle, N: the magnitude of the force on the attachment point.
    pub tension_vehicle: f64,
    /// Mass lumped at the attachment point (half the top segment), kg.
    pub attached_mass: f64,
    /// Deployed length, m.
    pub deployed_length: f64,
    /// Reel-in speed of the winch, m/s.
    pub reel_in_speed: f64,
    /// Newton / active-set passes of the step (0 for a reading without a step).
    pub iterations: usize,
}

/// Sliding speed below which Coulomb friction is regularised into a stiff viscous law, m/s:
/// `F = -mu N v / sqrt(|v|^2 + v_s^2)`. Smooth and monotone, so the implicit step handles it
/// in its Newton passes; the price is creep at rest under a tangential load below the friction
/// limit, at `v_s r / sqrt(1 - r^2)` for a load `r mu N` (0.6 mm/s at half the limit).
pub const FRICTION_SLIP_SPEED: f64 = 1e-3;

/// Segment geometry below which a direction is undefined (coincident nodes of a pile), m.
pub(super) const TINY_LENGTH: f64 = 1e-12;

/// Advances the tether by `dt` with the attachment point arriving at `top` at the end of the
/// step (the caller's vehicle has already stepped), under `air` and a held winch reel-in
/// command `reel_in_command` (m/s, positive reels in). Returns the forces and tensions at the
/// end of the step. The cost is O(n) per Newton pass; usually one pass suffices.
///
/// Errors (the state is then left as it was): a non-positive `dt`, non-finite inputs, a
/// per-node air velocity of the wrong length, an attachment point out of reach, a winch that
/// moves more than a fifth of a segment in one step, a segment past the strain limit.
pub fn advance(
    params: &LumpedParams,
    state: &mut LumpedState,
    dt: f64,
    top: TopMotion,
    air: AirVelocity<'_>,
    reel_in_command: f64,
) -> Result<TetherOutput, LumpedError> {
    let anchor = AnchorMotion { position: params.config().anchor, velocity: DVec3::ZERO };
    advance_with_anchor(params, state, dt, anchor, top, air, reel_in_command)
}

/// [`advance`] with the anchor moving too: the winch on a moving base arrives at `anchor` at
/// the end of the step (its node is prescribed like the top's, and the tether's material
/// leaves and joins the drum at the reel speed relative to it). A fixed anchor (the
/// configuration's, at rest) gives [`advance`]'s results bit for bit.
pub fn advance_with_anchor(
    params: &LumpedParams,
    state: &mut LumpedState,
    dt: f64,
    anchor: AnchorMotion,
    top: TopMotion,
    air: AirVelocity<'_>,
    reel_in_command: f64,
) -> Result<TetherOutput, LumpedError> {
    if !(anchor.position.is_finite() && anchor.velocity.is_finite()) {
        return Err(LumpedError::NotFinite("anchor motion"));
    }
    if !(dt.is_finite() && dt > 0.0) {
        return Err(LumpedError::NotPositive("dt", dt));
    }
    if !reel_in_command.is_finite() {
        return Err(LumpedError::NotFinite("winch reel-in command"));
    }
    air.check(state.node_count())?;
    let config = params.config();
    let (new_length, new_speed) = winch::drive(
        &config.winch,
        state.deployed_length,
        state.reel_in_speed,
        reel_in_command,
        dt,
    );
    let change = new_length - state.deployed_length;
    let allowed = 0.2 * params.segment_length();
    if change.abs() > allowed {
        return Err(LumpedError::WinchStepTooLong { change, allowed });
    }
    check_top(params, anchor.position, new_length, top.position, top.velocity)?;
    let converged = solve_step(params, state, dt, &anchor, &top, &air, new_length)?;
    commit(state);
    state.deployed_length = new_length;
    state.reel_in_speed = new_speed;
    if !converged {
        state.unconverged_steps += 1;
    }
    winch::manage_nodes(params, state);
    let mut out = output(params, state, air);
    out.iterations = state.last_iterations;
    Ok(out)
}

/// The forces and tensions at the current state (no step), under `air`.
#[must_use]
pub fn output(params: &LumpedParams, state: &LumpedState, air: AirVelocity<'_>) -> TetherOutput {
    let n = state.segment_count();
    let config = params.config();
    let g = params.gravity_vector();
    let p = &state.positions;
    let v = &state.velocities;
    let top_vector = p[n] - p[n - 1];
    let top_length = top_vector.length();
    let top_direction =
        if top_length > TINY_LENGTH { top_vector / top_length } else { DVec3::ZERO };
    let attached_mass = state.node_mass(params, n);
    let drag = segment_drag(
        params,
        top_direction,
        top_length,
        0.5 * (v[n - 1] + v[n]) - air.top_segment(),
    )
    .0;
    let force = -state.tension[n - 1] * top_direction + attached_mass * g + 0.5 * drag;
    let bottom_vector = p[1] - p[0];
    let bottom_length = bottom_vector.length();
    let bottom_up = if bottom_length > TINY_LENGTH { bottom_vector.z / bottom_length } else { 0.0 };
    let anchor_mass = state.node_mass(params, 0);
    let tension_winch = (state.tension[0] - anchor_mass * config.gravity * bottom_up).max(0.0);
    TetherOutput {
        force_on_attachment: force,
        tension_winch,
        tension_vehicle: force.length(),
        attached_mass,
        deployed_length: state.deployed_length,
        reel_in_speed: state.reel_in_speed,
        iterations: 0,
    }
}

/// The drag's normal and tangential coefficients per unit length of segment, kg/m^2.
pub(super) fn drag_per_length(params: &LumpedParams) -> (f64, f64) {
    let config = params.config();
    let drag = &config.drag;
    let diameter = config.material.diameter();
    (
        0.5 * drag.air_density * drag.normal * diameter,
        0.5 * drag.air_density * drag.tangential * std::f64::consts::PI * diameter,
    )
}

/// Drag force on a segment (direction, stretched length) moving at `relative` to the air, and
/// its Jacobian with respect to `relative` (negated: positive semi-definite).
#[inline]
pub(super) fn segment_drag(
    params: &LumpedParams,
    direction: DVec3,
    length: f64,
    relative: DVec3,
) -> (DVec3, DMat3) {
    let (normal_per_length, tangential_per_length) = drag_per_length(params);
    let normal_coefficient = normal_per_length * length;
    let tangential_coefficient = tangential_per_length * length;
    if normal_coefficient == 0.0 && tangential_coefficient == 0.0 {
        return (DVec3::ZERO, DMat3::ZERO);
    }
    let along = relative.dot(direction);
    let tangential = along * direction;
    let normal = relative - tangential;
    let normal_speed = normal.length();
    let force = -normal_coefficient * normal_speed * normal
        - tangential_coefficient * along.abs() * tangential;
    let axis = outer(direction, direction);
    let mut jacobian = (DMat3::IDENTITY - axis) * (normal_coefficient * normal_speed)
        + axis * (2.0 * tangential_coefficient * along.abs());
    if normal_speed > 1e-12 {
        jacobian += outer(normal, normal) * (normal_coefficient / normal_speed);
    }
    (force, jacobian)
}

#[inline]
pub(super) fn outer(a: DVec3, b: DVec3) -> DMat3 {
    DMat3::from_cols(a * b.x, a * b.y, a * b.z)
}

#[inline]
pub(super) fn horizontal(v: DVec3) -> DVec3 {
    DVec3::new(v.x, v.y, 0.0)
}

/// Solves one step into the scratch buffers; returns whether the passes converged.
fn solve_step(
    params: &LumpedParams,
    state: &mut LumpedState,
    h: f64,
    anchor: &AnchorMotion,
    top: &TopMotion,
    air: &AirVelocity<'_>,
    new_length: f64,
) -> Result<bool, LumpedError> {
    let config = params.config();
    let n = state.segment_count();
    let l0 = params.segment_length();
    let alpha = *params.alpha();
    let (am, af, gamma, beta) = (alpha.alpha_m, alpha.alpha_f, alpha.gamma, alpha.beta);
    let one_af = 1.0 - af;
    let bottom_now = state.bottom_length(params);
    let bottom_new = new_length - (n - 1) as f64 * l0;
    let bottom_alpha = bottom_now + one_af * (bottom_new - bottom_now);
    let length_alpha = |j: usize| if j == 0 { bottom_alpha } else { l0 };
    let mu = config.linear_density;
    let (ea1, ea2, viscous) = params.rigidities();
    // Trapezoidal inner strain: x1' = (T - EA1 x1)/(eta A), eliminated per segment.
    let c_half = h / (2.0 * viscous);
    let denominator = 1.0 + c_half * (ea1 + ea2);
    let k_eps = ea2 * (1.0 + c_half * ea1) / denominator;

    let LumpedState {
        positions,
        velocities,
        accelerations,
        earlier_accelerations,
        inner_strain,
        tension,
        contact,
        normal_force,
        scratch: s,
        last_iterations,
        ..
    } = state;

    s.mass.clear();
    s.mass.extend((0..=n).map(|i| {
        let below = if i > 0 { length_alpha(i - 1) } else { 0.0 };
        let above = if i < n { length_alpha(i) } else { 0.0 };
        0.5 * mu * (below + above)
    }));
    s.start_direction.clear();
    s.start_length.clear();
    s.laws.clear();
    for j in 0..n {
        let d = positions[j + 1] - positions[j];
        let length = d.length();
        s.start_length.push(length);
        s.start_direction.push(if length > TINY_LENGTH { d / length } else { DVec3::ZERO });
        let history =
            ea2 * (inner_strain[j] + c_half * (tension[j] - ea1 * inner_strain[j])) / denominator;
        let length_new = if j == 0 { bottom_new } else { l0 };
        s.laws.push(SegmentLaw::new(d, length, tension[j], length_new, history, k_eps, af));
    }
    s.contact.clone_from(contact);
    s.normal.clone_from(normal_force);
    let step = Step {
        positions,
        velocities,
        accelerations,
        tension,
        air,
        n,
        h,
        alpha_m: am,
        alpha_f: af,
        gamma,
        beta,
        inertia: (1.0 - am) / (beta * h * h),
        velocity_gain: one_af * gamma / (beta * h),
        newmark_scale: 1.0 / (beta * h * h),
        drag_per_length: drag_per_length(params),
        bottom_length: bottom_new,
        nominal_length: l0,
        gravity: params.gravity_vector(),
        friction: config.ground_friction,
        top_velocity_alpha: af * velocities[n] + one_af * top.velocity,
        bottom_velocity_alpha: af * velocities[0] + one_af * anchor.velocity,
        drag_on: config.drag.air_density > 0.0
            && (config.drag.normal > 0.0 || config.drag.tangential > 0.0),
        tolerance: config.integration.tension_tolerance,
        max_iterations: config.integration.max_iterations,
    };

    // Predictor: the acceleration over the step is the one a step earlier (exact for a
    // constant acceleration and for an oscillation at the step's Nyquist frequency, which the
    // winch's chatter and the scheme's damping of the unresolved modes both produce; the
    // passes put contact nodes on the ground).
    s.delta.clear();
    s.delta.resize(n + 1, DVec3::ZERO);
    s.delta[n] = top.position - positions[n];
    s.delta[0] = anchor.position - positions[0];
    for i in 1..n {
        s.delta[i] = h * velocities[i] + 0.5 * h * h * earlier_accelerations[i];
    }
    let (passes, converged) = step.solve(s);
    *last_iterations = passes;

    // ---- the new state ----
    s.positions.clear();
    s.velocities.clear();
    s.accelerations.clear();
    s.positions.push(anchor.position);
    s.velocities.push(anchor.velocity);
    s.accelerations.push((anchor.velocity - velocities[0]) / h);
    for i in 1..n {
        let d = s.delta[i];
        let (mut v_new, mut a_new) = step.newmark(i, d);
        let mut p_new = positions[i] + d;
        if s.contact[i].on_ground() {
            p_new.z = 0.0;
            v_new.z = 0.0;
            a_new.z = 0.0;
        }
        s.positions.push(p_new);
        s.velocities.push(v_new);
        s.accelerations.push(a_new);
    }
    s.positions.push(top.position);
    s.velocities.push(top.velocity);
    s.accelerations.push((top.velocity - velocities[n]) / h);
    s.inner_strain.clear();
    s.tension.clear();
    for j in 0..n {
        let length = step.length_new(j);
        let strain = (s.positions[j + 1] - s.positions[j]).length() / length - 1.0;
        if strain > config.max_strain {
            return Err(LumpedError::Overstretched {
                segment: j,
                strain,
                max_strain: config.max_strain,
            });
        }
        let rate_now = tension[j] - ea1 * inner_strain[j];
        let taut_inner = (inner_strain[j] + c_half * (rate_now + ea2 * strain)) / denominator;
        let taut_tension = ea2 * (strain - taut_inner);
        if taut_tension > 0.0 {
            s.inner_strain.push(taut_inner);
            s.tension.push(taut_tension);
        } else {
            s.inner_strain.push((inner_strain[j] + c_half * rate_now) / (1.0 + c_half * ea1));
            s.tension.push(0.0);
        }
    }
    for i in 0..=n {
        if !s.contact[i].on_ground() {
            s.normal[i] = 0.0;
        }
    }
    Ok(converged)
}

/// The force law of one segment over a step, as a function of the change of its vector.
///
/// Force on the lower node: `T_alpha w`, with
/// `T_alpha = max(0, alpha_f T_n + (1 - alpha_f) (K_eps strain_(n+1) - B))` (the generalised-
/// alpha blend of the start and end tensions, cut at zero: continuous and monotone, so slack
/// and taut need no switching, and a segment that goes slack within a step gives back no more
/// energy than it stored) and the direction
/// `w = (alpha_f d_n + (1 - alpha_f) d_(n+1)) / (alpha_f l_n + (1 - alpha_f) l_(n+1))`, which
/// for `rho_inf = 1` is Gonzalez's discrete gradient: the force then does exactly the work
/// `T_alpha (l_(n+1) - l_n)`, so an elastic tether conserves energy through any rotation.
///
/// Stored with what stays fixed over the step folded in: with `l = l_(n+1)`,
/// `T_alpha = tension_at_zero + tension_slope l` and the denominator of `w` is
/// `weight_at_zero + (1 - alpha_f) l`; its numerator is `d_n + (1 - alpha_f) change`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct SegmentLaw {
    /// `d_n`, the segment's vector at the start of the step, m.
    pub(super) start: DVec3,
    /// `alpha_f T_n - (1 - alpha_f) (K_eps + B)`, N.
    pub(super) tension_at_zero: f64,
    /// `(1 - alpha_f) K_eps / l_u` with `l_u` the unstretched length at the end of the step, N/m.
    pub(super) tension_slope: f64,
    /// `alpha_f l_n`, m.
    pub(super) weight_at_zero: f64,
}

impl SegmentLaw {
    /// The law of a segment from its vector `start` (length `start_length`) and tension
    /// `start_tension` at the start of the step, its unstretched length `length` at the end and
    /// its history term `history` (`B`), with `K_eps` = `k_eps` and `alpha_f` = `af`.
    #[inline]
    pub(super) fn new(
        start: DVec3,
        start_length: f64,
        start_tension: f64,
        length: f64,
        history: f64,
        k_eps: f64,
        af: f64,
    ) -> Self {
        let one_af = 1.0 - af;
        Self {
            start,
            tension_at_zero: af * start_tension - one_af * (k_eps + history),
            tension_slope: one_af * k_eps / length,
            weight_at_zero: af * start_length,
        }
    }

    /// The force on the lower node, with `one_af` = `1 - alpha_f`.
    #[inline]
    pub(super) fn force(&self, change: DVec3, one_af: f64) -> DVec3 {
        let end_length = (self.start + change).length();
        let blended = self.tension_at_zero + self.tension_slope * end_length;
        let weight = self.weight_at_zero + one_af * end_length;
        if blended > 0.0 && weight > TINY_LENGTH {
            (self.start + one_af * change) * (blended / weight)
        } else {
            DVec3::ZERO
        }
    }

    /// The force and its Jacobian in the change (exact: the blended tension's gradient
    /// along the end-of-step direction, and the rotation of `w`). With `taut_hint`, a segment
    /// whose blended tension is not positive is linearised on its taut branch instead: the
    /// unclamped (compressive) tension along `w` and its axial stiffness, without the
    /// geometric term, which for a compression would weaken the pivots.
    #[inline]
    pub(super) fn force_and_jacobian(
        &self,
        change: DVec3,
        one_af: f64,
        taut_hint: bool,
    ) -> (DVec3, DMat3) {
        let end = self.start + change;
        let end_length = end.length();
        let unclamped = self.tension_at_zero + self.tension_slope * end_length;
        let weight = self.weight_at_zero + one_af * end_length;
        if weight <= TINY_LENGTH || (unclamped <= 0.0 && !taut_hint) {
            return (DVec3::ZERO, DMat3::ZERO);
        }
        let direction = (self.start + one_af * change) * weight.recip();
        let end_direction = end.normalize_or_zero();
        // d(T w)/d(change) = w (dT/dl) t^T + T (I - w t^T)/D, with dT/dl = (1-af) K_eps / l
        // and dD/dl = (1-af).
        let geometric = one_af * unclamped.max(0.0) / weight;
        let jacobian = DMat3::from_diagonal(DVec3::splat(geometric))
            + outer(direction, end_direction) * (self.tension_slope - geometric);
        (unclamped * direction, jacobian)
    }
}

/// Moves the scratch's new state into the state.
fn commit(state: &mut LumpedState) {
    let s = &mut state.scratch;
    std::mem::swap(&mut state.positions, &mut s.positions);
    std::mem::swap(&mut state.velocities, &mut s.velocities);
    // The accelerations at the start of this step become the earlier ones.
    std::mem::swap(&mut state.earlier_accelerations, &mut state.accelerations);
    std::mem::swap(&mut state.accelerations, &mut s.accelerations);
    std::mem::swap(&mut state.inner_strain, &mut s.inner_strain);
    std::mem::swap(&mut state.tension, &mut s.tension);
    std::mem::swap(&mut state.contact, &mut s.contact);
    std::mem::swap(&mut state.normal_force, &mut s.normal);
}
