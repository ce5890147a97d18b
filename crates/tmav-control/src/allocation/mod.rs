//! Control allocation: rotor thrusts for a requested total thrust and body torque, within each
//! rotor's limits, with a stated priority when the request cannot be met (`docs/control.md`,
//! "Control allocation").
//!
//! The allocator knows the rotors only through its own description, the effectiveness matrix
//! (one column `[f, tau_x, tau_y, tau_z]` per newton of each rotor's thrust) and the thrust limits,
//! so it runs on a controller's model of the vehicle, not on the plant.
//!
//! The scheme, for a request `v = [f, tau_x, tau_y, tau_z]`:
//! 1. If `v` is attainable (in the set of wrenches the rotors can make within their limits), it
//!    is met exactly.
//! 2. Otherwise the levels are settled in priority order, each as well as the limits allow given
//!    the levels above it: the roll/pitch torque `(tau_x, tau_y)` (scaled down along its own
//!    direction, so the tilt the attitude loop asks for keeps its axis), then the thrust (the
//!    attainable value closest to `f`), then the yaw torque (likewise). The sets involved are the
//!    projections and slices of the attainable set, a zonotope, computed exactly from its facets.
//! 3. Among all rotor thrusts that produce the settled wrench, the one with the smallest sum of
//!    squares (the pseudo-inverse solution when it is within the limits, else a bounded
//!    least-norm problem solved exactly by a dual active-set method).

mod attainable;
mod least_norm;

use glam::DVec3;

use crate::error::ControlError;
use attainable::Zonotope;
use least_norm::{BoxedRows, PseudoInverse};

/// The most rotors an allocator takes; its working arrays live on the stack at this size.
pub const MAX_ROTORS: usize = 16;

/// A total thrust (along the thrust axis the effectiveness matrix's first row measures) and a
/// body torque: what an attitude loop asks of the rotors, and what they deliver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThrustTorque {
    /// Total thrust, N.
    pub thrust: f64,
    /// Body torque about the centre of mass, body axes, N m.
    pub torque: DVec3,
}

impl ThrustTorque {
    /// `[f, tau_x, tau_y, tau_z]`.
    #[must_use]
    pub fn to_array(&self) -> [f64; 4] {
        [self.thrust, self.torque.x, self.torque.y, self.torque.z]
    }

    /// From `[f, tau_x, tau_y, tau_z]`.
    #[must_use]
    pub fn from_array(values: [f64; 4]) -> Self {
        Self { thrust: values[0], torque: DVec3::new(values[1], values[2], values[3]) }
    }
}

/// The thrust range of one rotor, N (`min == max` for a rotor stuck at a known thrust).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotorThrustLimits {
    /// Lowest thrust, N.
    pub min: f64,
    /// Highest thrust, N.
    pub max: f64,
}

/// The highest-priority part of a request that had to be given up.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum AllocationLimit {
    /// The request was met.
    None,
    /// Thrust and roll/pitch torque were met, the yaw torque only as far as the limits allow.
    Yaw,
    /// The roll/pitch torque was met, the thrust (and the yaw torque after it) as far as possible.
    Thrust,
    /// The roll/pitch torque was scaled down; thrust and yaw torque as far as possible after it.
    RollPitch,
}

/// What an allocation achieved.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Allocation {
    /// The thrust and torque the allocated rotor thrusts produce (effectiveness times thrusts).
    pub achieved: ThrustTorque,
    /// `request - achieved`: the part of the request that was not allocated.
    pub unallocated: ThrustTorque,
    /// Which level had to give.
    pub limit: AllocationLimit,
}

