//! The integrated state of a lumped-mass tether: nodes, segment inner states, winch.

use glam::DVec3;

use super::newton::Scratch;
use super::step::{AnchorMotion, TopMotion};
use super::{LumpedError, LumpedParams};

/// How a node touches the ground `z = 0`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Contact {
    /// In the air (or the anchor and the attachment point, which are prescribed).
    Free,
    /// On the ground: held at `z = 0` by the ground's reaction, and resisted by Coulomb
    /// friction as it slides (see `docs/lumped-tether.md` for the regularisation at rest).
    Ground,
}

impl Contact {
    /// Whether the node is on the ground.
    #[must_use]
    pub fn on_ground(&self) -> bool {
        matches!(self, Contact::Ground)
    }
}

/// The state of a lumped-mass tether. Nodes are numbered from the winch: node 0 is the anchor,
/// node `n` (the last) the attachment point; segment `j` joins nodes `j` and `j + 1`, so
/// segment 0 is the bottom one, the only one whose unstretched length changes with the winch.
#[derive(Clone, Debug, PartialEq)]
pub struct LumpedState {
    pub(crate) positions: Vec<DVec3>,
    pub(crate) velocities: Vec<DVec3>,
    /// Accelerations, a state of the generalised-alpha scheme.
    pub(crate) accelerations: Vec<DVec3>,
    /// The accelerations one step earlier, at the start of the last step (the predictor's: see
    /// `docs/lumped-tether.md`, "Newton passes"); the current ones before any step.
    pub(crate) earlier_accelerations: Vec<DVec3>,
    /// Inner strain `x1 / l` of the `ka || da` part of each segment (length-independent, so the
    /// bottom segment keeps it while the winch changes its length).
    pub(crate) inner_strain: Vec<f64>,
    /// Tension of each segment, N.
    pub(crate) tension: Vec<f64>,
    pub(crate) contact: Vec<Contact>,
    /// Ground reaction on each node from the last step, N.
    pub(crate) normal_force: Vec<f64>,
    pub(crate) deployed_length: f64,
    pub(crate) reel_in_speed: f64,
    pub(crate) last_iterations: usize,
    pub(crate) unconverged_steps: u64,
    pub(crate) scratch: Scratch,
}

/// Mechanical energy of the tether (the attached top node's share belongs to the vehicle).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TetherEnergy {
    /// Kinetic energy of the free nodes, J.
    pub kinetic: f64,
    /// Gravitational energy of the free nodes (zero at `z = 0`), J.
    pub gravitational: f64,
    /// Energy in the two springs of every segment, J.
    pub elastic: f64,
}

impl TetherEnergy {
    /// The sum, J.
    #[must_use]
    pub fn total(&self) -> f64 {
        self.kinetic + self.gravitational + self.elastic
    }
}

impl LumpedState {
    /// A tether on the straight line from the anchor to the attachment point at `top_position`
    /// moving at `top_velocity`, nodes spaced by unstretched length and moving with the line,
    /// at the initial deployed length and segment count. A chord longer than the tether makes
    /// it taut, with the inner element relaxed (the static tension `q E1 E2/(E1+E2) strain`);
    /// a shorter chord leaves it slack, to fall; an attachment point on the anchor piles it there.
    /// Errors if the attachment point is out of reach (see [`LumpedError::OutOfReach`]).
    pub fn straight(
        params: &LumpedParams,
        top_position: DVec3,
        top_velocity: DVec3,
    ) -> Result<Self, LumpedError> {
        let anchor = AnchorMotion { position: params.config().anchor, velocity: DVec3::ZERO };
        Self::straight_between(
            params,
            anchor,
            TopMotion { position: top_position, velocity: top_velocity },
        )
    }

