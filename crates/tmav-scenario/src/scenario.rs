//! Validated scenarios: the file's sections validated (each in its module) and assembled into
//! a simulation's configuration.

use tmav_control::{Controller, PositionStage, StackConfig, WinchStage};
use tmav_sim::{
    BaseMotion, NoProgram, Plant, PlantConfig, ProgramMismatch, Recording, Reference, Simulation,
    SimulationConfig, ThrustRange,
};

use crate::checker::Checker;
use crate::error::ScenarioError;
use crate::schema::base::BaseContext;
use crate::schema::position_control::PositionContext;
use crate::schema::rotors::{RotorContext, Rotors};
use crate::schema::tether::LumpedContext;
use crate::schema::{self, ScenarioSpec};
use crate::spec::*;

/// A validated scenario, ready to run.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// The file's content as read.
    pub spec: ScenarioSpec,
    /// What the simulation is built from: the plant, the built-in laws, the reference.
    pub config: SimulationConfig,
}

/// Parses a scenario file's text. Errors name the field path and the rule; the caller adds
/// the file name.
pub fn parse_spec(text: &str) -> Result<ScenarioSpec, ScenarioError> {
    crate::tagged::read_json(text)
}

impl Scenario {
    /// Parses and validates a scenario file's text.
    pub fn from_json(text: &str) -> Result<Self, Vec<ScenarioError>> {
        let spec = parse_spec(text).map_err(|e| vec![e])?;
        Self::from_spec(spec)
    }

    /// Validates a spec. All broken rules are returned, each with its field path.
    pub fn from_spec(spec: ScenarioSpec) -> Result<Self, Vec<ScenarioError>> {
        let mut c = Checker::new();
        name_rule(&mut c, &spec.name);
        let steps = schema::simulation::validate(&mut c, &spec.simulation);
        let sample_stride = schema::output::sample_stride(&mut c, &spec.output, steps.dt);
        schema::output::sample_count_rule(&mut c, steps.n_steps, sample_stride);
        let env = &spec.environment;
        let ground = schema::environment::validate(&mut c, env);
        let vehicle = schema::vehicle::validate(&mut c, &spec.vehicle, ground);
        let attitude = schema::attitude_control::validate(
            &mut c,
            &spec.attitude_control,
            spec.vehicle.inertia,
            steps.dt,
        );
        let rotor_context = RotorContext {
            duration: steps.n_steps as f64 * spec.simulation.dt,
            weight: spec.vehicle.mass * env.gravity,
        };
        let rotors = schema::rotors::validate(&mut c, &spec.vehicle.rotors, &rotor_context);
        if let Ok(Some(rotors)) = &rotors {
            rotor_rules(&mut c, &spec, rotors);
        }
        let base = schema::base::validate(&mut c, &spec.base, &base_context(&spec));
        let lumped_context = LumpedContext {
            dt: steps.dt,
            gravity: env.gravity,
            air_density: env.air_density,
            initial_body: &vehicle.initial_body,
            base: base.as_ref().unwrap_or(&BaseMotion::Fixed),
        };
        let tether = schema::tether::validate(&mut c, &spec.tether, &lumped_context);
        let power = schema::power::validate(&mut c, &spec.power, &power_context(&spec, &rotors));
        schema::envelope::validate(&mut c, &spec.envelope);
        if c.error_count() == 0 {
            let rotor_plant = rotors.as_ref().ok().and_then(Option::as_ref).map(|r| &r.plant);
            crate::envelope::checked(&mut c, &spec, rotor_plant, power.as_ref());
        }
        let position_context = PositionContext {
            mass: spec.vehicle.mass,
            gravity: env.gravity,
            thrust_range: vehicle.thrust_range,
            tethered: spec.tether != TetherSpec::None,
            winch_setpoint: matches!(
                spec.tether.tension_control(),
                Some(TensionControlSpec::Proportional(_) | TensionControlSpec::Feedforward(_))
            ),
        };
        let position =
            schema::position_control::validate(&mut c, &spec.position_control, &position_context);
        let reference = schema::reference::validate(&mut c, &spec.reference);
        let disturbance = schema::disturbance::validate(&mut c, &spec.disturbance);
        let air = schema::wind::air_setup(&mut c, &spec, spec.simulation.dt);
        program_rules(&mut c, &spec);
        moving_reference_rules(&mut c, &spec);
        refuse_discrete_states_in_continuous_timing(&mut c, &spec);
        c.finish()?;
        // Every constructor above succeeded when no rule was broken; a None here would be a
        // rule missing from the checks, reported rather than unwrapped.
        let internal = |path: &str| {
            vec![ScenarioError::new(
                path,
                "internal: refused by its model without a matching rule here",
            )]
        };
        let (attitude_stage, attitude_model) =
            attitude.ok_or_else(|| internal("attitude_control"))?;
        let tether = tether.ok_or_else(|| internal("tether"))?;
        let rotors = rotors.map_err(|()| internal("vehicle.rotors"))?;
        let base = base.ok_or_else(|| internal("base"))?;
        let plant = PlantConfig {
            dt: spec.simulation.dt,
            method: steps.method,
            control_timing: steps.control_timing,
            gravity: env.gravity,
            ground,
            body: vehicle.body.ok_or_else(|| internal("vehicle"))?,
            thrust_range: vehicle.thrust_range.ok_or_else(|| internal("vehicle.thrust_min"))?,
            rotors: rotors.as_ref().map(|r| r.plant.clone()),
            attitude: attitude_model,
            fixed: vehicle.fixed,
            initial_body: vehicle.initial_body,
            tether: tether.plant,
            lumped: tether.lumped,
            disturbance,
            air,
            power,
            base,
        };
        let controllers = StackConfig {
            position: position.ok_or_else(|| internal("position_control"))?,
            attitude: attitude_stage,
            winch: tether.winch,
            thrust_axis_body: plant.body.thrust_axis_body(),
            dt: spec.simulation.dt,
            rotors: rotors.map(|r| r.allocation),
        };
        let config = SimulationConfig {
            name: spec.name.clone(),
            plant,
            controllers,
            reference: reference.ok_or_else(|| internal("reference"))?,
            n_steps: steps.n_steps,
            sample_stride,
            euler_order: schema::output::euler_order(&spec.output),
        };
        Ok(Scenario { spec, config })
    }

