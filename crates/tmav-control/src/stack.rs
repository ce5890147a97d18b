//! The built-in laws composed into one [`Controller`], as a scenario file describes them: a
//! position stage (the paper's law or the force-vector law with its reference shaper), an
//! attitude stage (ideal, or the inner loop) and a winch stage (eq. 25 or the feedforward
//! law). Any stage may be left to the user's own program ([`PositionStage::Program`], ...):
//! [`ControllerStack::command_with`] then takes the program's command for it.
//!
//! The stages' memories (the force-vector law's integral and shaped reference, the
//! feedforward winch law's state) are discrete-time states in [`StackState`]: they advance
//! once per call, that is once per control step under the zero-order hold (D14).

use glam::{DQuat, DVec3};

use crate::allocation::{ControlAllocator, MAX_ROTORS, RotorThrustLimits, ThrustTorque};
use crate::interface::{
    Command, Controller, FlightCommand, Observation, RotorThrusts, RotorsObservation, Setpoints,
    Target, TetherObservation,
};
use crate::{
    AttitudeController, AttitudeFeedback, FeedforwardTensionController, FeedforwardTensionState,
    ForceVectorController, ForceVectorFeedback, PositionController, PositionFeedback,
    ReferenceShaper, ShapedReference, TensionController, WinchFeedback,
};

/// The tether force the force-vector law compensates, along the tether's pull.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TetherForceSource {
    /// Nothing.
    None,
    /// The measured tension.
    Measured,
    /// The set point `T*`, scaled by `clamp(T_measured / engage_tension, 0, 1)`, plus the
    /// weight of the tether hanging below the vehicle, `weight_per_length * rise` (zero for
    /// the plain set point).
    Setpoint {
        /// N.
        engage_tension: f64,
        /// N/m.
        weight_per_length: f64,
    },
}

/// The force-vector position law, the tether force it compensates and its reference shaping.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceVectorStage {
    /// The law.
    pub controller: ForceVectorController,
    /// What it compensates.
    pub tether_force: TetherForceSource,
    /// The shaping of the waypoint steps (`None`: the steps themselves).
    pub reference_shaper: Option<ReferenceShaper>,
}

/// Who computes the thrust and the rotor normal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PositionStage {
    /// The paper's saturated PD law (eqs. 17-26).
    Paper(PositionController),
    /// The tether-aware force-vector law.
    ForceVector(ForceVectorStage),
    /// The user's program (its command's `flight`).
    Program,
}

/// Who turns the rotor normal into an attitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AttitudeStage {
    /// Nobody: the plant's attitude follows the normal at once (the paper's analysis).
    Ideal,
    /// The quaternion PD inner loop (D5), commanding a body torque.
    InnerLoop(AttitudeController),
    /// The user's program, commanding a body torque.
    Program,
}

/// Who drives the winch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WinchStage {
    /// Free flight: there is no winch.
    None,
    /// Eq. 25.
    Proportional(TensionController),
    /// The feedforward-plus-feedback law.
    Feedforward(FeedforwardTensionController),
    /// The user's program (its command's `reel_in_speed`).
    Program,
}

/// The allocation of a vehicle with rotors: the allocator for the healthy airframe, and each
/// rotor's `kT` (the thrust of a rotor known to be stuck follows from its speed).
#[derive(Clone, Debug, PartialEq)]
pub struct RotorAllocation {
    /// The allocator with every rotor healthy.
    pub allocator: ControlAllocator,
    /// `kT` of each rotor, N/(rad/s)^2.
    pub thrust_coefficients: Vec<f64>,
}

/// The stages and the constants they share.
#[derive(Clone, Debug, PartialEq)]
pub struct StackConfig {
    /// Thrust and normal.
    pub position: PositionStage,
    /// Attitude.
    pub attitude: AttitudeStage,
    /// Winch.
    pub winch: WinchStage,
    /// Direction of the total thrust in body axes, a unit vector (D6: body Z).
    pub thrust_axis_body: DVec3,
    /// The control step, s.
    pub dt: f64,
    /// For a vehicle with rotors: the allocation of thrust and torque to them (`None`: the
    /// vehicle is commanded by its total thrust).
    pub rotors: Option<RotorAllocation>,
}

