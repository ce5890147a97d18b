//! The plant: the physical world of a scenario (vehicle, tether, winch, wind, ground,
//! disturbance), advanced one control step at a time under a held command (D14).
//!
//! Each step: the controllers read the [`Observation`] (the load cell is read once per step,
//! when the observation is made), the plant applies their [`Command`] within its actuators'
//! limits ([`Plant::step`], which returns the [`AppliedCommand`]), integrates the ODE over
//! the step with RK4 while the lumped-mass tether, if any, advances beside it, checks for
//! divergence and observes again.

use std::cell::Cell;

use glam::{DQuat, DVec3};
use tmav_base::{BaseMotion, PointMotion};
use tmav_control::{
    BaseObservation, Command, Controller, FlightCommand, Observation, Target, TetherObservation,
    VehicleObservation,
};
use tmav_integrate::step;
use tmav_multirotor::RigidBodyState;
use tmav_tether::ViscoelasticState;
use tmav_tether::lumped::{
    AirVelocity, AnchorMotion, LumpedState, TetherOutput, TopMotion, advance, advance_with_anchor,
    output,
};
use tmav_wind::WindField;

use crate::base_clock::BaseClock;
use crate::config::{AttitudeModel, ControlTiming, PlantConfig};
use crate::dynamics::{AppliedCommand, PlantDynamics, PlantState, TetherReading, read_tether_at};
use crate::error::RunError;
use crate::load_cell::LoadCell;
use crate::lumped::{TetherForceHold, attachment, lumped_reading};
use crate::power::{PowerConditions, PowerRecord, PowerState, Thrust, cut_scale};
use crate::rotors::RotorState;

/// Positions farther than this from the origin count as divergence, m, and so does a deployed
/// tether longer than it; scenario files are refused beyond it too.
pub const MAX_POSITION: f64 = 1e6;

/// Speeds above this count as divergence, m/s (a tethered multirotor flies at tens of m/s;
/// 1e4 is past anything physical but keeps the arithmetic far from overflow); scenario files
/// are refused beyond it too.
pub const MAX_SPEED: f64 = 1e4;

/// How far a commanded direction's squared length may be from 1: a unit vector computed in
/// f64 is within a few 1e-16; 1e-6 accepts any normalised vector and refuses a forgotten
/// normalisation or a zero vector.
const UNIT_TOLERANCE: f64 = 1e-6;

/// The physical world, stepped by a controller's commands. `tmav-scenario` builds one from a
/// scenario file (`Scenario::plant`); its crate docs show it stepped by hand.
#[derive(Clone, Debug)]
pub struct Plant {
    config: PlantConfig,
    thrust_axis_to_z: DQuat,
    steps_done: usize,
    /// `steps_done * dt`, s, kept beside the count (the conversion is not free, and the time
    /// is read several times a step).
    time: f64,
    state: PlantState,
    /// The winch's actual reel-in speed over the last step (at rest at t = 0).
    winch_speed: f64,
    load_cell: Option<LoadCell>,
    /// The rotors' speeds, commands and failures, when the vehicle has rotors.
    rotors: Option<RotorState>,
    /// A lumped-mass tether advances beside the ODE, once per step.
    lumped: Option<(LumpedState, TetherOutput)>,
    /// The battery's energy and the last step's power, when power is modelled.
    power: Option<PowerState>,
    /// The turbulence is a sampled random process: one sample per step, held over its stages.
    wind: Option<WindField>,
    /// The air over a lumped tether's nodes for the current step.
    tether_air: Vec<DVec3>,
    tether_force: TetherForceHold,
    last_disturbance: Cell<(f64, DVec3)>,
    /// The base's state at the last time asked (a ship's is costly, and asked for again).
    base_clock: BaseClock,
    /// The true tether at the observation's state (read once per step, shared by the
    /// observation and the records).
    reading: Option<TetherReading>,
    observation: Observation,
    applied: AppliedCommand,
    fault: Option<RunError>,
}