/// Rotor thrusts for requested thrust and torque (see the module docs for the scheme).
///
/// ```
/// use tmav_control::glam::DVec3;
/// use tmav_control::{ControlAllocator, RotorThrustLimits, ThrustTorque, AllocationLimit};
///
/// // A quad-+ with 0.2-m arms and kQ/kT = 0.02 m: columns [f, tau_x, tau_y, tau_z].
/// let columns = [[1.0, 0.0, -0.2, -0.02], [1.0, 0.2, 0.0, 0.02], [1.0, 0.0, 0.2, -0.02], [1.0, -0.2, 0.0, 0.02]];
/// let limits = [RotorThrustLimits { min: 0.5, max: 6.0 }; 4];
/// let allocator = ControlAllocator::new(&columns, &limits)?;
/// let mut thrusts = [0.0; 4];
/// let hover = ThrustTorque { thrust: 10.0, torque: DVec3::new(0.1, 0.0, 0.0) };
/// let allocation = allocator.allocate(&hover, &mut thrusts);
/// assert_eq!(allocation.limit, AllocationLimit::None);
/// assert!((thrusts[1] - thrusts[3] - 0.5).abs() < 1e-12); // 0.1 N m from a 0.2-m lever
/// // Far too much yaw: thrust and roll stay, the yaw torque is what the limits allow.
/// let greedy = ThrustTorque { thrust: 10.0, torque: DVec3::new(0.1, 0.0, 5.0) };
/// let allocation = allocator.allocate(&greedy, &mut thrusts);
/// assert_eq!(allocation.limit, AllocationLimit::Yaw);
/// assert!((allocation.achieved.thrust - 10.0).abs() < 1e-6);
/// assert!(thrusts.iter().all(|&t| (0.5..=6.0).contains(&t)));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct ControlAllocator {
    count: usize,
    nominal: Vec<[f64; 4]>,
    factors: Vec<f64>,
    limits: Vec<RotorThrustLimits>,
    columns: [[f64; 4]; MAX_ROTORS],
    low: [f64; MAX_ROTORS],
    high: [f64; MAX_ROTORS],
    centre: [f64; 4],
    roll_pitch: Zonotope,
    thrust_roll_pitch: Zonotope,
    full: Zonotope,
    pseudo_inverse: PseudoInverse,
    wrench_tolerance: f64,
    thrust_tolerance: f64,
    inward_pull: f64,
}

/// Below this `det(G G^T) / prod(diag(G G^T))`, for `G` the columns scaled by the rotors' half
/// ranges, the rotors count as unable to set the four quantities independently (the measure of
/// `tmav_multirotor::Airframe`'s check, there on the unscaled columns).
const HADAMARD_RATIO_MIN: f64 = 1e-10;

/// Slabs of the attainable set are widened by this fraction of its size (the sum of the
/// magnitudes of its centre and generators), so that points a rounding error outside count as
/// inside: a few times the rounding of the four-term dot products that test them.
const SLAB_WIDENING: f64 = 4e-15;

impl ControlAllocator {
    /// An allocator for the rotors whose effectiveness columns are `effectiveness` (one
    /// `[f, tau_x, tau_y, tau_z]` per newton of each rotor's thrust) and thrust limits `limits`.
    /// Refused: no rotors or more than [`MAX_ROTORS`], lengths that differ, non-finite entries,
    /// limits with `min > max`, and rotor sets that cannot set thrust and three torques
    /// independently.
    pub fn new(
        effectiveness: &[[f64; 4]],
        limits: &[RotorThrustLimits],
    ) -> Result<Self, ControlError> {
        let count = effectiveness.len();
        if count == 0 || count > MAX_ROTORS {
            return Err(ControlError::RotorCount { count, max: MAX_ROTORS });
        }
        if limits.len() != count {
            return Err(ControlError::RotorLengths { columns: count, other: limits.len() });
        }
        for (index, column) in effectiveness.iter().enumerate() {
            if let Some(row) = column.iter().position(|x| !x.is_finite()) {
                return Err(ControlError::EffectivenessEntry { index, row, value: column[row] });
            }
        }
        for (index, l) in limits.iter().enumerate() {
            if !(l.min.is_finite() && l.max.is_finite() && l.min <= l.max) {
                return Err(ControlError::RotorLimits { index, min: l.min, max: l.max });
            }
        }
        Self::build(effectiveness.to_vec(), vec![1.0; count], limits.to_vec())
    }