impl StackConfig {
    /// Whether any stage is left to a program.
    #[must_use]
    pub fn needs_program(&self) -> bool {
        self.position == PositionStage::Program
            || self.attitude == AttitudeStage::Program
            || self.winch == WinchStage::Program
    }

    /// The tension set point `T*` of the built-in winch law, N (0 without one).
    #[must_use]
    pub fn tension_setpoint(&self) -> f64 {
        match &self.winch {
            WinchStage::Proportional(law) => law.setpoint(),
            WinchStage::Feedforward(law) => law.config().setpoint,
            WinchStage::None | WinchStage::Program => 0.0,
        }
    }
}

/// The stages' memories between steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StackState {
    /// Integral of the position error, m s (the force-vector law's integral term).
    pub position_integral: DVec3,
    /// The feedforward winch law's memory.
    pub winch_law: FeedforwardTensionState,
    /// The force-vector law's shaped reference (`None` before the first step: it then
    /// starts at rest at the vehicle's position).
    pub shaped_reference: Option<ShapedReference>,
}

impl StackState {
    /// Before the first step: integrals empty, no reference shaped yet.
    pub const INITIAL: Self = Self {
        position_integral: DVec3::ZERO,
        winch_law: FeedforwardTensionState {
            tension_error_integral: 0.0,
            previous_reel_out_speed: 0.0,
            previous_distance_rate: None,
            filtered_tension: None,
        },
        shaped_reference: None,
    };
}

/// The memories one step changes (the rest stay): built only by the stages that have them,
/// so a memoryless stack copies no state.
#[derive(Default)]
struct Updates {
    position_integral: Option<DVec3>,
    shaped_reference: Option<ShapedReference>,
    winch_law: Option<FeedforwardTensionState>,
}

impl Updates {
    #[inline]
    fn apply_to(self, state: &mut StackState) {
        if let Some(integral) = self.position_integral {
            state.position_integral = integral;
        }
        if let Some(shaped) = self.shaped_reference {
            state.shaped_reference = Some(shaped);
        }
        if let Some(winch_law) = self.winch_law {
            state.winch_law = winch_law;
        }
    }
}

/// Why a program's command does not fit the stack it plugs into.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ProgramCommandError {
    /// The command's part: `flight` or `reel_in_speed`.
    pub part: &'static str,
    /// What is wrong, in words.
    pub reason: String,
}

impl std::fmt::Display for ProgramCommandError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "program's command: {}: {}", self.part, self.reason)
    }
}

impl std::error::Error for ProgramCommandError {}

/// The allocator for the rotors' health as last observed.
#[derive(Clone, Debug, PartialEq)]
struct ActiveAllocation {
    allocator: ControlAllocator,
    effectiveness: [f64; MAX_ROTORS],
    stuck: [bool; MAX_ROTORS],
}

/// The built-in laws, composed; with every stage built in it is a [`Controller`] on its own.
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerStack {
    config: StackConfig,
    /// Rebuilt when the observed health of the rotors changes (a failure detected).
    active: Option<ActiveAllocation>,
    /// The rotation from the thrust axis to body Z: desired attitudes are composed with it
    /// so that the thrust, not body Z, points along the commanded normal.
    thrust_axis_to_z: DQuat,
    state: StackState,
}

/// What the position stage produced.
struct PositionOutput {
    thrust: f64,
    normal: DVec3,
    /// The reference the laws tracked (the waypoint, or the shaped reference).
    reference: DVec3,
}

impl ControllerStack {
    /// The stack in its initial state.
    #[must_use]
    pub fn new(config: StackConfig) -> Self {
        Self {
            thrust_axis_to_z: thrust_axis_to_z(config.thrust_axis_body),
            active: config.rotors.as_ref().map(healthy),
            config,
            state: StackState::INITIAL,
        }
    }

    /// The configuration.
    #[must_use]
    pub fn config(&self) -> &StackConfig {
        &self.config
    }

    /// The memories, as they are before the next step.
    #[must_use]
    pub fn state(&self) -> &StackState {
        &self.state
    }

    /// Whether any stage is left to a program.
    #[must_use]
    #[inline]
    pub fn needs_program(&self) -> bool {
        self.config.needs_program()
    }