impl Plant {
    /// The plant at t = 0, observed (its load cell read once).
    #[must_use]
    pub fn new(config: PlantConfig) -> Self {
        let state = PlantState {
            body: config.initial_body,
            tether: config
                .tether
                .map_or(ViscoelasticState { inner_elongation: 0.0, length: 0.0 }, |t| t.initial),
        };
        let lumped = config.lumped.as_ref().map(|model| {
            let tether = model.initial.clone();
            // The drag of the first step's force on the vehicle is that of the air at t = 0
            // (still air reads as zero; a wind, or a tether carried by a moving base through
            // still air, is what the nodes move against).
            let air: Vec<DVec3> = config.air.as_ref().map_or_else(Vec::new, |air| {
                tether.positions().iter().map(|p| air.wind.velocity_at(*p, 0.0)).collect()
            });
            let air = if air.is_empty() {
                AirVelocity::Uniform(DVec3::ZERO)
            } else {
                AirVelocity::PerNode(&air)
            };
            let out = output(&model.params, &tether, air);
            (tether, out)
        });
        let tether_force = lumped.as_ref().map_or(TetherForceHold::ZERO, |(_, out)| {
            TetherForceHold { time: 0.0, force: out.force_on_attachment, slope: DVec3::ZERO }
        });
        let mut plant = Self {
            thrust_axis_to_z: tmav_control::thrust_axis_to_z(config.body.thrust_axis_body()),
            load_cell: config.tether.as_ref().map(|setup| LoadCell::new(&setup.tension_sensor)),
            rotors: config.rotors.as_ref().map(|rotors| RotorState::new(rotors, config.dt)),
            wind: config.air.as_ref().map(|air| air.wind.clone()),
            power: config.power.as_ref().map(PowerState::new),
            config,
            steps_done: 0,
            time: 0.0,
            state,
            winch_speed: 0.0,
            lumped,
            tether_air: Vec::new(),
            tether_force,
            last_disturbance: Cell::new((f64::NAN, DVec3::ZERO)),
            base_clock: BaseClock::new(),
            reading: None,
            observation: Observation::at_rest(0.0, DVec3::ZERO),
            applied: AppliedCommand::IDLE,
            fault: None,
        };
        plant.observe();
        plant
    }

    /// Applies `command` over one step and advances to the next step's start, where it is
    /// observed again. Returns what was applied.
    #[inline]
    pub fn step(&mut self, command: &Command) -> Result<AppliedCommand, RunError> {
        let applied = self.apply(command)?;
        self.advance()?;
        Ok(applied)
    }

    /// What the controllers see now.
    #[must_use]
    #[inline]
    pub fn observation(&self) -> &Observation {
        &self.observation
    }

    /// The time now, s: the steps done times the step (so it is bit-identical to the
    /// step instants `k dt`).
    #[must_use]
    #[inline]
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Steps done since t = 0.
    #[must_use]
    #[inline]
    pub fn steps_done(&self) -> usize {
        self.steps_done
    }

    /// The parameters.
    #[must_use]
    #[inline]
    pub fn config(&self) -> &PlantConfig {
        &self.config
    }

    /// The integrated state now.
    #[must_use]
    #[inline]
    pub fn state(&self) -> &PlantState {
        &self.state
    }

    /// The lumped-mass tether's state and its output now.
    #[must_use]
    #[inline]
    pub fn lumped(&self) -> Option<&(LumpedState, TetherOutput)> {
        self.lumped.as_ref()
    }

    /// The turbulent air velocity held over the current step, m/s.
    #[must_use]
    #[inline]
    pub fn turbulence(&self) -> DVec3 {
        self.wind.as_ref().map_or(DVec3::ZERO, WindField::turbulence_velocity)
    }

    /// The rotors' thrust commands and actual thrusts at this step's start (N), and their
    /// torque on the body (N m), when the vehicle has rotors.
    #[must_use]
    pub fn rotor_record(&self) -> Option<(&[f64], &[f64], DVec3)> {
        self.rotors.as_ref().map(|r| (r.commanded(), r.thrusts(), r.wrench_at[0].torque_body))
    }

    /// The power of the step that starts now (its demand, the tether's operating point, the
    /// battery), once a command has been applied, when power is modelled.
    #[must_use]
    pub fn power_record(&self) -> Option<&PowerRecord> {
        self.power.as_ref().and_then(PowerState::record)
    }

    /// The last command applied.
    #[must_use]
    #[inline]
    pub fn applied(&self) -> &AppliedCommand {
        &self.applied
    }