    /// The scenario's name.
    #[must_use]
    pub fn name(&self) -> &str {
        &self.spec.name
    }

    /// Simulated duration, s.
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.config.duration()
    }

    /// Steps over the duration.
    #[must_use]
    pub fn n_steps(&self) -> usize {
        self.config.n_steps
    }

    /// The step, s.
    #[must_use]
    pub fn dt(&self) -> f64 {
        self.config.plant.dt
    }

    /// The plant's parameters.
    #[must_use]
    pub fn plant_config(&self) -> &PlantConfig {
        &self.config.plant
    }

    /// The desired positions.
    #[must_use]
    pub fn reference(&self) -> &Reference {
        &self.config.reference
    }

    /// The vehicle's thrust range, N.
    #[must_use]
    pub fn thrust_range(&self) -> ThrustRange {
        self.config.plant.thrust_range
    }

    /// The built-in position law's tilt limit `phi_max`, rad (`None` when a program flies).
    #[must_use]
    pub fn tilt_max(&self) -> Option<f64> {
        match &self.config.controllers.position {
            PositionStage::Paper(law) => Some(law.config().limits.tilt_max),
            PositionStage::ForceVector(stage) => Some(stage.controller.config().limits.tilt_max),
            PositionStage::Program => None,
        }
    }

    /// The built-in winch law's tension set point `T*`, N (`None` in free flight or when a
    /// program drives the winch).
    #[must_use]
    pub fn tension_setpoint(&self) -> Option<f64> {
        match self.config.controllers.winch {
            WinchStage::None | WinchStage::Program => None,
            _ => Some(self.config.controllers.tension_setpoint()),
        }
    }

    /// Whether the scenario leaves a part to a program (`kind: external`): it then runs only
    /// from code, with a controller.
    #[must_use]
    pub fn needs_program(&self) -> bool {
        self.config.controllers.needs_program()
    }

    /// The fields whose kind is `external` (left to a program), in file order.
    #[must_use]
    pub fn program_parts(&self) -> Vec<&'static str> {
        let c = &self.config.controllers;
        let mut parts = Vec::new();
        if c.position == PositionStage::Program {
            parts.push("position_control");
        }
        if c.attitude == tmav_control::AttitudeStage::Program {
            parts.push("attitude_control");
        }
        if c.winch == WinchStage::Program {
            parts.push("tether.tension_control");
        }
        parts
    }

    /// Why a command line (which flies only built-in laws) cannot run this scenario, if it
    /// cannot: the fields left to a program.
    #[must_use]
    pub fn needs_program_message(&self) -> Option<String> {
        let parts = self.program_parts();
        (!parts.is_empty()).then(|| {
            format!(
                "{}: kind \"external\" leaves it to a program, so this scenario needs a controller from code (Scenario::simulation_with, docs/controllers.md); the command line flies built-in laws only",
                parts.join(", ")
            )
        })
    }

    /// The plant at t = 0, to step by hand.
    #[must_use]
    pub fn plant(&self) -> Plant {
        Plant::new(self.config.plant.clone())
    }

    /// A simulation of this scenario with its built-in laws (refused when it leaves a part to
    /// a program).
    pub fn simulation(
        &self,
        recording: Recording,
    ) -> Result<Simulation<NoProgram>, ProgramMismatch> {
        Simulation::new(self.config.clone(), recording)
    }

    /// A simulation of this scenario flying `program` for the parts it leaves to one.
    pub fn simulation_with<P: Controller>(
        &self,
        program: P,
        recording: Recording,
    ) -> Result<Simulation<P>, ProgramMismatch> {
        Simulation::with_program(self.config.clone(), program, recording)
    }
}