    /// The tension set point `T*` of the built-in winch law, N (0 without one).
    #[must_use]
    #[inline]
    pub fn tension_setpoint(&self) -> f64 {
        self.config.tension_setpoint()
    }

    /// The command for this step, taking the stages left to a program from `program` (the
    /// program's own command for the same observation and target), and advancing the
    /// stages' memories. A program's command that drives a built-in stage, misses one it
    /// owns, or is at a level the attitude stage cannot take, is refused.
    #[inline]
    pub fn command_with(
        &mut self,
        observation: &Observation,
        target: &Target,
        program: &Command,
    ) -> Result<Command, ProgramCommandError> {
        self.check_program(program)?;
        Ok(self.compose(observation, target, program))
    }

    /// The stages' command, the program's parts taken as they are.
    #[inline]
    fn compose(
        &mut self,
        observation: &Observation,
        target: &Target,
        program: &Command,
    ) -> Command {
        let mut next = Updates::default();
        let (flight, setpoints, reference) = match self.position(observation, target, &mut next) {
            Some(out) => {
                let flight =
                    self.attitude_stage(observation, out.thrust, out.normal, None, target.yaw);
                let setpoints = Setpoints { normal: Some(out.normal), ..Setpoints::default() };
                (Some(flight), setpoints, out.reference)
            }
            None => match program.flight {
                Some(flight) => {
                    let (flight, setpoints) =
                        self.program_flight(observation, flight, program.setpoints, target.yaw);
                    (Some(flight), setpoints, target.position)
                }
                None => (None, program.setpoints, target.position),
            },
        };
        let (flight, setpoints) = match flight {
            Some(FlightCommand::ThrustTorque { thrust, torque_body }) if self.active.is_some() => {
                let (thrusts, unallocated) = self.allocate(observation, thrust, torque_body);
                let setpoints = Setpoints {
                    torque_body: Some(torque_body),
                    unallocated_torque: Some(unallocated),
                    ..setpoints
                };
                (Some(FlightCommand::RotorThrusts(thrusts)), setpoints)
            }
            other => (other, setpoints),
        };
        let reel_in_speed = self.winch(observation, reference, &mut next, program);
        next.apply_to(&mut self.state);
        Command { flight, reel_in_speed, setpoints }
    }

    #[inline]
    fn check_program(&self, program: &Command) -> Result<(), ProgramCommandError> {
        let c = &self.config;
        let flies = c.position == PositionStage::Program;
        let fail =
            |part, reason: &str| Err(ProgramCommandError { part, reason: reason.to_string() });
        match (flies, program.flight) {
            (false, Some(_)) => {
                return fail(
                    "flight",
                    "the scenario's position_control is a built-in law, so a program must not command the flight (set position_control to external)",
                );
            }
            (true, None) => {
                return fail(
                    "flight",
                    "position_control is external, so the program must command the flight",
                );
            }
            (true, Some(flight)) => match (c.attitude, flight) {
                (AttitudeStage::Program, FlightCommand::ThrustTorque { .. }) => {}
                (AttitudeStage::Program, FlightCommand::RotorThrusts(thrusts)) => {
                    let count = c.rotors.as_ref().map(|r| r.thrust_coefficients.len());
                    if count != Some(thrusts.as_slice().len()) {
                        return fail(
                            "flight",
                            &format!(
                                "rotor_thrusts must give one thrust per rotor ({}), got {}",
                                count.unwrap_or(0),
                                thrusts.as_slice().len()
                            ),
                        );
                    }
                }
                (AttitudeStage::Program, _) => {
                    return fail(
                        "flight",
                        "attitude_control is external, so the program must command a body torque (thrust_torque) or, with rotors, rotor thrusts",
                    );
                }
                (_, FlightCommand::RotorThrusts(_)) => {
                    return fail(
                        "flight",
                        "attitude_control is ideal or inner_loop, so the program must command a rotor normal or an attitude, not rotor thrusts (set attitude_control to external for rotor commands)",
                    );
                }
                (_, FlightCommand::ThrustTorque { .. }) => {
                    return fail(
                        "flight",
                        "attitude_control is ideal or inner_loop, so the program must command a rotor normal or an attitude, not a torque (set attitude_control to external for torque commands)",
                    );
                }
                _ => {}
            },
            (false, None) => {}
        }
        match (c.winch, program.reel_in_speed) {
            (WinchStage::Program, None) => fail(
                "reel_in_speed",
                "tether.tension_control is external, so the program must command the winch",
            ),
            (WinchStage::None, Some(_)) => {
                fail("reel_in_speed", "there is no tether, so there is no winch to command")
            }
            (WinchStage::Proportional(_) | WinchStage::Feedforward(_), Some(_)) => fail(
                "reel_in_speed",
                "the scenario's tether.tension_control is a built-in law, so a program must not command the winch (set it to external)",
            ),
            _ => Ok(()),
        }
    }