    /// The true tether at this state, as the records show it: the reading made for the
    /// observation, read again for a massless tether attached off the centre of mass when
    /// an ideal attitude has been imposed since (the attachment point moved with it).
    #[must_use]
    #[inline]
    pub fn tether_now(&self) -> Option<TetherReading> {
        match (&self.config.tether, self.reading) {
            (Some(_), Some(reading)) if self.lumped.is_some() => Some(reading),
            (Some(setup), Some(reading)) => Some(if setup.attachment_offset_body == DVec3::ZERO {
                reading
            } else {
                read_tether_at(setup, &self.winch_at(self.time, setup.anchor), &self.state)
            }),
            _ => None,
        }
    }

    /// Reads the vehicle, the tether and the load cell at the current state (once per step:
    /// the load cell's delay line and noise advance with each reading).
    #[inline]
    fn observe(&mut self) {
        self.observation.time = self.time;
        self.observation.vehicle = vehicle_observation(&self.state.body);
        if let (Some(plant), Some(rotors)) = (&self.config.rotors, &mut self.rotors) {
            self.observation.rotors = Some(rotors.observation(plant, self.time));
        }
        if !self.config.base.is_fixed() {
            self.observation.base =
                Some(base_observation(&self.config.base, self.base_state_at(self.time), self.time));
        }
        // In free flight the tether's parts stay `None`, as set at t = 0.
        if self.config.tether.is_none() {
            return;
        }
        let state = &self.state;
        let reading = match (&self.config.tether, &self.config.lumped, &self.lumped) {
            (Some(setup), Some(model), Some((tether, out))) => {
                Some(lumped_reading(setup, model, tether, out, &state.body))
            }
            (Some(setup), _, _) => {
                Some(read_tether_at(setup, &self.winch_at(self.time, setup.anchor), state))
            }
            _ => None,
        };
        // The massless tether's tension is the same at the winch, where the load cell sits; a
        // lumped tether's reading is the tension its load cell measures (at the winch).
        let measured = match (&mut self.load_cell, &reading) {
            (Some(cell), Some(reading)) => cell.measure(reading.tension),
            _ => 0.0,
        };
        self.reading = reading;
        self.observation.tether = self.tether_observation(measured);
    }

    #[inline]
    fn tether_observation(&self, measured_tension: f64) -> Option<TetherObservation> {
        let (setup, reading) = (self.config.tether.as_ref()?, self.reading.as_ref()?);
        Some(tether_observation(
            &self.winch_at(self.time, setup.anchor),
            reading,
            measured_tension,
            &self.state,
            self.winch_speed,
        ))
    }

    /// The winch at `offset` on the base at time `t` (the offset itself, at rest, on a fixed
    /// base).
    #[inline]
    fn winch_at(&self, t: f64, offset: DVec3) -> PointMotion {
        self.base_clock.point_at(&self.config.base, t, offset)
    }

    /// The base's state at `t` (computed once per time).
    #[inline]
    pub(crate) fn base_state_at(&self, t: f64) -> tmav_base::BaseState {
        self.base_clock.state_at(&self.config.base, t)
    }

    /// Checks `command` and applies it: the thrust within the thrust range, the reel speed
    /// through the winch's limits and dynamics, and with ideal attitude the attitude at once.
    #[inline]
    pub(crate) fn apply(&mut self, command: &Command) -> Result<AppliedCommand, RunError> {
        if let Some(fault) = &self.fault {
            return Err(fault.clone());
        }
        let mut applied = self.applied_for(command, self.winch_speed).map_err(|error| {
            let (name, value, rule) = error;
            RunError::Command { time: self.time(), name, value, rule }
        })?;
        if let (Some(plant), Some(rotors), Some(FlightCommand::RotorThrusts(thrusts))) =
            (&self.config.rotors, &mut self.rotors, &command.flight)
        {
            let wrench = rotors.apply(plant, thrusts, self.time);
            applied.thrust = wrench.force_body.dot(self.config.body.thrust_axis_body());
        }
        if self.config.attitude == AttitudeModel::Ideal && !self.config.fixed {
            self.state.body.attitude = applied.attitude;
            self.state.body.rate_body = DVec3::ZERO;
        }
        if self.power.is_some() {
            self.limit_to_power(&mut applied, command);
        }
        self.winch_speed = applied.winch_speed;
        self.applied = applied;
        Ok(applied)
    }

