//! The hover task of the Gymnasium environment `tmav/TetheredHover-v0`, in plain Rust: hold
//! the scenario's reference point in its wind and disturbance with the tether taut, one
//! normalised action per `frame_skip` plant steps. [`HoverEnv`] is one vehicle;
//! [`HoverBatch`] steps many on a thread pool (the vector environment). Python only wraps
//! these (`gym.rs`, `tmav/gym.py`), so the task, its reward and its termination are the same
//! whichever way it is stepped.
//!
//! Built on the plant API: each plant step the observation goes to the built-in laws that the
//! scenario keeps (the winch law, an inner attitude loop) together with the action's command
//! ([`ControllerStack::command_with`]), and [`Plant::step`] applies the result.
//!
//! Randomness: each environment draws its episode's variations (initial velocity, turbulence
//! seed, disturbance phase: any numeric field of the scenario) from its own ChaCha8 stream,
//! seeded at reset; a batch holds one stream per vehicle, so its results are those of single
//! environments with the same seeds, at any thread count.

use std::sync::Arc;

use glam::DVec3;
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{Rng, SeedableRng};
use rayon::prelude::*;
use serde_json::Value;
use tmav_control::{
    AttitudeStage, Command, ControllerStack, FlightCommand, PositionStage, Target, WinchStage,
};
use tmav_scenario::{Plant, Scenario, ScenarioSpec};
use tmav_sim::Reference;

use tmav_sim::Readable;

/// Entries of the observation vector.
pub const OBSERVATION_SIZE: usize = 11;

/// A numeric field of the scenario drawn anew for each episode.
#[derive(Clone, Debug, PartialEq)]
pub enum Variation {
    /// Uniform in `[low, high)`.
    Uniform {
        /// The field path (`vehicle.initial_velocity[0]`).
        path: String,
        /// Lower end.
        low: f64,
        /// Upper end.
        high: f64,
    },
    /// A seed: a whole number in `[0, 2^32)` (a turbulence's or a load cell's seed).
    Seed {
        /// The field path (`environment.wind.turbulence.seed`).
        path: String,
    },
}

impl Variation {
    fn path(&self) -> &str {
        match self {
            Variation::Uniform { path, .. } | Variation::Seed { path } => path,
        }
    }

    /// The value for one episode, from `rng`.
    fn draw(&self, rng: &mut ChaCha8Rng) -> f64 {
        match self {
            Variation::Uniform { low, high, .. } => {
                let unit = (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
                low + (high - low) * unit
            }
            Variation::Seed { .. } => f64::from((rng.next_u64() >> 32) as u32),
        }
    }

    /// A value inside the range, to check the scenario with before any episode.
    fn probe(&self) -> f64 {
        match self {
            Variation::Uniform { low, high, .. } => 0.5 * (low + high),
            Variation::Seed { .. } => 0.0,
        }
    }
}

/// What the task is: the scenario, the variations, the action's scaling, the reward and the
/// termination limits.
#[derive(Clone, Debug, PartialEq)]
pub struct HoverTask {
    /// The scenario file's document: position control external, attitude ideal or an inner
    /// loop; the winch under its built-in law, or external when the action drives it.
    pub document: Value,
    /// Fields drawn for each episode.
    pub variations: Vec<Variation>,
    /// Plant steps per action.
    pub frame_skip: usize,
    /// Actions per episode before it is truncated.
    pub max_episode_steps: usize,
    /// Tilt of the rotor normal at full horizontal action, rad.
    pub tilt_max: f64,
    /// Reel-in speed at full winch action, m/s; `None` when the scenario's winch law drives
    /// the winch (the action has three entries, else four).
    pub max_reel_speed: Option<f64>,
    /// Distance from the target that ends the episode as diverged, m.
    pub max_distance: f64,
    /// Height under which the episode ends as a crash, m.
    pub crash_height: f64,
    /// Tether tension that ends the episode, N.
    pub tension_limit: f64,
    /// Reward taken off each step the tether is slack.
    pub slack_penalty: f64,
    /// Reward of the step that ends an episode by termination (negative of this).
    pub termination_penalty: f64,
}

/// Why a task or an episode was refused: the field path and the rule.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct HoverError {
    /// The field path (of the scenario, or of the task: `frame_skip`).
    pub path: String,
    /// The rule.
    pub rule: String,
}

impl HoverError {
    fn new(path: impl Into<String>, rule: impl Into<String>) -> Self {
        Self { path: path.into(), rule: rule.into() }
    }
}