    /// [`LumpedState::straight`] from a moving winch: the line from `anchor` to `top`, the nodes
    /// moving with it (their velocities interpolated between the two ends'), at the initial
    /// deployed length and segment count.
    pub fn straight_between(
        params: &LumpedParams,
        anchor: AnchorMotion,
        top: TopMotion,
    ) -> Result<Self, LumpedError> {
        let config = params.config();
        let n = config.segments;
        if !(anchor.position.is_finite() && anchor.velocity.is_finite()) {
            return Err(LumpedError::NotFinite("anchor motion"));
        }
        check_top(params, anchor.position, config.deployed_length, top.position, top.velocity)?;
        let fraction = |i: usize| i as f64 / n as f64;
        let positions: Vec<DVec3> = (0..=n)
            .map(|i| {
                let mut p = anchor.position.lerp(top.position, fraction(i));
                if i > 0 && i < n {
                    p.z = p.z.max(0.0);
                }
                p
            })
            .collect();
        let velocities: Vec<DVec3> =
            (0..=n).map(|i| anchor.velocity.lerp(top.velocity, fraction(i))).collect();
        Self::from_nodes_at(params, config.deployed_length, positions, velocities, anchor)
    }

    /// A tether through the given nodes (anchor first, attachment point last) at deployed
    /// length `deployed_length`: segment 0 takes `deployed_length - (n - 1) l0`, which must lie
    /// in (0, 1.6 l0]. Each segment's inner element is relaxed at its current strain; nodes on
    /// the ground (`z <= 0`, projected to 0) start on it, moving only horizontally, with their
    /// weight as the normal force.
    pub fn from_nodes(
        params: &LumpedParams,
        deployed_length: f64,
        positions: Vec<DVec3>,
        velocities: Vec<DVec3>,
    ) -> Result<Self, LumpedError> {
        let anchor = AnchorMotion { position: params.config().anchor, velocity: DVec3::ZERO };
        Self::from_nodes_at(params, deployed_length, positions, velocities, anchor)
    }