    /// A program's flight command through the attitude stage, and the normal it aims for.
    // Always: a few lines each, run every control step; the compiler's heuristic did not
    // always inline them (measured with callgrind, docs/performance.md).
    #[inline(always)]
    fn program_flight(
        &self,
        observation: &Observation,
        flight: FlightCommand,
        setpoints: Setpoints,
        yaw: f64,
    ) -> (FlightCommand, Setpoints) {
        let aimed = |normal| Setpoints { normal: Some(normal), ..setpoints };
        match flight {
            FlightCommand::ThrustNormal { thrust, normal } => {
                (self.attitude_stage(observation, thrust, normal, None, yaw), aimed(normal))
            }
            FlightCommand::ThrustAttitude { thrust, attitude } => {
                let normal = attitude * self.config.thrust_axis_body;
                let flight = match self.config.attitude {
                    AttitudeStage::InnerLoop(_) => {
                        self.attitude_stage(observation, thrust, normal, Some(attitude), yaw)
                    }
                    AttitudeStage::Ideal | AttitudeStage::Program => flight,
                };
                (flight, aimed(normal))
            }
            _ => (flight, setpoints),
        }
    }

    /// The built-in position law's thrust and normal (`None` when a program flies).
    // Always: a few lines each, run every control step; the compiler's heuristic did not
    // always inline them (measured with callgrind, docs/performance.md).
    #[inline(always)]
    fn position(
        &self,
        observation: &Observation,
        target: &Target,
        next: &mut Updates,
    ) -> Option<PositionOutput> {
        let body = &observation.vehicle;
        let reference = target.position;
        match &self.config.position {
            PositionStage::Program => None,
            PositionStage::Paper(law) => {
                let feedback = PositionFeedback {
                    position: body.position,
                    // The velocity relative to a moving reference's (zero for a held one, and
                    // `v - 0` is `v` bit for bit): the damping acts on the tracking error.
                    velocity: body.velocity - target.velocity,
                    normal_z: (body.attitude * self.config.thrust_axis_body).z,
                    tether_tension: observation.tether.map_or(0.0, |t| t.tension),
                };
                let command = law.command(&feedback, reference);
                Some(PositionOutput { thrust: command.thrust, normal: command.normal, reference })
            }
            PositionStage::ForceVector(stage) => {
                Some(self.force_vector(stage, observation, target, next))
            }
        }
    }

    #[inline]
    fn force_vector(
        &self,
        stage: &ForceVectorStage,
        observation: &Observation,
        target: &Target,
        next: &mut Updates,
    ) -> PositionOutput {
        let body = &observation.vehicle;
        let reference = target.position;
        let dt = self.config.dt;
        // The reference the law tracks: the waypoint, or the shaped reference at this step
        // (advanced for the next).
        let (law_reference, reference_velocity) = match stage.reference_shaper {
            None => (reference, DVec3::ZERO),
            Some(shaper) => {
                let shaped = self
                    .state
                    .shaped_reference
                    .unwrap_or_else(|| ShapedReference::at_rest(body.position));
                next.shaped_reference = Some(shaper.step(&shaped, reference, dt));
                (shaped.position, shaped.velocity)
            }
        };
        let tether = observation.tether;
        let toward_anchor = tether.map_or(DVec3::ZERO, |t| t.pull_direction);
        let compensated = self.compensated_tension(stage.tether_force, tether.as_ref());
        // The radial direction; on the anchor itself, the way the vehicle is sent.
        let away_from_anchor = tether.map_or(DVec3::ZERO, |t| {
            (-t.toward_anchor)
                .try_normalize()
                .unwrap_or_else(|| (reference - body.position).normalize_or_zero())
        });
        // Velocities relative to a moving reference's (the frame moving with it, in which the
        // shaped reference's own velocity and the radial speed limit apply); its acceleration
        // fed forward.
        let feedback = ForceVectorFeedback {
            position: body.position,
            velocity: body.velocity - target.velocity,
            tether_force: toward_anchor * compensated,
            away_from_anchor,
            reference_velocity,
            reference_acceleration: target.acceleration,
        };
        let integral = self.state.position_integral;
        let command = stage.controller.command(&feedback, law_reference, integral);
        next.position_integral =
            Some(stage.controller.integral_after(integral, &feedback, law_reference, &command, dt));
        PositionOutput { thrust: command.thrust, normal: command.normal, reference: law_reference }
    }