    /// The step's power at the thrust applied; when tether and battery cannot give it, the
    /// thrust cut to what they can (with rotors, their commands scaled together; power.rs).
    fn limit_to_power(&mut self, applied: &mut AppliedCommand, command: &Command) {
        let turbulence = self.turbulence();
        let (Some(setup), Some(power)) = (&self.config.power, &mut self.power) else { return };
        let body = &self.state.body;
        let wind = self.config.air.as_ref().map_or(DVec3::ZERO, |air| {
            air.steady_velocity_at(body.position, self.time) + turbulence
        });
        let axis_body = self.config.body.thrust_axis_body();
        let c = PowerConditions {
            air_relative: wind - body.velocity,
            thrust_axis: body.attitude * axis_body,
            deployed_length: self.state.tether.length,
            dt: self.config.dt,
        };
        let (Some(rotor_plant), Some(rotors), Some(FlightCommand::RotorThrusts(asked))) =
            (&self.config.rotors, &mut self.rotors, &command.flight)
        else {
            let thrust = applied.thrust;
            let demand = |scale: f64| setup.demand(Thrust::Total(scale * thrust), &c);
            let full = demand(1.0);
            if let Some(available) = power.step(setup, full, full, &c) {
                let scale = cut_scale(available, demand);
                applied.thrust = scale * thrust;
                power.settle(setup, demand(scale), &c);
            }
            return;
        };
        let commands = asked.as_slice();
        let n = commands.len();
        let settled = |rotors: &RotorState, scale: f64| {
            setup.demand(
                Thrust::Rotors(&rotors.settled_thrusts(rotor_plant, commands, scale)[..n]),
                &c,
            )
        };
        let drawn = setup.demand(Thrust::Rotors(rotors.thrusts()), &c);
        let Some(available) = power.step(setup, settled(rotors, 1.0), drawn, &c) else { return };
        let scale = cut_scale(available, |s| settled(rotors, s));
        if scale < 1.0 {
            let mut scaled = [0.0; tmav_control::MAX_ROTORS];
            scaled.iter_mut().zip(commands).for_each(|(cut, &asked)| *cut = scale * asked);
            if let Some(scaled) = tmav_control::RotorThrusts::new(&scaled[..n]) {
                let wrench = rotors.apply(rotor_plant, &scaled, self.time);
                applied.thrust = wrench.force_body.dot(axis_body);
                // The records keep the controller's commands; the thrusts show the cut.
                rotors.commanded[..n].copy_from_slice(commands);
            }
        }
        power.settle(setup, setup.demand(Thrust::Rotors(rotors.thrusts()), &c), &c);
    }

