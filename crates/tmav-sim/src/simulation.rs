//! A simulation you can step: the plant, the built-in laws and, for the parts a scenario
//! leaves to it, the user's own controller (the "program"), with the recording and the
//! metrics of a run.

use std::time::Instant as Clock;

use glam::DVec3;
use tmav_attitude::EulerOrder;
use tmav_control::{
    Command, Controller, ControllerStack, FlightCommand, Observation, StackConfig, Target,
};

use crate::config::PlantConfig;
use crate::dynamics::{AppliedCommand, PlantState};
use crate::error::RunError;
use crate::lumped::TetherSample;
use crate::metrics::{Instant, MetricsAccumulator, RotorMetrics, Summary};
use crate::mission::Reference;
use crate::plant::Plant;
use crate::power::{BATTERY_COLUMNS, POWER_COLUMNS, PowerMetrics, PowerRecord};
use crate::record::{ExtraColumns, Sample};

/// Everything a simulation is built from (a scenario file, validated; or built by hand).
#[derive(Clone, Debug, PartialEq)]
pub struct SimulationConfig {
    /// The run's name (its output folder).
    pub name: String,
    /// The physical world.
    pub plant: PlantConfig,
    /// The built-in laws, and which parts are left to a program.
    pub controllers: StackConfig,
    /// Where the vehicle should be.
    pub reference: Reference,
    /// Steps to run.
    pub n_steps: usize,
    /// Steps between recorded samples.
    pub sample_stride: usize,
    /// Euler order of the recorded angles.
    pub euler_order: EulerOrder,
}

impl SimulationConfig {
    /// Simulated duration, s.
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.n_steps as f64 * self.plant.dt
    }
}

/// How much a run records.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Recording {
    /// Every sample interval.
    Samples,
    /// Metrics only (for sweeps).
    SummaryOnly,
}

/// What a run produced.
#[derive(Clone, Debug, PartialEq)]
pub struct RunOutput {
    /// One sample per sample interval from t = 0, and one at the end even when the duration is
    /// not a whole number of intervals.
    pub samples: Vec<Sample>,
    /// Columns beyond the samples' (a program's commands), one row per sample.
    pub extra_columns: ExtraColumns,
    /// The metrics.
    pub summary: Summary,
    /// The state at the end.
    pub final_state: PlantState,
    /// A lumped-mass tether's nodes at every sample (empty for other tethers).
    pub tether: Vec<TetherSample>,
}

/// The program of a simulation whose controllers are all built in: never called.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct NoProgram;

impl Controller for NoProgram {
    fn command(&mut self, _observation: &Observation, _target: &Target) -> Command {
        Command::NONE
    }

    fn reset(&mut self) {}
}

/// Why a simulation cannot be built with (or without) the program given.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ProgramMismatch(pub String);

impl std::fmt::Display for ProgramMismatch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ProgramMismatch {}

/// A run, one control step at a time: `step` until `is_done`, then `finish` for the
/// samples and the summary (exactly what [`crate::run`] returns).
pub struct Simulation<P = NoProgram> {
    config: SimulationConfig,
    plant: Plant,
    laws: ControllerStack,
    program: Option<P>,
    recorder: Recorder,
    started: Clock,
    done: bool,
}

impl Simulation<NoProgram> {
    /// A simulation whose controllers are all built in. Refused when the configuration
    /// leaves a part to a program.
    pub fn new(config: SimulationConfig, recording: Recording) -> Result<Self, ProgramMismatch> {
        Self::build(config, None, recording)
    }
}

impl<P: Controller> Simulation<P> {
    /// A simulation that flies `program` for the parts the configuration leaves to it
    /// (`kind: external`), the built-in laws for the rest. Refused when no part is left to a
    /// program, or under continuous control timing.
    pub fn with_program(
        config: SimulationConfig,
        program: P,
        recording: Recording,
    ) -> Result<Self, ProgramMismatch> {
        Self::build(config, Some(program), recording)
    }