    /// The tension the force-vector law compensates along the pull, N.
    // Always: a few lines each, run every control step; the compiler's heuristic did not
    // always inline them (measured with callgrind, docs/performance.md).
    #[inline(always)]
    fn compensated_tension(
        &self,
        source: TetherForceSource,
        tether: Option<&TetherObservation>,
    ) -> f64 {
        let Some(tether) = tether else { return 0.0 };
        match source {
            TetherForceSource::None => 0.0,
            TetherForceSource::Measured => tether.tension,
            TetherForceSource::Setpoint { engage_tension, weight_per_length } => {
                // The hanging part weighs on the vehicle whatever the winch end reads (a
                // tether lying on the ground there reads nothing).
                let rise = tether.attachment.z - tether.anchor.z;
                self.tension_setpoint() * (tether.tension / engage_tension).clamp(0.0, 1.0)
                    + weight_per_length * rise.max(0.0)
            }
        }
    }

    /// The attitude stage: the flight command for thrust `thrust` along `normal`, towards
    /// `attitude` (by default the normal's with zero heading, eq. 24, turned by `yaw` about the
    /// thrust axis).
    // Always: a few lines each, run every control step; the compiler's heuristic did not
    // always inline them (measured with callgrind, docs/performance.md).
    #[inline(always)]
    fn attitude_stage(
        &self,
        observation: &Observation,
        thrust: f64,
        normal: DVec3,
        attitude: Option<DQuat>,
        yaw: f64,
    ) -> FlightCommand {
        let with_heading = || self.with_heading(normal, yaw);
        match &self.config.attitude {
            AttitudeStage::InnerLoop(controller) => {
                let desired = attitude.unwrap_or_else(with_heading);
                let body = &observation.vehicle;
                let torque_body = controller.torque(
                    &AttitudeFeedback { attitude: body.attitude, rate_body: body.rate_body },
                    desired,
                );
                FlightCommand::ThrustTorque { thrust, torque_body }
            }
            // A heading other than zero needs the whole attitude at this level.
            AttitudeStage::Ideal | AttitudeStage::Program if yaw != 0.0 => {
                FlightCommand::ThrustAttitude { thrust, attitude: with_heading() }
            }
            AttitudeStage::Ideal | AttitudeStage::Program => {
                FlightCommand::ThrustNormal { thrust, normal }
            }
        }
    }

    /// The attitude whose thrust axis is `normal`, turned by `yaw` about it from eq. 24's zero
    /// heading (exactly eq. 24's for a zero yaw).
    #[inline]
    fn with_heading(&self, normal: DVec3, yaw: f64) -> DQuat {
        let tilted = tmav_attitude::attitude_from_normal(normal) * self.thrust_axis_to_z;
        if yaw == 0.0 {
            tilted
        } else {
            tilted * DQuat::from_axis_angle(self.config.thrust_axis_body, yaw)
        }
    }