    /// What the plant applies for `command`, the winch's speed over the last step having
    /// been `winch_speed`; or the command's name, value and the rule it broke.
    #[inline]
    fn applied_for(
        &self,
        command: &Command,
        winch_speed: f64,
    ) -> Result<AppliedCommand, (&'static str, Option<f64>, String)> {
        let config = &self.config;
        // Borrowed: a flight command is large (rotor thrusts inline) and this runs every step.
        let Some(flight) = &command.flight else {
            return Err((
                "flight",
                None,
                "there is none: the plant needs a flight command every step".into(),
            ));
        };
        let thrust = finite("thrust", flight.thrust())?
            .clamp(config.thrust_range.min, config.thrust_range.max);
        let mut applied = AppliedCommand { thrust, ..AppliedCommand::IDLE };
        match (config.attitude, flight) {
            (_, FlightCommand::RotorThrusts(thrusts)) => {
                let count = config.rotors.as_ref().map(|r| r.airframe.rotor_count());
                if count != Some(thrusts.as_slice().len()) {
                    return Err((
                        "flight",
                        None,
                        format!(
                            "rotor_thrusts: the airframe has {} rotors, the command gives {}",
                            count.unwrap_or(0),
                            thrusts.as_slice().len()
                        ),
                    ));
                }
                for &thrust in thrusts.as_slice() {
                    finite("rotor_thrusts", thrust)?;
                }
            }
            (AttitudeModel::RigidBody, _) if config.rotors.is_some() => {
                return Err(("flight", None, "the vehicle has rotors: the plant takes one thrust per rotor (rotor_thrusts); the built-in allocation makes them from a thrust and torque".into()));
            }
            (AttitudeModel::Ideal, &FlightCommand::ThrustNormal { normal, .. }) => {
                unit(["normal.x", "normal.y", "normal.z"], normal)?;
                applied.normal = normal;
                applied.attitude =
                    tmav_attitude::attitude_from_normal(normal) * self.thrust_axis_to_z;
            }
            (AttitudeModel::Ideal, &FlightCommand::ThrustAttitude { attitude, .. }) => {
                unit_quaternion(attitude)?;
                applied.normal = attitude * config.body.thrust_axis_body();
                applied.attitude = attitude;
            }
            (AttitudeModel::RigidBody, &FlightCommand::ThrustTorque { torque_body, .. }) => {
                for (name, value) in [
                    ("torque_body.x", torque_body.x),
                    ("torque_body.y", torque_body.y),
                    ("torque_body.z", torque_body.z),
                ] {
                    finite(name, value)?;
                }
                applied.torque_body = torque_body;
            }
            (AttitudeModel::Ideal, _) => {
                return Err(("flight", None, "with ideal attitude the plant takes a rotor normal or an attitude (thrust_normal, thrust_attitude), not a torque".into()));
            }
            (AttitudeModel::RigidBody, _) => {
                return Err(("flight", None, "the vehicle's rotational dynamics need a body torque (thrust_torque): close the attitude loop, or choose ideal attitude".into()));
            }
        }
        applied.winch_speed = match (&config.tether, command.reel_in_speed) {
            (Some(setup), Some(speed)) => setup.winch.reel_in_speed_after(
                winch_speed,
                finite("reel_in_speed", speed)?,
                config.dt,
            ),
            (Some(_), None) => {
                return Err(("reel_in_speed", None, "there is none: a tethered plant needs a winch command every step (0 holds the drum)".into()));
            }
            (None, Some(_)) => {
                return Err((
                    "reel_in_speed",
                    None,
                    "there is no tether, so no winch to command".into(),
                ));
            }
            (None, None) => 0.0,
        };
        Ok(applied)
    }

    /// Integrates one step under the applied command and observes the next step's start.
    #[inline]
    pub(crate) fn advance(&mut self) -> Result<(), RunError> {
        self.advance_with(None)
    }

    /// As [`Plant::advance`], with `controller` evaluated at every integrator stage towards
    /// `target` (continuous control timing; the controller must be memoryless).
    pub(crate) fn advance_continuous(
        &mut self,
        controller: &mut dyn Controller,
        target: Target,
    ) -> Result<(), RunError> {
        let controller = std::cell::RefCell::new(controller);
        let stage = |t: f64, state: &PlantState| {
            let observation = self.stage_observation(t, state);
            let command = controller.borrow_mut().command(&observation, &target);
            // A bad command at a stage makes the state non-finite, which the divergence
            // check reports at the step's end.
            self.applied_for(&command, self.winch_speed)
                .unwrap_or(AppliedCommand { thrust: f64::NAN, ..AppliedCommand::IDLE })
        };
        let next = self.integrated(Some(&stage));
        self.finish_step(next)
    }

    /// The observation at an integrator stage (continuous timing): the true tension.
    fn stage_observation(&self, t: f64, state: &PlantState) -> Observation {
        let tether = self.config.tether.as_ref().map(|setup| {
            let winch = self.winch_at(t, setup.anchor);
            let reading = read_tether_at(setup, &winch, state);
            tether_observation(&winch, &reading, reading.tension, state, self.winch_speed)
        });
        let base = (!self.config.base.is_fixed())
            .then(|| base_observation(&self.config.base, self.base_state_at(t), t));
        Observation { base, ..observation_of(t, state, tether) }
    }

    #[inline]
    fn advance_with(
        &mut self,
        stage: Option<crate::dynamics::StageCommands<'_>>,
    ) -> Result<(), RunError> {
        if let Some(fault) = &self.fault {
            return Err(fault.clone());
        }
        let next = self.integrated(stage);
        self.finish_step(next)
    }