impl std::fmt::Display for HoverError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.path.is_empty() {
            f.write_str(&self.rule)
        } else {
            write!(f, "{}: {}", self.path, self.rule)
        }
    }
}

impl std::error::Error for HoverError {}

/// Why an episode ended before its time limit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Termination {
    /// It goes on (or was truncated).
    None,
    /// The vehicle went below the crash height.
    Crash,
    /// The vehicle went farther than the limit from the target, or the plant's state stopped
    /// being finite.
    Diverged,
    /// The tether's tension passed the limit.
    Tension,
}

impl Termination {
    /// The name Python sees (`""` when the episode goes on).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Termination::None => "",
            Termination::Crash => "crash",
            Termination::Diverged => "diverged",
            Termination::Tension => "tension",
        }
    }
}

/// One step's outcome.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepOutcome {
    /// The reward.
    pub reward: f64,
    /// Ended by a termination condition.
    pub terminated: bool,
    /// Ended by the time limit.
    pub truncated: bool,
    /// Which condition.
    pub reason: Termination,
}

impl StepOutcome {
    /// What a vector environment reports for a vehicle it resets (next-step autoreset).
    pub const RESET: Self =
        Self { reward: 0.0, terminated: false, truncated: false, reason: Termination::None };
}

impl HoverTask {
    /// Checks the task: its limits, that every variation's path names a number, and that the
    /// scenario (with the variations at their midpoints) suits the task.
    pub fn validate(&self) -> Result<(), HoverError> {
        let positive = [
            ("tilt_max", self.tilt_max),
            ("max_distance", self.max_distance),
            ("tension_limit", self.tension_limit),
        ];
        for (name, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(HoverError::new(
                    name,
                    format!("must be positive, got {}", Readable(value)),
                ));
            }
        }
        if self.tilt_max >= std::f64::consts::FRAC_PI_2 {
            return Err(HoverError::new("tilt_max", "must be below 90 degrees"));
        }
        for (name, value) in [
            ("crash_height", self.crash_height),
            ("slack_penalty", self.slack_penalty),
            ("termination_penalty", self.termination_penalty),
        ] {
            if !value.is_finite() {
                return Err(HoverError::new(
                    name,
                    format!("must be finite, got {}", Readable(value)),
                ));
            }
        }
        if let Some(speed) = self.max_reel_speed
            && !(speed.is_finite() && speed > 0.0)
        {
            return Err(HoverError::new(
                "max_reel_speed",
                format!("must be positive, got {}", Readable(speed)),
            ));
        }
        if self.frame_skip == 0 {
            return Err(HoverError::new("frame_skip", "must be at least 1"));
        }
        if self.max_episode_steps == 0 {
            return Err(HoverError::new("max_episode_steps", "must be at least 1"));
        }
        for variation in &self.variations {
            if let Variation::Uniform { path, low, high } = variation {
                self.check_uniform(path, *low, *high)?;
            }
        }
        let probes: Vec<f64> = self.variations.iter().map(Variation::probe).collect();
        let scenario = self.scenario_with(&probes)?;
        self.suits(&scenario)
    }

    /// A uniform draw's range, and that its field takes fractions: an integer field (a seed,
    /// a count) would refuse the draws at the first reset, so it is refused here.
    fn check_uniform(&self, path: &str, low: f64, high: f64) -> Result<(), HoverError> {
        if !(low.is_finite() && high.is_finite() && low <= high) {
            return Err(HoverError::new(
                path,
                format!(
                    "the range must be finite with low <= high, got [{}, {}]",
                    Readable(low),
                    Readable(high)
                ),
            ));
        }
        let integer = tmav_sweep::FieldPath::parse(path)
            .and_then(|p| p.holds_integer(&self.document))
            .map_err(|rule| HoverError::new(path, rule))?;
        if integer {
            return Err(HoverError::new(
                path,
                "is a whole-number field, so a uniform draw (low, high) cannot set it: map it to \"seed\" for a whole number in [0, 2^32)",
            ));
        }
        Ok(())
    }

    /// The action's length.
    #[must_use]
    pub fn action_size(&self) -> usize {
        if self.max_reel_speed.is_some() { 4 } else { 3 }
    }

    /// The scenario with the variations' fields set to `values`.
    fn scenario_with(&self, values: &[f64]) -> Result<Scenario, HoverError> {
        let mut document = self.document.clone();
        for (variation, &value) in self.variations.iter().zip(values) {
            tmav_sweep::set_field(&mut document, variation.path(), value)
                .map_err(|rule| HoverError::new(variation.path(), rule))?;
        }
        let spec: ScenarioSpec = serde_json::from_value(document)
            .map_err(|e| HoverError::new("scenario", e.to_string()))?;
        Scenario::from_spec(spec).map_err(|errors| {
            let first = &errors[0];
            HoverError::new(first.path.as_str(), first.rule.as_str())
        })
    }

    fn suits(&self, scenario: &Scenario) -> Result<(), HoverError> {
        let controllers = &scenario.config.controllers;
        if controllers.position != PositionStage::Program {
            return Err(HoverError::new(
                "position_control",
                "must be external: the environment's action flies the vehicle",
            ));
        }
        if controllers.attitude == AttitudeStage::Program {
            return Err(HoverError::new(
                "attitude_control",
                "must be ideal or an inner loop: the action is a thrust and a rotor normal",
            ));
        }
        match (self.max_reel_speed, controllers.winch) {
            (Some(_), WinchStage::Program)
            | (None, WinchStage::Proportional(_))
            | (None, WinchStage::Feedforward(_))
            | (None, WinchStage::None) => Ok(()),
            (Some(_), _) => Err(HoverError::new(
                "tether.tension_control",
                "must be external when the action drives the winch (max_reel_speed set)",
            )),
            (None, _) => Err(HoverError::new(
                "tether.tension_control",
                "is external, so the action must drive the winch: set max_reel_speed",
            )),
        }
    }
}