    /// [`LumpedState::from_nodes`] with the anchor node at `anchor` (a moving winch).
    fn from_nodes_at(
        params: &LumpedParams,
        deployed_length: f64,
        mut positions: Vec<DVec3>,
        velocities: Vec<DVec3>,
        anchor: AnchorMotion,
    ) -> Result<Self, LumpedError> {
        let config = params.config();
        if positions.len() < 2 {
            return Err(LumpedError::NoSegments);
        }
        let n = positions.len() - 1;
        if n > super::MAX_SEGMENTS {
            return Err(LumpedError::TooManySegments {
                name: "positions",
                requested: n,
                max: super::MAX_SEGMENTS,
            });
        }
        if velocities.len() != positions.len() {
            return Err(LumpedError::OutOfRange {
                name: "velocities",
                value: velocities.len() as f64,
                rule: "have one entry per node",
            });
        }
        if positions.iter().chain(&velocities).any(|v| !v.is_finite()) {
            return Err(LumpedError::NotFinite("positions and velocities"));
        }
        if !(deployed_length.is_finite() && deployed_length > 0.0) {
            return Err(LumpedError::NotPositive("deployed_length", deployed_length));
        }
        let l0 = params.segment_length();
        let bottom = deployed_length - (n - 1) as f64 * l0;
        if !(bottom > 0.0 && bottom <= 1.6 * l0 + 1e-12 * l0) {
            return Err(LumpedError::OutOfRange {
                name: "deployed_length",
                value: deployed_length,
                rule: "leave the bottom segment a length in (0, 1.6 l0] for this node count",
            });
        }
        positions[0] = anchor.position;
        check_top(params, anchor.position, deployed_length, positions[n], velocities[n])?;
        let mut contact = vec![Contact::Free; n + 1];
        let mut velocities = velocities;
        velocities[0] = anchor.velocity;
        for i in 1..n {
            if positions[i].z <= 0.0 {
                positions[i].z = 0.0;
                velocities[i].z = 0.0;
                contact[i] = Contact::Ground;
            }
        }
        let (ea1, ea2, _) = params.rigidities();
        let static_rigidity = params.static_rigidity();
        let mut inner_strain = Vec::with_capacity(n);
        let mut tension = Vec::with_capacity(n);
        for j in 0..n {
            let length = if j == 0 { bottom } else { l0 };
            let strain = (positions[j + 1] - positions[j]).length() / length - 1.0;
            if strain > config.max_strain {
                return Err(LumpedError::Overstretched {
                    segment: j,
                    strain,
                    max_strain: config.max_strain,
                });
            }
            // Relaxed: ka x1 = T = kb (e - x1), so T = (ka kb/(ka + kb)) e.
            let t = (static_rigidity * strain).max(0.0);
            tension.push(t);
            inner_strain.push(t / ea1);
        }
        debug_assert!(ea2 > 0.0);
        // Consistent initial accelerations (the generalised-alpha scheme is second order only
        // from them): tension and gravity on each free node in the air; drag is left out, as
        // the air's velocity is not known here.
        let g = params.gravity_vector();
        let mut accelerations = vec![DVec3::ZERO; n + 1];
        let mut normal_force = vec![0.0; n + 1];
        for i in 1..n {
            let mut force = DVec3::ZERO;
            for (j, sign) in [(i - 1, -1.0), (i, 1.0)] {
                let d = positions[j + 1] - positions[j];
                let length = d.length();
                if length > 0.0 {
                    force += sign * tension[j] / length * d;
                }
            }
            let below = if i == 1 { bottom } else { l0 };
            let mass = 0.5 * config.linear_density * (below + l0);
            if contact[i].on_ground() {
                // The ground carries what pushes the node down; the node slides horizontally.
                let total = force + mass * g;
                normal_force[i] = (-total.z).max(0.0);
                accelerations[i] = DVec3::new(total.x, total.y, 0.0) / mass;
                accelerations[i] -= config.ground_friction * normal_force[i] / mass
                    * DVec3::new(velocities[i].x, velocities[i].y, 0.0).normalize_or_zero();
            } else {
                accelerations[i] = force / mass + g;
            }
        }
        Ok(Self {
            earlier_accelerations: accelerations.clone(),
            accelerations,
            positions,
            velocities,
            inner_strain,
            tension,
            contact,
            normal_force,
            deployed_length,
            reel_in_speed: 0.0,
            last_iterations: 0,
            unconverged_steps: 0,
            scratch: Scratch::default(),
        })
    }

    /// Adds `velocity` (m/s) to every node's, the ends' included: the same tether moving with
    /// a base at that velocity (a Galilean boost; a settled tether on a moving winch).
    pub fn add_velocity(&mut self, velocity: DVec3) {
        for v in &mut self.velocities {
            *v += velocity;
        }
    }

    /// Number of segments (the number of nodes is one more).
    #[must_use]
    pub fn segment_count(&self) -> usize {
        self.tension.len()
    }

    /// Number of nodes, anchor and attachment point included.
    #[must_use]
    pub fn node_count(&self) -> usize {
        self.positions.len()
    }

    /// Node positions, anchor first, m.
    #[must_use]
    pub fn positions(&self) -> &[DVec3] {
        &self.positions
    }

    /// Node velocities, anchor first, m/s.
    #[must_use]
    pub fn velocities(&self) -> &[DVec3] {
        &self.velocities
    }

    /// Segment tensions, bottom segment first, N.
    #[must_use]
    pub fn segment_tensions(&self) -> &[f64] {
        &self.tension
    }

    /// Inner strains `x1 / l` of the segments, bottom first.
    #[must_use]
    pub fn inner_strains(&self) -> &[f64] {
        &self.inner_strain
    }

    /// Ground contact of each node.
    #[must_use]
    pub fn contacts(&self) -> &[Contact] {
        &self.contact
    }

    /// Ground reaction on each node in the last step, N.
    #[must_use]
    pub fn normal_forces(&self) -> &[f64] {
        &self.normal_force
    }