    /// The state after one RK4 (or Euler) step from now.
    #[inline]
    fn integrated(&self, stage: Option<crate::dynamics::StageCommands<'_>>) -> PlantState {
        let system = PlantDynamics {
            config: &self.config,
            held: &self.applied,
            stage_commands: stage,
            last_disturbance: &self.last_disturbance,
            turbulence: self.turbulence(),
            tether_force: self.tether_force,
            rotors: self.rotors.as_ref().map(|rotors| (rotors, self.time)),
            base_clock: &self.base_clock,
        };
        step(&system, self.config.method, self.time(), &self.state, self.config.dt)
    }

    /// Takes the integrated state, advances the air and the lumped tether, checks, observes.
    #[inline]
    fn finish_step(&mut self, next: PlantState) -> Result<(), RunError> {
        let result = self.try_finish_step(next);
        if let Err(error) = &result {
            self.fault = Some(error.clone());
        }
        result
    }

    #[inline]
    fn try_finish_step(&mut self, next: PlantState) -> Result<(), RunError> {
        let (t, dt) = (self.time(), self.config.dt);
        self.state = next;
        // The air over a lumped tether's nodes for the step: the wind (with the turbulence
        // sample held over this step); still air without a wind.
        let tether_in_wind = match (&self.lumped, &self.wind) {
            (Some((tether, _)), Some(wind)) => {
                self.tether_air.clear();
                self.tether_air
                    .extend(tether.positions().iter().map(|p| wind.velocity_at(*p, t + 0.5 * dt)));
                true
            }
            _ => false,
        };
        if let Some(wind) = &mut self.wind {
            wind.advance();
        }
        if let Some(rotors) = &mut self.rotors {
            rotors.finish_step();
        }
        check(&self.config, t + dt, &self.state)?;
        if let (Some(setup), Some(model), Some((tether, out))) =
            (&self.config.tether, &self.config.lumped, &mut self.lumped)
        {
            let (position, velocity) = attachment(setup, &self.state.body);
            let air = if tether_in_wind {
                AirVelocity::PerNode(&self.tether_air)
            } else {
                AirVelocity::Uniform(DVec3::ZERO)
            };
            let top = TopMotion { position, velocity };
            let speed = self.applied.winch_speed;
            let next = if self.config.base.is_fixed() {
                advance(&model.params, tether, dt, top, air, speed)
            } else {
                let winch = self.base_clock.point_at(&self.config.base, t + dt, setup.anchor);
                let anchor = AnchorMotion { position: winch.position, velocity: winch.velocity };
                advance_with_anchor(&model.params, tether, dt, anchor, top, air, speed)
            }
            .map_err(|error| RunError::Tether { time: t, error })?;
            // Second-order coupling: over the next step the vehicle sees the force
            // extrapolated from the last two tether steps.
            let slope = (next.force_on_attachment - out.force_on_attachment) / dt;
            self.tether_force =
                TetherForceHold { time: t + dt, force: next.force_on_attachment, slope };
            self.state.tether.length = tether.deployed_length();
            *out = next;
        }
        self.steps_done += 1;
        self.time = self.steps_done as f64 * dt;
        self.observe();
        Ok(())
    }

    /// Whether the controllers run at every integrator stage.
    #[must_use]
    #[inline]
    pub fn is_continuous(&self) -> bool {
        self.config.control_timing == ControlTiming::Continuous
    }
}

#[inline]
fn observation_of(time: f64, state: &PlantState, tether: Option<TetherObservation>) -> Observation {
    Observation {
        time,
        vehicle: vehicle_observation(&state.body),
        tether,
        rotors: None,
        base: None,
    }
}

/// What the controllers may know of a moving base at `t` (whose state is `state`): its
/// motion, and its track's heading.
fn base_observation(base: &BaseMotion, state: tmav_base::BaseState, t: f64) -> BaseObservation {
    BaseObservation {
        position: state.position,
        velocity: state.velocity,
        acceleration: state.acceleration,
        attitude: state.attitude,
        angular_velocity: state.angular_velocity,
        heading: base.track_at(t).heading(),
    }
}

#[inline]
fn vehicle_observation(body: &RigidBodyState) -> VehicleObservation {
    VehicleObservation {
        position: body.position,
        velocity: body.velocity,
        attitude: body.attitude,
        rate_body: body.rate_body,
    }
}