/// One episode's plant and laws.
struct Episode {
    plant: Plant,
    laws: ControllerStack,
    reference: Waypoints,
    steps: usize,
    ended: bool,
}

/// The scenario's reference, read several times a plant step: one waypoint (the hover
/// task's) is that point at every time, kept inline; a [`Reference`] keeps its waypoints on
/// the heap, which is a cache miss per vehicle when a batch cycles through a thousand.
enum Waypoints {
    /// One waypoint: [`Reference::position`] returns it at any time.
    Fixed(DVec3),
    /// Several: looked up by time.
    Timed(Reference),
}

impl Waypoints {
    fn new(reference: Reference) -> Self {
        match reference.positions() {
            [only] => Waypoints::Fixed(*only),
            _ => Waypoints::Timed(reference),
        }
    }

    /// The same as [`Reference::position`].
    #[inline]
    fn position(&self, t: f64) -> DVec3 {
        match self {
            Waypoints::Fixed(position) => *position,
            Waypoints::Timed(reference) => reference.position(t),
        }
    }
}

/// One vehicle's environment.
pub struct HoverEnv {
    task: Arc<HoverTask>,
    /// `sin(tilt_max)`, the horizontal part of the normal at full action (once, not per step).
    reach: f64,
    rng: ChaCha8Rng,
    episode: Option<Episode>,
}

impl HoverEnv {
    /// An environment for `task` (validated by the caller), not yet reset.
    #[must_use]
    pub fn new(task: Arc<HoverTask>) -> Self {
        let reach = task.tilt_max.sin();
        Self { task, reach, rng: ChaCha8Rng::seed_from_u64(0), episode: None }
    }

    /// Starts an episode: with `seed`, the random stream starts anew from it; without, it
    /// goes on from the last episode.
    pub fn reset(&mut self, seed: Option<u64>) -> Result<(), HoverError> {
        if let Some(seed) = seed {
            self.rng = ChaCha8Rng::seed_from_u64(seed);
        }
        let values: Vec<f64> = self.task.variations.iter().map(|v| v.draw(&mut self.rng)).collect();
        let scenario = self.task.scenario_with(&values)?;
        self.episode = Some(Episode {
            plant: scenario.plant(),
            laws: ControllerStack::new(scenario.config.controllers),
            reference: Waypoints::new(scenario.config.reference),
            steps: 0,
            ended: false,
        });
        Ok(())
    }

    /// Whether the episode has ended (or none has started).
    #[must_use]
    pub fn needs_reset(&self) -> bool {
        self.episode.as_ref().is_none_or(|e| e.ended)
    }

    /// The simulated time of the episode, s.
    #[must_use]
    pub fn time(&self) -> f64 {
        self.episode.as_ref().map_or(0.0, |e| e.plant.time())
    }

    /// The plant, while an episode runs.
    #[must_use]
    pub fn plant(&self) -> Option<&Plant> {
        self.episode.as_ref().map(|e| &e.plant)
    }