    fn build(
        config: SimulationConfig,
        program: Option<P>,
        recording: Recording,
    ) -> Result<Self, ProgramMismatch> {
        let started = Clock::now();
        let laws = ControllerStack::new(config.controllers.clone());
        match (laws.needs_program(), program.is_some()) {
            (true, false) => {
                return Err(ProgramMismatch(format!(
                    "scenario {:?} leaves {} to a program: build the simulation with your controller (Simulation::with_program), or choose built-in laws in the file",
                    config.name,
                    program_parts(&config.controllers).join(" and ")
                )));
            }
            (false, true) => {
                return Err(ProgramMismatch(format!(
                    "scenario {:?} has built-in laws for every part, so your controller would never fly: set position_control (and, as needed, attitude_control, tether.tension_control) to {{\"kind\": \"external\"}}",
                    config.name
                )));
            }
            _ => {}
        }
        let plant = Plant::new(config.plant.clone());
        if program.is_some() && plant.is_continuous() {
            return Err(ProgramMismatch("continuous control timing evaluates the controllers at every integrator stage, which only the memoryless built-in laws allow: use zero_order_hold with a program".into()));
        }
        let recorder = Recorder::new(&config, recording, &laws);
        Ok(Self { config, plant, laws, program, recorder, started, done: false })
    }

    /// What the controllers see at the current step.
    #[must_use]
    #[inline]
    pub fn observation(&self) -> &Observation {
        self.plant.observation()
    }

    /// The current time, s.
    #[must_use]
    #[inline]
    pub fn time(&self) -> f64 {
        self.plant.time()
    }

    /// Whether the run has reached its end (or stopped on an error).
    #[must_use]
    #[inline]
    pub fn is_done(&self) -> bool {
        self.done
    }

    /// The plant, for reading its state.
    #[must_use]
    pub fn plant(&self) -> &Plant {
        &self.plant
    }

    /// The configuration.
    #[must_use]
    pub fn config(&self) -> &SimulationConfig {
        &self.config
    }

    /// The program.
    #[must_use]
    pub fn program(&self) -> Option<&P> {
        self.program.as_ref()
    }

    /// The program, to change its state between steps (a binding that keeps a program's
    /// errors beside it takes them here).
    #[must_use]
    pub fn program_mut(&mut self) -> Option<&mut P> {
        self.program.as_mut()
    }

    /// Steps to run in all.
    #[must_use]
    pub fn n_steps(&self) -> usize {
        self.config.n_steps
    }

    /// Back to t = 0: the plant rebuilt, the laws and the program reset, the records cleared.
    pub fn reset(&mut self) {
        self.plant = Plant::new(self.config.plant.clone());
        self.laws.reset();
        if let Some(program) = &mut self.program {
            program.reset();
        }
        self.recorder = Recorder::new(&self.config, self.recorder.recording, &self.laws);
        self.started = Clock::now();
        self.done = false;
    }

    /// One control step: the commands at this step's start, held over the step, and the
    /// plant advanced to the next; the end's instant is recorded with the last step. A call
    /// after the end does nothing. An error ends the run.
    #[inline]
    pub fn step(&mut self) -> Result<(), RunError> {
        if self.done {
            return Ok(());
        }
        let result = self.try_step();
        if result.is_err() {
            self.done = true;
        }
        result
    }

    #[inline]
    fn try_step(&mut self) -> Result<(), RunError> {
        if self.plant.steps_done() < self.config.n_steps {
            let target = self.instant(false)?;
            if self.plant.is_continuous() {
                self.plant.advance_continuous(&mut self.laws, target)?;
            } else {
                self.plant.advance()?;
            }
        }
        if self.plant.steps_done() == self.config.n_steps {
            self.instant(true)?;
            self.done = true;
        }
        Ok(())
    }