/// The longest name: run folders are named after scenarios, and most file systems take 255
/// bytes a name; 200 leaves room for the `.NAME.partial-PID` folders written beside them.
pub const MAX_NAME_LENGTH: usize = 200;

fn name_rule(c: &mut Checker, name: &str) {
    if name.is_empty()
        || !name.chars().all(|ch| ch.is_ascii_alphanumeric() || "-_.".contains(ch))
        || name.starts_with('.')
    {
        c.fail(
            "name",
            format!(
                "must be a non-empty folder name of letters, digits, '-', '_' and '.', not starting with '.', got {name:?}"
            ),
        );
    } else if name.len() > MAX_NAME_LENGTH {
        c.fail(
            "name",
            format!(
                "must be at most {MAX_NAME_LENGTH} characters (it names the output folder), got {}",
                name.len()
            ),
        );
    }
}

/// An airframe must fit the rest of the vehicle: rotational dynamics, its thrust axis, and the
/// laws' thrust bounds within what its rotors can give.
fn rotor_rules(c: &mut Checker, spec: &ScenarioSpec, rotors: &Rotors) {
    if spec.attitude_control == AttitudeControlSpec::Ideal {
        c.fail(
            "attitude_control",
            "must be inner_loop or external with vehicle.rotors: rotors make torques, and an ideal attitude has no rotational dynamics for them to act on",
        );
    }
    let axis = schema::rotors::thrust_axis(rotors);
    let declared = glam::DVec3::from_array(spec.vehicle.thrust_axis_body);
    if (axis - declared).length() > 1e-9 {
        c.fail(
            "vehicle.thrust_axis_body",
            format!(
                "must be the airframe's thrust direction {axis} with vehicle.rotors, got {declared}"
            ),
        );
    }
    let [min, max] = schema::rotors::total_thrust_range(rotors);
    // The thrusts of n rotors at their limits add up with rounding: a relative 1e-12 is enough.
    let tolerance = 1e-12 * max;
    if spec.vehicle.thrust_min < min - tolerance || spec.vehicle.thrust_max > max + tolerance {
        // The path of the end that is out of the rotors' range (thrust_min when both are).
        let field = if spec.vehicle.thrust_min < min - tolerance { "min" } else { "max" };
        c.fail(
            format!("vehicle.thrust_{field}"),
            format!(
                "thrust_min..thrust_max = {}..{} N must lie within what the rotors give, {min}..{max} N",
                spec.vehicle.thrust_min, spec.vehicle.thrust_max
            ),
        );
    }
}

/// What the power section's rules need of the other sections.
fn power_context(
    spec: &ScenarioSpec,
    rotors: &Result<Option<Rotors>, ()>,
) -> schema::power::PowerContext {
    schema::power::PowerContext {
        airframe_rotors: match rotors {
            Ok(Some(rotors)) => Some(rotors.plant.airframe.rotor_count()),
            _ => None,
        },
        tethered: spec.tether != TetherSpec::None,
        lumped: match &spec.tether {
            TetherSpec::LumpedMass(t) => Some((t.linear_density, t.drum.max_length)),
            _ => None,
        },
        air_density: spec.environment.air_density,
    }
}

/// What the base's validation needs: gravity, and with a tether the winch's offset on the base
/// and the ground it must stay above (the lumped tether's, `z = 0`; the vehicle's plane for
/// the massless tether; none without a ground).
fn base_context(spec: &ScenarioSpec) -> BaseContext {
    let ground = match &spec.environment.ground {
        GroundSpec::Plane(PlaneSpec { height }) => Some(*height),
        GroundSpec::None => None,
    };
    let winch = match &spec.tether {
        TetherSpec::None => None,
        TetherSpec::Viscoelastic(t) => ground.map(|height| {
            (glam::DVec3::from_array(t.anchor), height, "the ground (environment.ground)")
        }),
        TetherSpec::LumpedMass(t) => {
            Some((glam::DVec3::from_array(t.anchor), 0.0, "the lumped tether's ground"))
        }
    };
    BaseContext { gravity: spec.environment.gravity, winch }
}