    /// The observation: position error to the target (3, m), velocity (3, m/s), rotor normal
    /// (3), measured tension over the tension limit, and the winch's reel-in speed (m/s);
    /// zeros before the first reset.
    pub fn observe(&self, out: &mut [f64; OBSERVATION_SIZE]) {
        let Some(episode) = &self.episode else {
            *out = [0.0; OBSERVATION_SIZE];
            return;
        };
        let plant = &episode.plant;
        let observation = plant.observation();
        let vehicle = &observation.vehicle;
        let error = vehicle.position - episode.reference.position(observation.time);
        let normal = vehicle.attitude * plant.config().body.thrust_axis_body();
        let (tension, winch) =
            observation.tether.map_or((0.0, 0.0), |t| (t.tension, t.winch_speed));
        *out = [
            error.x,
            error.y,
            error.z,
            vehicle.velocity.x,
            vehicle.velocity.y,
            vehicle.velocity.z,
            normal.x,
            normal.y,
            normal.z,
            tension / self.task.tension_limit,
            winch,
        ];
    }

    /// The command an action asks for (entries clipped to `[-1, 1]`; NaN is refused).
    fn asked(&self, action: &[f64], plant: &Plant) -> Result<Command, HoverError> {
        let size = self.task.action_size();
        if action.len() != size {
            return Err(HoverError::new(
                "action",
                format!("must have {size} entries, got {}", action.len()),
            ));
        }
        if let Some(bad) = action.iter().find(|a| a.is_nan()) {
            return Err(HoverError::new("action", format!("must be numbers, got {bad}")));
        }
        let a = |i: usize| action[i].clamp(-1.0, 1.0);
        let range = plant.config().thrust_range;
        let thrust = range.min + 0.5 * (a(0) + 1.0) * (range.max - range.min);
        let reach = self.reach;
        let horizontal = glam::DVec2::new(a(1), a(2)) * reach;
        let horizontal = if horizontal.length() > reach {
            horizontal * (reach / horizontal.length())
        } else {
            horizontal
        };
        let vertical = (1.0 - horizontal.length_squared()).max(0.0).sqrt();
        let normal = DVec3::new(horizontal.x, horizontal.y, vertical);
        let command = Command::flight(FlightCommand::ThrustNormal { thrust, normal });
        Ok(match self.task.max_reel_speed {
            Some(speed) => command.with_reel_in_speed(a(3) * speed),
            None => command,
        })
    }

    /// One action over `frame_skip` plant steps (fewer when the episode terminates on the
    /// way). Refused before the first reset or after the end of an episode.
    pub fn step(&mut self, action: &[f64]) -> Result<StepOutcome, HoverError> {
        let Some(episode) = self.episode.as_ref() else {
            return Err(HoverError::new("", "call reset() before step()"));
        };
        if episode.ended {
            return Err(HoverError::new("", "the episode has ended: call reset()"));
        }
        let asked = self.asked(action, &episode.plant)?;
        // Borrowed apart (no clone of the shared task: its count would be a cache line that
        // every thread of a batch writes).
        let (task, episode) = (&*self.task, self.episode.as_mut().expect("checked above"));
        let mut reason = Termination::None;
        for _ in 0..task.frame_skip {
            reason = episode.plant_step(&asked, task);
            if reason != Termination::None {
                break;
            }
        }
        episode.steps += 1;
        let terminated = reason != Termination::None;
        let truncated = !terminated && episode.steps >= task.max_episode_steps;
        episode.ended = terminated || truncated;
        let reward = if terminated { -task.termination_penalty } else { episode.reward(task) };
        Ok(StepOutcome { reward, terminated, truncated, reason })
    }
}

impl Episode {
    /// One plant step under the laws and the action's command; why it must end, if it must.
    #[inline]
    fn plant_step(&mut self, asked: &Command, task: &HoverTask) -> Termination {
        // Borrowed, not copied: the observation is 700 bytes, most of them parts this task
        // has not got (rotors, a moving base).
        let observation = self.plant.observation();
        let target = Target::at(self.reference.position(observation.time));
        let Ok(command) = self.laws.command_with(observation, &target, asked) else {
            // The task was checked to fit the scenario; a refusal here is a plant that
            // cannot go on.
            return Termination::Diverged;
        };
        if self.plant.step(&command).is_err() {
            return Termination::Diverged;
        }
        let position = self.plant.observation().vehicle.position;
        let target = self.reference.position(self.plant.time());
        if position.z < task.crash_height {
            Termination::Crash
        } else if (position - target).length() > task.max_distance {
            Termination::Diverged
        } else if self.plant.tether_now().is_some_and(|t| t.tension > task.tension_limit) {
            Termination::Tension
        } else {
            Termination::None
        }
    }