    /// The commands at the current step, applied and recorded; returns the target.
    #[inline]
    fn instant(&mut self, is_last: bool) -> Result<Target, RunError> {
        let t = self.plant.time();
        let target = self.config.reference.target(t, &self.config.plant.base);
        // The laws' command is built in place: through a `Result` it would be copied whole.
        let command = if self.program.is_none() {
            self.laws.command(self.plant.observation(), &target)
        } else {
            self.command(&target)?
        };
        let applied = self.plant.apply(&command)?;
        self.recorder.record(&self.plant, &command, &applied, target.position, is_last);
        Ok(target)
    }

    /// The laws' command, with the program's for the parts left to it.
    #[inline]
    fn command(&mut self, target: &Target) -> Result<Command, RunError> {
        let observation = self.plant.observation();
        let Some(program) = &mut self.program else {
            return Ok(self.laws.command(observation, target));
        };
        // A program that panics stops its run with the message, never the caller (a sweep's
        // other runs go on).
        let asked = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            program.command(observation, target)
        }))
        .map_err(|payload| RunError::ControllerPanicked {
            time: observation.time,
            message: panic_message(payload.as_ref()),
        })?;
        self.laws.command_with(observation, target, &asked).map_err(|error| RunError::Command {
            time: observation.time,
            name: error.part,
            value: None,
            rule: error.reason,
        })
    }

    /// Steps to the end, calling `progress(steps_done, n_steps)` every `interval` steps and
    /// once at the end.
    pub fn run_to_end(
        &mut self,
        interval: usize,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<(), RunError> {
        let n_steps = self.config.n_steps;
        while !self.done {
            let k = self.plant.steps_done();
            if k < n_steps && k.is_multiple_of(interval.max(1)) {
                progress(k, n_steps);
            }
            self.step()?;
        }
        progress(n_steps, n_steps);
        Ok(())
    }

    /// The records and the summary (of the steps done so far, if the run is not done).
    #[must_use]
    pub fn finish(self) -> RunOutput {
        let wall_time_s = self.started.elapsed().as_secs_f64();
        let Recorder { samples, extra_columns, tether_samples, metrics, rotors, power, .. } =
            self.recorder;
        let mut summary = metrics.finish_with_rotors(
            rotors.as_ref().map(|(metrics, _)| metrics),
            &self.config.name,
            self.plant.steps_done(),
            samples.len(),
            wall_time_s,
        );
        if let Some((power, _)) = &power {
            power.finish(self.config.plant.dt, &mut summary);
        }
        RunOutput {
            summary,
            samples,
            extra_columns,
            final_state: *self.plant.state(),
            tether: tether_samples,
        }
    }
}

/// The text of a panic's payload (a `&str` or a `String`, as `panic!` makes them).
#[must_use]
pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic without a message".to_owned())
}

/// The parts a configuration leaves to a program, by their scenario field.
fn program_parts(config: &StackConfig) -> Vec<&'static str> {
    use tmav_control::{AttitudeStage, PositionStage, WinchStage};
    let mut parts = Vec::new();
    if config.position == PositionStage::Program {
        parts.push("position_control");
    }
    if config.attitude == AttitudeStage::Program {
        parts.push("attitude_control");
    }
    if config.winch == WinchStage::Program {
        parts.push("tether.tension_control");
    }
    parts
}

/// The samples, the lumped tether's nodes and the metrics, accumulated step by step.
struct Recorder {
    recording: Recording,
    sample_stride: usize,
    n_steps: usize,
    euler_order: EulerOrder,
    samples: Vec<Sample>,
    extra_columns: ExtraColumns,
    tether_samples: Vec<TetherSample>,
    metrics: MetricsAccumulator,
    /// With rotors: their metrics, and each rotor's thrust limits `[min, max]`, N.
    rotors: Option<(RotorMetrics, Vec<[f64; 2]>)>,
    /// Whether the extra columns start with the rotors' (and the torques).
    rotor_columns: bool,
    /// Whether they include a program's `thrust_cmd`.
    program_columns: bool,
    /// With power: its metrics, and whether there is a battery (its column).
    power: Option<(PowerMetrics, bool)>,
}