    /// The same rotors with effectiveness factors `factors` (`eta_k` in `[0, 1]`, 0 for a rotor
    /// that is off), each scaling its rotor's column of the matrix given to [`Self::new`]: the
    /// reallocation after a failure. A rotor at `eta = 0` is commanded its minimum thrust. Refused
    /// if a factor is out of range or the remaining rotors cannot set the four quantities.
    pub fn with_effectiveness_factors(&self, factors: &[f64]) -> Result<Self, ControlError> {
        if factors.len() != self.count {
            return Err(ControlError::RotorLengths { columns: self.count, other: factors.len() });
        }
        if let Some(index) = factors.iter().position(|f| !(0.0..=1.0).contains(f)) {
            return Err(ControlError::EffectivenessFactor { index, value: factors[index] });
        }
        Self::build(self.nominal.clone(), factors.to_vec(), self.limits.clone())
    }

    /// The same rotors with thrust limits `limits`, e.g. `[T, T]` for a rotor stuck at thrust `T`.
    pub fn with_thrust_limits(&self, limits: &[RotorThrustLimits]) -> Result<Self, ControlError> {
        let fresh = Self::new(&self.nominal, limits)?;
        fresh.with_effectiveness_factors(&self.factors)
    }

    fn build(
        nominal: Vec<[f64; 4]>,
        factors: Vec<f64>,
        limits: Vec<RotorThrustLimits>,
    ) -> Result<Self, ControlError> {
        let count = nominal.len();
        let effective: Vec<[f64; 4]> =
            nominal.iter().zip(&factors).map(|(c, &eta)| c.map(|x| eta * x)).collect();
        let mut columns = [[0.0; 4]; MAX_ROTORS];
        let (mut low, mut high) = ([0.0; MAX_ROTORS], [0.0; MAX_ROTORS]);
        let mut centre = [0.0; 4];
        let mut generators = Vec::with_capacity(count);
        for (k, (column, l)) in effective.iter().zip(&limits).enumerate() {
            columns[k] = *column;
            for i in 0..4 {
                centre[i] += column[i] * 0.5 * (l.min + l.max);
            }
            (low[k], high[k]) = (l.min, l.max);
            generators.push(column.map(|x| x * 0.5 * (l.max - l.min)));
        }
        // Only rotors with a thrust range can steer: a stuck rotor (`min == max`) adds a constant.
        let ratio = hadamard_ratio(&generators);
        if ratio.is_nan() || ratio < HADAMARD_RATIO_MIN {
            return Err(ControlError::Uncontrollable { hadamard_ratio: ratio });
        }
        let size: f64 = generators.iter().flatten().map(|x| x.abs()).sum::<f64>()
            + centre.iter().map(|x| x.abs()).sum::<f64>();
        let pseudo_inverse = PseudoInverse::new(&columns, count)
            .ok_or(ControlError::Uncontrollable { hadamard_ratio: ratio })?;
        let wrench_tolerance = SLAB_WIDENING * size.max(f64::MIN_POSITIVE);
        let largest_limit = limits.iter().map(|l| l.min.abs().max(l.max.abs())).fold(1.0, f64::max);
        let roll_pitch = Zonotope::new(&[1, 2], centre, &generators, wrench_tolerance);
        let thrust_roll_pitch = Zonotope::new(&[0, 1, 2], centre, &generators, wrench_tolerance);
        let full = Zonotope::new(&[0, 1, 2, 3], centre, &generators, wrench_tolerance);
        // A saturated wrench lies on the boundary of (a projection of) the attainable set, where it
        // is attainable only by a degenerate set of rotors at their limits, which rounding can make
        // look infeasible. It is pulled back towards the centre by this fraction of its distance:
        // 20 times what takes a point on the widened boundary inside the thinnest facet, and at
        // least 1e-12. It costs that fraction of the wrench (1e-11 for the paper's octo-X).
        let thinnest = [&roll_pitch, &thrust_roll_pitch, &full]
            .iter()
            .map(|z| z.thinnest_half_width(wrench_tolerance))
            .fold(f64::INFINITY, f64::min);
        let inward_pull = (20.0 * wrench_tolerance / thinnest).clamp(1e-12, 1e-6);
        Ok(Self {
            count,
            roll_pitch,
            thrust_roll_pitch,
            full,
            nominal,
            factors,
            limits,
            columns,
            low,
            high,
            centre,
            pseudo_inverse,
            wrench_tolerance,
            thrust_tolerance: 1e-12 * largest_limit,
            inward_pull,
        })
    }