    /// Deployed (unstretched) length `L`, m.
    #[must_use]
    pub fn deployed_length(&self) -> f64 {
        self.deployed_length
    }

    /// Reel-in speed of the winch (positive takes tether in), m/s.
    #[must_use]
    pub fn reel_in_speed(&self) -> f64 {
        self.reel_in_speed
    }

    /// Newton / active-set passes the last step took.
    #[must_use]
    pub fn last_iterations(&self) -> usize {
        self.last_iterations
    }

    /// Steps that ended at `max_iterations` without meeting the tolerance.
    #[must_use]
    pub fn unconverged_steps(&self) -> u64 {
        self.unconverged_steps
    }

    /// Unstretched length of segment `j` (0 at the winch), m.
    #[must_use]
    pub fn segment_unstretched_length(&self, params: &LumpedParams, j: usize) -> f64 {
        if j == 0 { self.bottom_length(params) } else { params.segment_length() }
    }

    pub(crate) fn bottom_length(&self, params: &LumpedParams) -> f64 {
        self.deployed_length - (self.segment_count() - 1) as f64 * params.segment_length()
    }

    /// Mass lumped at node `i`: half of each adjacent segment, kg (the anchor's and the
    /// attachment point's shares included, so the masses add up to `mu L`).
    #[must_use]
    pub fn node_mass(&self, params: &LumpedParams, i: usize) -> f64 {
        let n = self.segment_count();
        let mu = params.config().linear_density;
        let below = if i > 0 { self.segment_unstretched_length(params, i - 1) } else { 0.0 };
        let above = if i < n { self.segment_unstretched_length(params, i) } else { 0.0 };
        0.5 * mu * (below + above)
    }

    /// Total lumped mass, kg: `mu L`.
    #[must_use]
    pub fn total_mass(&self, params: &LumpedParams) -> f64 {
        (0..self.node_count()).map(|i| self.node_mass(params, i)).sum()
    }

    /// Total momentum of the lumped masses, kg m/s (the anchor's share moving with the winch).
    #[must_use]
    pub fn momentum(&self, params: &LumpedParams) -> DVec3 {
        (0..self.node_count()).map(|i| self.node_mass(params, i) * self.velocities[i]).sum()
    }

    /// Kinetic, gravitational and elastic energy.
    #[must_use]
    pub fn energy(&self, params: &LumpedParams) -> TetherEnergy {
        let n = self.segment_count();
        let g = params.config().gravity;
        let (ea1, ea2, _) = params.rigidities();
        let mut kinetic = 0.0;
        let mut gravitational = 0.0;
        for i in 1..n {
            let m = self.node_mass(params, i);
            kinetic += 0.5 * m * self.velocities[i].length_squared();
            gravitational += m * g * self.positions[i].z;
        }
        let mut elastic = 0.0;
        for j in 0..n {
            let l = self.segment_unstretched_length(params, j);
            let strain = (self.positions[j + 1] - self.positions[j]).length() / l - 1.0;
            let series = (strain - self.inner_strain[j]).max(0.0);
            let inner = self.inner_strain[j];
            elastic += 0.5 * l * (ea2 * series * series + ea1 * inner * inner);
        }
        TetherEnergy { kinetic, gravitational, elastic }
    }
}

/// Refuses a non-finite attachment point or one beyond the reach `L (1 + max_strain)` from the
/// anchor at `anchor`.
pub(crate) fn check_top(
    params: &LumpedParams,
    anchor: DVec3,
    deployed_length: f64,
    position: DVec3,
    velocity: DVec3,
) -> Result<(), LumpedError> {
    if !position.is_finite() {
        return Err(LumpedError::NotFinite("attachment position"));
    }
    if !velocity.is_finite() {
        return Err(LumpedError::NotFinite("attachment velocity"));
    }
    let distance = (position - anchor).length();
    let reach = deployed_length * (1.0 + params.config().max_strain);
    if distance > reach {
        return Err(LumpedError::OutOfReach { distance, reach });
    }
    Ok(())
}