impl Recorder {
    fn new(config: &SimulationConfig, recording: Recording, laws: &ControllerStack) -> Self {
        let plant = &config.plant;
        // Sized for the whole run up front when it is small; a long run grows as it goes.
        let expected = config.n_steps / config.sample_stride.max(1) + 2;
        let capacity = match recording {
            Recording::Samples => expected.min(1 << 16),
            Recording::SummaryOnly => 0,
        };
        let (extra_columns, rotor_columns, program_columns) = extra_columns(plant, laws);
        Self {
            recording,
            sample_stride: config.sample_stride.max(1),
            n_steps: config.n_steps,
            euler_order: config.euler_order,
            samples: Vec::with_capacity(capacity),
            extra_columns,
            rotor_columns,
            program_columns,
            power: plant.power.as_ref().map(|p| (PowerMetrics::new(p), p.system.battery.is_some())),
            rotors: plant.rotors.as_ref().map(|r| {
                let limits =
                    r.airframe.rotors().iter().map(|k| k.properties.thrust_range()).collect();
                (RotorMetrics::new(), limits)
            }),
            tether_samples: Vec::new(),
            metrics: MetricsAccumulator::new(
                plant.dt,
                plant.disturbance.map(|d| d.start_time),
                plant.tether.is_some(),
                config.reference.times().to_vec(),
                config.duration(),
            ),
        }
    }

    /// Adds the current instant to the metrics, and to the samples at a sample instant.
    #[inline]
    fn record(
        &mut self,
        plant: &Plant,
        command: &Command,
        applied: &AppliedCommand,
        reference: DVec3,
        is_last: bool,
    ) {
        let config = plant.config();
        let t = plant.time();
        let k = plant.steps_done();
        let state = plant.state();
        let body = &state.body;
        let error = body.position - reference;
        let error_rms = (error.length_squared() / 3.0).sqrt();
        let normal_z = (body.attitude * config.body.thrust_axis_body()).z;
        let commanded_normal = commanded_normal(command, config.body.thrust_axis_body());
        let reading = plant.tether_now();
        let (tension, slack, distance) =
            reading.map_or((0.0, false, 0.0), |r| (r.tension, r.slack, r.span.distance));
        self.metrics.add(
            &Instant {
                time: t,
                error_rms,
                thrust: applied.thrust,
                normal_z,
                commanded_normal_z: commanded_normal.z,
                tension,
                slack,
                length: state.tether.length,
            },
            is_last,
        );
        let rotor_record = plant.rotor_record();
        if let (Some((metrics, limits)), Some((commands, thrusts, _))) =
            (&mut self.rotors, rotor_record)
        {
            metrics.add(thrusts, commands, limits, command.setpoints.unallocated_torque, is_last);
        }
        let power = plant.power_record();
        if let (Some((metrics, _)), Some(record)) = (&mut self.power, power) {
            metrics.add(record, config.dt, is_last);
        }
        let sampled = self.recording == Recording::Samples
            && (k.is_multiple_of(self.sample_stride) || k == self.n_steps);
        if !sampled {
            return;
        }
        let lumped = plant.lumped();
        let turbulence = plant.turbulence();
        self.samples.push(Sample {
            time: t,
            position: body.position,
            velocity: body.velocity,
            reference,
            euler: tmav_attitude::euler_angles(body.attitude, self.euler_order),
            thrust: applied.thrust,
            tilt: normal_z.clamp(-1.0, 1.0).acos(),
            commanded_tilt: commanded_normal.z.clamp(-1.0, 1.0).acos(),
            tension,
            tension_winch: lumped.map_or(tension, |(_, out)| out.tension_winch),
            tension_vehicle: lumped.map_or(tension, |(_, out)| out.tension_vehicle),
            tether_length: if config.tether.is_some() { state.tether.length } else { 0.0 },
            anchor_distance: distance,
            slack,
            reel_in_speed: command.reel_in_speed.unwrap_or(0.0),
            tension_measured: plant.observation().tether.map_or(0.0, |t| t.tension),
            winch_speed: applied.winch_speed,
            disturbance: config.disturbance.map_or(DVec3::ZERO, |d| d.force(t)),
            wind: config
                .air
                .as_ref()
                .map_or(DVec3::ZERO, |air| air.steady_velocity_at(body.position, t) + turbulence),
            error_rms,
        });
        if !self.extra_columns.is_empty() {
            let base = crate::base_record::values(plant, reference);
            self.extra_row(command, rotor_record, power, &base);
        }
        if let Some((tether, _)) = lumped {
            self.tether_samples.push(TetherSample::of(t, tether));
        }
    }
}