/// A reference carried by a moving base: the paper's law takes no acceleration feedforward, and
/// the reference shaper shapes waypoint steps in the inertial frame only.
fn moving_reference_rules(c: &mut Checker, spec: &ScenarioSpec) {
    let ReferenceFrameSpec::Base(frame) = &spec.reference.frame else { return };
    if frame.feedforward == FeedforwardSpec::VelocityAndAcceleration
        && matches!(spec.position_control, PositionControlSpec::Paper(_))
    {
        c.fail(
            "reference.frame.feedforward",
            "velocity_and_acceleration needs a law with an acceleration term (force_vector or a program's): the paper's law has none, so choose velocity",
        );
    }
    if let PositionControlSpec::ForceVector(law) = &spec.position_control
        && matches!(law.reference_shaping, ReferenceShapingSpec::Limited(_))
        && spec.base != BaseSpec::Fixed
    {
        c.fail(
            "position_control.reference_shaping",
            "must be none with a reference carried by a moving base (reference.frame base): the shaper moves an inertial reference point towards fixed waypoints",
        );
    }
}

/// The parts left to a program must fit together.
fn program_rules(c: &mut Checker, spec: &ScenarioSpec) {
    if spec.attitude_control == AttitudeControlSpec::External
        && spec.position_control != PositionControlSpec::External
    {
        c.fail(
            "attitude_control",
            "external needs position_control external too: the program that commands the body torque also computes the thrust (a built-in position law hands its rotor normal to a built-in attitude loop)",
        );
    }
}

/// The controllers' per-step states (integrators, rate limits, a dynamic winch's speed, a
/// load cell's delay line and noise) advance once per control step; evaluated at every
/// integrator stage they would have no defined meaning, so `continuous` timing refuses them,
/// and a program (whose state the simulation cannot see).
fn refuse_discrete_states_in_continuous_timing(c: &mut Checker, spec: &ScenarioSpec) {
    if spec.simulation.control_timing != ControlTimingSpec::Continuous {
        return;
    }
    let mut discrete = Vec::new();
    match &spec.position_control {
        PositionControlSpec::ForceVector(law) => {
            if matches!(law.integral, IntegralSpec::Conditional(_)) {
                discrete.push("position_control.integral (an integrator)");
            }
            if matches!(law.reference_shaping, ReferenceShapingSpec::Limited(_)) {
                discrete.push("position_control.reference_shaping (the shaped reference's state)");
            }
        }
        PositionControlSpec::External => discrete.push("position_control (a program)"),
        PositionControlSpec::Paper(_) => {}
    }
    if spec.attitude_control == AttitudeControlSpec::External {
        discrete.push("attitude_control (a program)");
    }
    if spec.vehicle.rotors != RotorsSpec::None {
        discrete.push("vehicle.rotors (the motors' speeds and the allocation)");
    }
    if spec.power != PowerSpec::None {
        discrete.push("power (the battery's energy and the power limit)");
    }
    match &spec.tether {
        TetherSpec::LumpedMass(_) => {
            discrete.push("tether (a lumped-mass tether advances once per step)")
        }
        TetherSpec::Viscoelastic(ViscoelasticTetherSpec {
            winch,
            tension_control,
            tension_sensor,
            ..
        }) => {
            if matches!(winch, WinchSpec::Dynamic(_)) {
                discrete.push("tether.winch (a dynamic winch's speed)");
            }
            match tension_control {
                TensionControlSpec::Feedforward(_) => {
                    discrete.push(
                        "tether.tension_control (the feedforward law's integrator and rate limit)",
                    );
                }
                TensionControlSpec::External => discrete.push("tether.tension_control (a program)"),
                TensionControlSpec::Proportional(_) => {}
            }
            if matches!(tension_sensor, TensionSensorSpec::LoadCell(_)) {
                discrete.push("tether.tension_sensor (a load cell's delay line and noise)");
            }
        }
        TetherSpec::None => {}
    }
    if !discrete.is_empty() {
        c.fail(
            "simulation.control_timing",
            format!(
                "must be zero_order_hold with {}: these states advance once per control step, which has no meaning at the integrator's stages",
                discrete.join(", ")
            ),
        );
    }
}