    /// `1 - |e| / max_distance`, less the slack penalty while the tether is slack.
    fn reward(&self, task: &HoverTask) -> f64 {
        let position = self.plant.observation().vehicle.position;
        let error = (position - self.reference.position(self.plant.time())).length();
        let slack = self.plant.tether_now().is_some_and(|t| t.slack);
        1.0 - error / task.max_distance - if slack { task.slack_penalty } else { 0.0 }
    }
}

/// Where a batch writes its vehicles' results, one row per vehicle: the arrays Python gets,
/// filled in place by the threads (no copy, no allocation).
pub struct Rows<'a> {
    /// The observations after the step (after the reset, for a vehicle reset), one after
    /// the other: `count * OBSERVATION_SIZE` numbers.
    pub observations: &'a mut [f64],
    /// The rewards.
    pub rewards: &'a mut [f64],
    /// Ended by a termination condition.
    pub terminated: &'a mut [bool],
    /// Ended by the time limit.
    pub truncated: &'a mut [bool],
}

impl Rows<'_> {
    fn check(&self, count: usize) -> Result<(), HoverError> {
        let lengths = [
            ("observations", self.observations.len(), count * OBSERVATION_SIZE),
            ("rewards", self.rewards.len(), count),
            ("terminated", self.terminated.len(), count),
            ("truncated", self.truncated.len(), count),
        ];
        for (name, got, needed) in lengths {
            if got != needed {
                return Err(HoverError::new(
                    name,
                    format!("needs {needed} entries for {count} environments, got {got}"),
                ));
            }
        }
        Ok(())
    }
}

/// Many vehicles of one task, stepped on a thread pool, with next-step autoreset: a vehicle
/// whose episode ended is reset by the next step (its action ignored, reward 0).
pub struct HoverBatch {
    envs: Vec<HoverEnv>,
    pool: rayon::ThreadPool,
}

/// Pieces of a batch per thread of the pool. Each piece is a run of neighbouring vehicles
/// that one task steps one after the other (so the pool is asked once per piece, not once
/// per vehicle); a few per thread, so that a thread whose piece holds resets (a reset costs
/// about 35 vehicle-steps) leaves the others to the other threads.
const PIECES_PER_THREAD: usize = 4;

impl HoverBatch {
    /// `count` vehicles of `task` (validated by the caller) on `threads` threads (`None`:
    /// one per core).
    pub fn new(
        task: Arc<HoverTask>,
        count: usize,
        threads: Option<usize>,
    ) -> Result<Self, HoverError> {
        if count == 0 {
            return Err(HoverError::new("num_envs", "must be at least 1"));
        }
        let pool = thread_pool(threads)?;
        let envs = (0..count).map(|_| HoverEnv::new(Arc::clone(&task))).collect();
        Ok(Self { envs, pool })
    }

    /// The vehicles.
    #[must_use]
    pub fn envs(&self) -> &[HoverEnv] {
        &self.envs
    }

    /// Resets every vehicle, vehicle `i` with `seeds[i]` (`None`: its stream goes on), and
    /// writes the first observations (and zero rewards) to `rows`. With `mask`, only the
    /// vehicles whose entry is true are reset; the others go on, and their rows get their
    /// current observations.
    pub fn reset(
        &mut self,
        seeds: &[Option<u64>],
        mask: Option<&[bool]>,
        rows: Rows<'_>,
    ) -> Result<(), HoverError> {
        let count = self.envs.len();
        for (name, length) in [("seed", Some(seeds.len())), ("reset_mask", mask.map(<[bool]>::len))]
        {
            if let Some(length) = length
                && length != count
            {
                return Err(HoverError::new(
                    name,
                    format!("needs one entry per environment ({count}), got {length}"),
                ));
            }
        }
        if let Some(i) = mask.and_then(|m| {
            m.iter().zip(&self.envs).position(|(&reset, env)| !reset && env.episode.is_none())
        }) {
            return Err(HoverError::new(
                format!("reset_mask[{i}]"),
                "is false for an environment that was never reset: reset every one first",
            ));
        }
        self.each_vehicle(rows, |env, i| {
            if mask.is_none_or(|m| m[i]) {
                env.reset(seeds[i])?;
            }
            Ok(StepOutcome::RESET)
        })
    }