    /// How many rotors.
    #[must_use]
    pub fn rotor_count(&self) -> usize {
        self.count
    }

    /// The effectiveness factors in use (1 unless set by [`Self::with_effectiveness_factors`]).
    #[must_use]
    pub fn effectiveness_factors(&self) -> &[f64] {
        &self.factors
    }

    /// The rotors' thrust limits.
    #[must_use]
    pub fn thrust_limits(&self) -> &[RotorThrustLimits] {
        &self.limits
    }

    /// Whether the rotors can produce `request` exactly within their limits (to a relative 4e-15).
    #[must_use]
    pub fn is_attainable(&self, request: &ThrustTorque) -> bool {
        self.full.contains(&request.to_array())
    }

    /// The thrust and torque the rotor thrusts `thrusts` produce with the effectiveness in use.
    #[must_use]
    pub fn wrench_of(&self, thrusts: &[f64]) -> ThrustTorque {
        let mut total = [0.0; 4];
        for (column, u) in self.columns[..self.count].iter().zip(thrusts) {
            for (t, e) in total.iter_mut().zip(column) {
                *t += e * u;
            }
        }
        ThrustTorque::from_array(total)
    }

    /// Rotor thrusts (N) for `request` into `rotor_thrusts`, every one within its limits, and what
    /// they achieve. Deterministic, no heap allocation. A non-finite component of the request is
    /// allocated as 0 (and reported as unallocated, which is then not finite either).
    ///
    /// # Panics
    /// In debug builds, if `rotor_thrusts` does not have one entry per rotor.
    pub fn allocate(&self, request: &ThrustTorque, rotor_thrusts: &mut [f64]) -> Allocation {
        debug_assert_eq!(rotor_thrusts.len(), self.count, "one thrust per rotor");
        let asked = request.to_array();
        let wanted = asked.map(|x| if x.is_finite() { x } else { 0.0 });
        let rows = self.boxed_rows();
        let mut u = [0.0; MAX_ROTORS];
        let direct = rows.pseudo_inverse_solution(&wanted);
        let limit = if self.within_limits(&direct) {
            u = direct;
            AllocationLimit::None
        } else {
            let (settled, limit) = self.settle_levels(&wanted);
            self.least_norm_thrusts(&rows, &settled, &mut u);
            limit
        };
        for ((value, low), high) in u.iter_mut().zip(&self.low).zip(&self.high).take(self.count) {
            *value = value.clamp(*low, *high);
        }
        rotor_thrusts.copy_from_slice(&u[..self.count]);
        let achieved = self.wrench_of(&u[..self.count]);
        let unallocated =
            ThrustTorque::from_array(std::array::from_fn(|i| asked[i] - achieved.to_array()[i]));
        Allocation { achieved, unallocated, limit }
    }