    /// Rotor thrusts for `thrust` and `torque_body` from the allocator for the rotors' health
    /// as observed (rebuilt when a failure is detected), and the torque left unallocated.
    fn allocate(
        &mut self,
        observation: &Observation,
        thrust: f64,
        torque_body: DVec3,
    ) -> (RotorThrusts, DVec3) {
        if let (Some(rotors), Some(config)) = (&observation.rotors, &self.config.rotors)
            && let Some(active) = &mut self.active
            && (active.effectiveness[..rotors.count] != rotors.effectiveness[..rotors.count]
                || active.stuck[..rotors.count] != rotors.stuck[..rotors.count])
        {
            // A controller that learns of a failure reallocates without the rotor; if the rest
            // cannot set thrust and three torques, it keeps the allocation it had.
            if let Some(allocator) = reallocated(config, rotors) {
                *active = ActiveAllocation {
                    allocator,
                    effectiveness: rotors.effectiveness,
                    stuck: rotors.stuck,
                };
            }
        }
        let mut thrusts = [0.0; MAX_ROTORS];
        let Some(active) = &self.active else {
            return (RotorThrusts { count: 0, thrusts }, torque_body);
        };
        let count = active.allocator.rotor_count();
        let request = ThrustTorque { thrust, torque: torque_body };
        let allocation = active.allocator.allocate(&request, &mut thrusts[..count]);
        (RotorThrusts { count, thrusts }, allocation.unallocated.torque)
    }

    /// The winch stage's reel-in speed command towards the tracked `reference`.
    // Always: a few lines each, run every control step; the compiler's heuristic did not
    // always inline them (measured with callgrind, docs/performance.md).
    #[inline(always)]
    fn winch(
        &self,
        observation: &Observation,
        reference: DVec3,
        next: &mut Updates,
        program: &Command,
    ) -> Option<f64> {
        let tether = observation.tether.as_ref();
        match (&self.config.winch, tether) {
            (WinchStage::Program, _) => program.reel_in_speed,
            (WinchStage::None, _) | (_, None) => None,
            (WinchStage::Proportional(law), Some(tether)) => {
                Some(law.reel_in_speed(tether.tension))
            }
            (WinchStage::Feedforward(law), Some(tether)) => {
                let feedback = WinchFeedback {
                    tension: tether.tension,
                    distance: tether.distance,
                    rise: tether.attachment.z - tether.anchor.z,
                    distance_rate: tether.distance_rate,
                    deployed_length: tether.deployed_length,
                    reference_distance: (reference - tether.anchor).length(),
                };
                let dt = self.config.dt;
                let command = law.command(&feedback, &self.state.winch_law, dt);
                next.winch_law =
                    Some(law.state_after(&self.state.winch_law, &feedback, &command, dt));
                Some(command.reel_in_speed)
            }
        }
    }
}

/// The allocator with every rotor healthy.
fn healthy(rotors: &RotorAllocation) -> ActiveAllocation {
    ActiveAllocation {
        allocator: rotors.allocator.clone(),
        effectiveness: [1.0; MAX_ROTORS],
        stuck: [false; MAX_ROTORS],
    }
}

/// The allocator for the observed health: effectiveness factors, and a stuck rotor's thrust
/// held at what its speed gives. `None` when the remaining rotors cannot set the four
/// quantities.
fn reallocated(config: &RotorAllocation, rotors: &RotorsObservation) -> Option<ControlAllocator> {
    let count = config.thrust_coefficients.len().min(rotors.count);
    let degraded =
        config.allocator.with_effectiveness_factors(&rotors.effectiveness[..count]).ok()?;
    if !rotors.stuck[..count].iter().any(|&s| s) {
        return Some(degraded);
    }
    let limits: Vec<RotorThrustLimits> = (0..count)
        .map(|k| {
            let nominal = config.allocator.thrust_limits()[k];
            if rotors.stuck[k] {
                let thrust = config.thrust_coefficients[k] * rotors.speeds[k] * rotors.speeds[k];
                RotorThrustLimits { min: thrust, max: thrust }
            } else {
                nominal
            }
        })
        .collect();
    degraded.with_thrust_limits(&limits).ok()
}

/// The rotation that takes the thrust axis (body) to body Z.
#[must_use]
#[inline]
pub fn thrust_axis_to_z(thrust_axis_body: DVec3) -> DQuat {
    DQuat::from_rotation_arc(thrust_axis_body.normalize_or(DVec3::Z), DVec3::Z)
}

impl Controller for ControllerStack {
    /// The built-in laws' command; stages left to a program get no command (plug a program
    /// in with [`ControllerStack::command_with`]).
    #[inline]
    fn command(&mut self, observation: &Observation, target: &Target) -> Command {
        self.compose(observation, target, &Command::NONE)
    }

    fn reset(&mut self) {
        self.state = StackState::INITIAL;
    }
}