    /// Whether every vehicle has been reset at least once (a batch steps only then).
    #[must_use]
    pub fn started(&self) -> bool {
        self.envs.iter().all(|e| e.episode.is_some())
    }

    /// One step of every vehicle (`actions` holds one action after the other); the results
    /// go to `rows`.
    pub fn step(&mut self, actions: &[f64], rows: Rows<'_>) -> Result<(), HoverError> {
        if !self.started() {
            // Otherwise the autoreset would start them from the unseeded stream.
            return Err(HoverError::new("", "call reset() before step()"));
        }
        // A batch has at least one vehicle (`new`), and they share one task.
        let size = self.envs.first().map_or(0, |e| e.task.action_size());
        if actions.len() != size * self.envs.len() {
            return Err(HoverError::new(
                "actions",
                format!(
                    "must have shape ({}, {size}), got {} numbers",
                    self.envs.len(),
                    actions.len()
                ),
            ));
        }
        self.each_vehicle(rows, |env, i| {
            if env.needs_reset() {
                env.reset(None)?;
                Ok(StepOutcome::RESET)
            } else {
                env.step(&actions[i * size..(i + 1) * size])
            }
        })
    }

    /// `act` on every vehicle (with its index), in contiguous pieces on the pool; each row
    /// gets the outcome and the observation after it.
    fn each_vehicle(
        &mut self,
        rows: Rows<'_>,
        act: impl Fn(&mut HoverEnv, usize) -> Result<StepOutcome, HoverError> + Sync,
    ) -> Result<(), HoverError> {
        rows.check(self.envs.len())?;
        let pieces = self.pool.current_num_threads() * PIECES_PER_THREAD;
        let len = self.envs.len().div_ceil(pieces).max(1);
        let Rows { observations, rewards, terminated, truncated } = rows;
        let pieces = self
            .envs
            .par_chunks_mut(len)
            .zip(observations.par_chunks_mut(len * OBSERVATION_SIZE))
            .zip(rewards.par_chunks_mut(len))
            .zip(terminated.par_chunks_mut(len))
            .zip(truncated.par_chunks_mut(len))
            .enumerate();
        self.pool.install(|| {
            pieces.try_for_each(
                |(piece, ((((envs, observations), rewards), terminated), truncated))| {
                    let (observations, _) = observations.as_chunks_mut::<OBSERVATION_SIZE>();
                    let rows = observations.iter_mut().zip(rewards).zip(terminated).zip(truncated);
                    for (j, (env, (((observation, reward), terminated), truncated))) in
                        envs.iter_mut().zip(rows).enumerate()
                    {
                        let outcome = act(env, piece * len + j)?;
                        env.observe(observation);
                        *reward = outcome.reward;
                        *terminated = outcome.terminated;
                        *truncated = outcome.truncated;
                    }
                    Ok(())
                },
            )
        })
    }
}

/// A pool of `threads` threads (`None`: one per core).
pub fn thread_pool(threads: Option<usize>) -> Result<rayon::ThreadPool, HoverError> {
    if threads == Some(0) {
        return Err(HoverError::new("threads", "must be at least 1 (or None for one per core)"));
    }
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(|e| HoverError::new("threads", e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The inline waypoint is the reference's own answer, bit for bit, at any time (before
    /// the start, at it, between steps, far after), and several waypoints are looked up as
    /// the reference does.
    #[test]
    fn waypoints_give_the_references_positions() {
        let times = [-1.0, 0.0, 0.001, 0.002, 1.5, 2.0, 2.5, 1e9];
        let one = Reference::new(vec![0.0], vec![DVec3::new(6.0, 0.0, 8.0)]).expect("valid");
        let three = Reference::new(
            vec![0.0, 1.0, 2.0],
            vec![DVec3::X, DVec3::new(1.0, 2.0, 3.0), DVec3::new(-4.0, 0.5, 9.0)],
        )
        .expect("valid");
        for reference in [one, three] {
            let waypoints = Waypoints::new(reference.clone());
            let fixed = matches!(waypoints, Waypoints::Fixed(_));
            assert_eq!(fixed, reference.positions().len() == 1);
            for t in times {
                assert_eq!(waypoints.position(t), reference.position(t), "t = {t}");
            }
        }
    }
}