    fn boxed_rows(&self) -> BoxedRows<'_> {
        BoxedRows {
            columns: &self.columns,
            count: self.count,
            low: &self.low,
            high: &self.high,
            inverse: &self.pseudo_inverse,
        }
    }

    fn within_limits(&self, u: &[f64; MAX_ROTORS]) -> bool {
        (0..self.count).all(|k| {
            u[k] >= self.low[k] - self.thrust_tolerance
                && u[k] <= self.high[k] + self.thrust_tolerance
        })
    }

    /// The wrench to allocate: the request if attainable, else roll/pitch, thrust and yaw settled
    /// in that order (module docs). Each level's result is pulled `inward_pull` towards the
    /// centre, strictly inside the set it was clamped to, so that the next level's slice through
    /// it is not emptied by rounding and the final thrusts are found exactly.
    fn settle_levels(&self, request: &[f64; 4]) -> ([f64; 4], AllocationLimit) {
        if self.full.contains(request) {
            return (*request, AllocationLimit::None);
        }
        let mut settled = *request;
        let mut limit = AllocationLimit::Yaw;
        if !self.roll_pitch.contains(request) {
            // Scale along the request's own direction from zero torque, if zero torque is
            // attainable; otherwise (a set that cannot hold itself level) from the centre.
            let zero = [0.0; 4];
            let origin = if self.roll_pitch.contains(&zero) { zero } else { self.centre };
            let t = self.roll_pitch.ray_exit(&origin, request);
            for i in 1..3 {
                settled[i] = origin[i] + t * (request[i] - origin[i]);
            }
            limit = AllocationLimit::RollPitch;
        }
        self.pull_inward(&mut settled, 1..3);
        let [low, high] = self.thrust_roll_pitch.slice(&settled, 0);
        if !(low..=high).contains(&request[0]) && limit == AllocationLimit::Yaw {
            limit = AllocationLimit::Thrust;
        }
        settled[0] = request[0].clamp(low, high);
        self.pull_inward(&mut settled, 0..3);
        let [low, high] = self.full.slice(&settled, 3);
        settled[3] = request[3].clamp(low, high);
        self.pull_inward(&mut settled, 0..4);
        (settled, limit)
    }

    fn pull_inward(&self, point: &mut [f64; 4], coordinates: std::ops::Range<usize>) {
        for i in coordinates {
            point[i] = self.centre[i] + (1.0 - self.inward_pull) * (point[i] - self.centre[i]);
        }
    }

    /// The least-norm thrusts for `target`, into `u`. An attainable request can lie on the
    /// boundary of the attainable set, where rounding may make the problem look infeasible; it is
    /// then retried pulled `inward_pull` towards the centre. If even that fails (not seen in the
    /// tests), the clamped pseudo-inverse solution stands.
    fn least_norm_thrusts(
        &self,
        rows: &BoxedRows<'_>,
        target: &[f64; 4],
        u: &mut [f64; MAX_ROTORS],
    ) {
        let mut inward = *target;
        self.pull_inward(&mut inward, 0..4);
        for attempt in [target, &inward] {
            if rows.solve(attempt, self.thrust_tolerance, u) && self.solves(u, attempt) {
                return;
            }
        }
        *u = rows.pseudo_inverse_solution(target);
    }

    /// Whether `u` is within the limits and produces `target` to 1e-12 of the set's size.
    fn solves(&self, u: &[f64; MAX_ROTORS], target: &[f64; 4]) -> bool {
        let achieved = self.wrench_of(&u[..self.count]).to_array();
        self.within_limits(u)
            && achieved
                .iter()
                .zip(target)
                .all(|(a, t)| (a - t).abs() <= 250.0 * self.wrench_tolerance)
    }
}

/// `det(E E^T) / prod(diag(E E^T))`, 1 for orthogonal rows and 0 for dependent ones, independent
/// of the rows' units.
fn hadamard_ratio(columns: &[[f64; 4]]) -> f64 {
    let mut gram = glam::DMat4::ZERO;
    for column in columns {
        let b = glam::DVec4::from_array(*column);
        gram += glam::DMat4::from_cols(b * b.x, b * b.y, b * b.z, b * b.w);
    }
    let product = gram.x_axis.x * gram.y_axis.y * gram.z_axis.z * gram.w_axis.w;
    if product > 0.0 { gram.determinant() / product } else { 0.0 }
}