/// The extra columns of a run: per rotor its actual thrust and its command, then the torque the
/// rotors produce and the torque asked of them (with rotors); a program's thrust command, and
/// without rotors its torque command (with rotational dynamics); the power's columns (with
/// power). Returns them and whether the rotor and the program columns are there.
fn extra_columns(plant: &PlantConfig, laws: &ControllerStack) -> (ExtraColumns, bool, bool) {
    let mut names = Vec::new();
    let rotors = plant.rotors.as_ref().map_or(0, |r| r.airframe.rotor_count());
    for k in 1..=rotors {
        names.push(format!("rotor_{k}_thrust"));
        names.push(format!("rotor_{k}_command"));
    }
    let torque_cmd = ["torque_cmd_x", "torque_cmd_y", "torque_cmd_z"].map(String::from);
    if rotors > 0 {
        names.extend(["torque_x", "torque_y", "torque_z"].map(String::from));
        names.extend(torque_cmd.clone());
    }
    let program = laws.needs_program();
    if program {
        names.push("thrust_cmd".into());
        if rotors == 0 && plant.attitude == crate::config::AttitudeModel::RigidBody {
            names.extend(torque_cmd);
        }
    }
    if let Some(power) = &plant.power {
        names.extend(POWER_COLUMNS.map(String::from));
        if power.system.battery.is_some() {
            names.extend(BATTERY_COLUMNS.map(String::from));
        }
    }
    names.extend(crate::base_record::column_names(plant));
    if names.is_empty() {
        return (ExtraColumns::none(), false, false);
    }
    (ExtraColumns::with_names(names), rotors > 0, program)
}

impl Recorder {
    /// The extra columns' row for this sample (`base`: a moving base's columns, last).
    fn extra_row(
        &mut self,
        command: &Command,
        rotors: Option<(&[f64], &[f64], DVec3)>,
        power: Option<&PowerRecord>,
        base: &[f64],
    ) {
        let mut row = Vec::with_capacity(self.extra_columns.names().len());
        let asked_torque = command.setpoints.torque_body.or(match command.flight {
            Some(FlightCommand::ThrustTorque { torque_body, .. }) => Some(torque_body),
            _ => None,
        });
        let asked_torque = asked_torque.unwrap_or(DVec3::NAN);
        if let (true, Some((commands, thrusts, torque))) = (self.rotor_columns, rotors) {
            for (thrust, command) in thrusts.iter().zip(commands) {
                row.extend([*thrust, *command]);
            }
            row.extend(torque.to_array());
            row.extend(asked_torque.to_array());
        }
        if self.program_columns {
            row.push(command.flight.map_or(f64::NAN, |f| f.thrust()));
            if !self.rotor_columns {
                row.extend(asked_torque.to_array());
            }
        }
        if let (Some((_, battery)), Some(record)) = (&self.power, power) {
            record.extend_row(&mut row, *battery);
        }
        row.extend_from_slice(base);
        self.extra_columns.push_row(&row);
    }
}

/// The rotor normal a command aimed for: its set point, else its own normal or attitude;
/// NaN when it gives neither.
#[inline]
fn commanded_normal(command: &Command, thrust_axis_body: DVec3) -> DVec3 {
    if let Some(normal) = command.setpoints.normal {
        return normal;
    }
    match command.flight {
        Some(FlightCommand::ThrustNormal { normal, .. }) => normal,
        Some(FlightCommand::ThrustAttitude { attitude, .. }) => attitude * thrust_axis_body,
        _ => DVec3::NAN,
    }
}