#[inline]
fn tether_observation(
    winch: &PointMotion,
    reading: &TetherReading,
    measured_tension: f64,
    state: &PlantState,
    winch_speed: f64,
) -> TetherObservation {
    TetherObservation {
        tension: measured_tension,
        anchor: winch.position,
        anchor_velocity: winch.velocity,
        attachment: reading.attachment,
        toward_anchor: reading.span.toward_anchor,
        pull_direction: reading.force.try_normalize().unwrap_or(reading.span.toward_anchor),
        distance: reading.span.distance,
        distance_rate: reading.span.distance_rate,
        deployed_length: state.tether.length,
        winch_speed,
    }
}

#[inline]
fn finite(name: &'static str, value: f64) -> Result<f64, (&'static str, Option<f64>, String)> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err((name, Some(value), "must be a finite number".into()))
    }
}

#[inline]
fn unit(names: [&'static str; 3], v: DVec3) -> Result<(), (&'static str, Option<f64>, String)> {
    if v.is_finite() && (v.length_squared() - 1.0).abs() <= UNIT_TOLERANCE {
        return Ok(());
    }
    for (name, value) in names.into_iter().zip(v.to_array()) {
        finite(name, value)?;
    }
    let squared = v.length_squared();
    if (squared - 1.0).abs() > UNIT_TOLERANCE {
        let name = names[0].split('.').next().unwrap_or("direction");
        return Err((name, None, format!("must be a unit vector, got length {}", squared.sqrt())));
    }
    Ok(())
}

#[inline]
fn unit_quaternion(q: DQuat) -> Result<(), (&'static str, Option<f64>, String)> {
    if q.is_finite() && (q.length_squared() - 1.0).abs() <= UNIT_TOLERANCE {
        return Ok(());
    }
    for (name, value) in
        ["attitude.x", "attitude.y", "attitude.z", "attitude.w"].into_iter().zip(q.to_array())
    {
        finite(name, value)?;
    }
    let squared = q.length_squared();
    if (squared - 1.0).abs() > UNIT_TOLERANCE {
        return Err((
            "attitude",
            None,
            format!("must be a unit quaternion, got norm {}", squared.sqrt()),
        ));
    }
    Ok(())
}

#[inline]
fn check(config: &PlantConfig, t: f64, state: &PlantState) -> Result<(), RunError> {
    let diverged = |state: &'static str, value: f64, reason: &'static str| {
        Err(RunError::Diverged { time: t, state, value, reason })
    };
    if !state.body.is_finite()
        && let Some((name, value)) = state.body.first_non_finite()
    {
        return diverged(vehicle_name(name), value, "not a finite number");
    }
    if config.tether.is_some() {
        if !state.tether.inner_elongation.is_finite() {
            return diverged(
                "tether.inner_elongation",
                state.tether.inner_elongation,
                "not a finite number",
            );
        }
        if state.tether.length.is_nan() || state.tether.length <= 0.0 {
            return diverged(
                "tether.length",
                state.tether.length,
                "the deployed length must stay positive: the winch reeled in the whole tether",
            );
        }
        if state.tether.length > MAX_POSITION {
            return diverged(
                "tether.length",
                state.tether.length,
                "longer than 1e6 m: the winch paid out without bound",
            );
        }
    }
    let reach = state.body.position.abs().max_element();
    if reach > MAX_POSITION {
        return diverged("vehicle.position", reach, "farther than 1e6 m from the origin");
    }
    let speed = state.body.velocity.abs().max_element();
    if speed > MAX_SPEED {
        return diverged("vehicle.velocity", speed, "faster than 1e4 m/s");
    }
    Ok(())
}

fn vehicle_name(name: &'static str) -> &'static str {
    match name {
        "position.x" => "vehicle.position.x",
        "position.y" => "vehicle.position.y",
        "position.z" => "vehicle.position.z",
        "velocity.x" => "vehicle.velocity.x",
        "velocity.y" => "vehicle.velocity.y",
        "velocity.z" => "vehicle.velocity.z",
        "attitude.x" => "vehicle.attitude.x",
        "attitude.y" => "vehicle.attitude.y",
        "attitude.z" => "vehicle.attitude.z",
        "attitude.w" => "vehicle.attitude.w",
        "rate_body.x" => "vehicle.rate_body.x",
        "rate_body.y" => "vehicle.rate_body.y",
        _ => "vehicle.rate_body.z",
    }
}
