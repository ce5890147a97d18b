//! Validated scenarios: the spec converted to domain types, every rule checked once.

use glam::{DQuat, DVec3};
use tmav_attitude::{EulerOrder, EulerZyx};
use tmav_control::{
    AttitudeController, FeedforwardTensionConfig, FeedforwardTensionController, ForceVectorConfig,
    ForceVectorController, HangingTether, HeightLaw, IntegralAction, NormalInHeightLaw,
    PositionController, PositionControllerConfig, PositionGains, PositionLimits, RadialAssist,
    ReferenceLimits, ReferenceShaper, SecondOrderDesign, TensionController, TensionModel,
    ThrustInHorizontalLaw, WinchLimits, design_second_order,
};
use tmav_integrate::Method;
use tmav_multirotor::{GroundPlane, RigidBodyParams, RigidBodyState};
use tmav_tether::{TetherMaterial, ViscoelasticState, Winch};

use crate::air::AirSetup;
use crate::error::ScenarioError;
use crate::measurement::{NoiseSettings, TensionSensor};
use crate::spec::*;

/// Longest load-cell delay, in steps: the delay line holds one value per step.
pub const MAX_DELAY_STEPS: usize = 1_000_000;

/// Most steps a scenario may ask for (the duration over the step), so a typo in `dt`
/// is refused instead of running for hours.
pub const MAX_STEPS: f64 = 1e9;

/// How the attitude is produced.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AttitudeMode {
    /// The rotor normal follows the command at once.
    Ideal,
    /// Rotational dynamics under the inner loop.
    InnerLoop(AttitudeController),
}

/// When controllers are evaluated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControlTiming {
    /// Once per step, held (D14).
    ZeroOrderHold,
    /// At every integrator stage, toward the reference read at the step's start.
    Continuous,
}

/// A tether, its winch and tension controller.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TetherSetup {
    /// The material.
    pub material: TetherMaterial,
    /// The winch position, m.
    pub anchor: DVec3,
    /// Attachment point in body axes, m.
    pub attachment_offset_body: DVec3,
    /// The fixed length the coefficients are evaluated at, or `None` to follow the deployed
    /// length (D8).
    pub fixed_coefficient_length: Option<f64>,
    /// The winch.
    pub winch: Winch,
    /// The tension controller of eq. 25 (its gain and set point are also those of the
    /// feedforward law).
    pub tension_controller: TensionController,
    /// Which winch law runs.
    pub winch_law: WinchLaw,
    /// How the controllers measure the tension.
    pub tension_sensor: TensionSensor,
    /// Tether state at t = 0.
    pub initial: ViscoelasticState,
}

/// The winch law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WinchLaw {
    /// Eq. 25, [`TetherSetup::tension_controller`].
    Proportional,
    /// Feedforward of the anchor-distance rate plus tension feedback.
    Feedforward(FeedforwardTensionController),
}

/// The force-vector position law and the tether force it compensates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceVectorLaw {
    /// The law.
    pub controller: ForceVectorController,
    /// What it compensates.
    pub tether_force: TetherForceSource,
    /// The shaping of the waypoint steps (`None`: the steps themselves).
    pub reference_shaper: Option<ReferenceShaper>,
}

/// The tether force the force-vector law compensates, along the geometric tether direction.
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

/// A sinusoidal force per axis from a start time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Disturbance {
    /// Start, s.
    pub start_time: f64,
    /// Amplitude per axis, N.
    pub amplitude: DVec3,
    /// rad/s.
    pub angular_frequency: f64,
    /// rad.
    pub phase: f64,
}

impl Disturbance {
    /// The force at time `t`, N.
    #[must_use]
    #[inline]
    pub fn force(&self, t: f64) -> DVec3 {
        if t < self.start_time {
            return DVec3::ZERO;
        }
        self.amplitude * (self.angular_frequency * (t - self.start_time) + self.phase).sin()
    }
}

/// Piecewise-constant desired positions.
#[derive(Clone, Debug, PartialEq)]
pub struct Reference {
    times: Vec<f64>,
    positions: Vec<DVec3>,
}

impl Reference {
    /// The desired position at `t`: the last waypoint whose time is `<= t`.
    #[must_use]
    #[inline]
    pub fn position(&self, t: f64) -> DVec3 {
        let index = self.times.partition_point(|&time| time <= t);
        self.positions[index.saturating_sub(1)]
    }

    /// The switch times, s.
    #[must_use]
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// The waypoint positions, m.
    #[must_use]
    pub fn positions(&self) -> &[DVec3] {
        &self.positions
    }
}

/// A validated scenario, ready to run.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// The file's content as read.
    pub spec: ScenarioSpec,
    /// Integration step, s.
    pub dt: f64,
    /// Number of steps.
    pub n_steps: usize,
    /// Scheme.
    pub method: Method,
    /// Controller timing.
    pub control_timing: ControlTiming,
    /// Steps between recorded samples.
    pub sample_stride: usize,
    /// Euler order for display.
    pub euler_order: EulerOrder,
    /// m/s^2.
    pub gravity: f64,
    /// The ground, if any.
    pub ground: Option<GroundPlane>,
    /// Mass and inertia.
    pub body: RigidBodyParams,
    /// Whether the vehicle is held fixed.
    pub fixed: bool,
    /// Initial state of the body.
    pub initial_body: RigidBodyState,
    /// The rotation from the thrust axis to body Z (identity for D6's body-Z thrust).
    pub thrust_axis_to_z: DQuat,
    /// Outer loop: the paper's law (used unless `force_vector` is set).
    pub position_controller: PositionController,
    /// The tether-aware force-vector law, when chosen instead of the paper's.
    pub force_vector: Option<ForceVectorLaw>,
    /// Inner loop.
    pub attitude: AttitudeMode,
    /// Tether, if tethered (for a lumped-mass tether: its winch, controllers and sensor).
    pub tether: Option<TetherSetup>,
    /// The lumped-mass tether model, when the tether is of that kind.
    pub lumped: Option<crate::lumped_tether::LumpedSetup>,
    /// Desired positions.
    pub reference: Reference,
    /// External force, if any.
    pub disturbance: Option<Disturbance>,
    /// The wind and the vehicle's drag, if the air moves or the vehicle has drag.
    pub air: Option<AirSetup>,
}

/// Collects every rule broken, so a user fixes a file in one pass.
pub(crate) struct Checker {
    errors: Vec<ScenarioError>,
}

impl Checker {
    pub(crate) fn error_count(&self) -> usize {
        self.errors.len()
    }

    pub(crate) fn fail(&mut self, path: impl Into<String>, rule: impl Into<String>) {
        self.errors.push(ScenarioError::new(path, rule));
    }

    pub(crate) fn finite(&mut self, path: &str, value: f64) -> bool {
        if value.is_finite() {
            true
        } else {
            self.fail(path, format!("must be a finite number, got {value}"));
            false
        }
    }

    pub(crate) fn positive(&mut self, path: &str, value: f64) -> bool {
        if value.is_finite() && value > 0.0 {
            true
        } else {
            self.fail(path, format!("must be positive and finite, got {value}"));
            false
        }
    }

    pub(crate) fn non_negative(&mut self, path: &str, value: f64) -> bool {
        if value.is_finite() && value >= 0.0 {
            true
        } else {
            self.fail(path, format!("must be finite and not negative, got {value}"));
            false
        }
    }

    pub(crate) fn vector(&mut self, path: &str, value: [f64; 3]) -> DVec3 {
        for (i, v) in value.iter().enumerate() {
            self.finite(&format!("{path}[{i}]"), *v);
        }
        DVec3::from_array(value)
    }

    pub(crate) fn from<T, E: std::fmt::Display>(
        &mut self,
        path: &str,
        result: Result<T, E>,
    ) -> Option<T> {
        result.map_err(|e| self.fail(path, e.to_string())).ok()
    }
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
        let mut c = Checker { errors: Vec::new() };

        if spec.name.is_empty()
            || !spec.name.chars().all(|ch| ch.is_ascii_alphanumeric() || "-_.".contains(ch))
            || spec.name.starts_with('.')
        {
            c.fail(
                "name",
                format!(
                    "must be a non-empty folder name of letters, digits, '-', '_' and '.', not starting with '.', got {:?}",
                    spec.name
                ),
            );
        }

        let sim = &spec.simulation;
        let duration_ok = c.positive("simulation.duration", sim.duration);
        let dt_ok = c.positive("simulation.dt", sim.dt);
        let mut n_steps = 0;
        if duration_ok && dt_ok {
            let steps = sim.duration / sim.dt;
            if steps > MAX_STEPS {
                c.fail("simulation.dt", format!("gives {steps:.3e} steps over the duration, more than the limit {MAX_STEPS:e}"));
            } else if (steps - steps.round()).abs() > 1e-6 * steps.max(1.0) {
                c.fail(
                    "simulation.duration",
                    format!(
                        "must be a whole number of steps dt = {}, got {} / {} = {steps}",
                        sim.dt, sim.duration, sim.dt
                    ),
                );
            } else {
                n_steps = steps.round() as usize;
            }
        }
        let mut sample_stride = 1;
        if c.positive("output.sample_interval", spec.output.sample_interval) && dt_ok {
            let ratio = spec.output.sample_interval / sim.dt;
            if ratio < 1.0 - 1e-9 || (ratio - ratio.round()).abs() > 1e-6 * ratio {
                c.fail(
                    "output.sample_interval",
                    format!(
                        "must be a whole multiple of simulation.dt = {}, got {}",
                        sim.dt, spec.output.sample_interval
                    ),
                );
            } else {
                sample_stride = ratio.round() as usize;
            }
        }

        let env = &spec.environment;
        c.positive("environment.gravity", env.gravity);
        let ground = match env.ground {
            GroundSpec::None => None,
            GroundSpec::Plane(PlaneSpec { height }) => {
                c.finite("environment.ground.height", height);
                Some(GroundPlane { height })
            }
        };

        let v = &spec.vehicle;
        let mut mass_and_inertia_ok = c.positive("vehicle.mass", v.mass);
        for (i, value) in v.inertia.iter().enumerate() {
            mass_and_inertia_ok &= c.positive(&format!("vehicle.inertia[{i}]"), *value);
        }
        // Only the model's own remaining rule (the triangle inequality) is left to report here;
        // a bad mass is already reported under its own path.
        let body = if mass_and_inertia_ok {
            c.from("vehicle.inertia", RigidBodyParams::new(v.mass, DVec3::from_array(v.inertia)))
        } else {
            None
        };
        let thrust_axis = c.vector("vehicle.thrust_axis_body", v.thrust_axis_body);
        let body =
            body.and_then(|b| c.from("vehicle.thrust_axis_body", b.with_thrust_axis(thrust_axis)));
        // The rotation that takes the thrust axis to body Z: desired attitudes are composed with
        // it so that the thrust, not body Z, points along the commanded normal.
        let thrust_axis_to_z =
            DQuat::from_rotation_arc(thrust_axis.normalize_or(DVec3::Z), DVec3::Z);
        let position = c.vector("vehicle.initial_position", v.initial_position);
        let velocity = c.vector("vehicle.initial_velocity", v.initial_velocity);
        let rate_body = c.vector("vehicle.initial_rate_body", v.initial_rate_body);
        for (path, value) in [
            ("vehicle.initial_roll_deg", v.initial_roll_deg),
            ("vehicle.initial_pitch_deg", v.initial_pitch_deg),
            ("vehicle.initial_yaw_deg", v.initial_yaw_deg),
        ] {
            c.finite(path, value);
        }
        let attitude = EulerZyx {
            roll: v.initial_roll_deg.to_radians(),
            pitch: v.initial_pitch_deg.to_radians(),
            yaw: v.initial_yaw_deg.to_radians(),
        }
        .to_quat();
        if let Some(plane) = ground
            && position.z < plane.height
        {
            c.fail(
                "vehicle.initial_position[2]",
                format!("must not be below the ground at {} m, got {} m", plane.height, position.z),
            );
        }
        let initial_body = RigidBodyState { position, velocity, attitude, rate_body };

        let pc = &spec.position_control;
        let gains = match &pc.gains {
            GainsSpec::Explicit(ExplicitGainsSpec { k1, k2, k3, k4 }) => {
                for (path, value) in [("k1", k1), ("k2", k2), ("k3", k3), ("k4", k4)] {
                    c.positive(&format!("position_control.gains.{path}"), *value);
                }
                Some(PositionGains { k1: *k1, k2: *k2, k3: *k3, k4: *k4 })
            }
            GainsSpec::Designed(DesignedGainsSpec { height, horizontal }) => {
                let h = design(&mut c, "position_control.gains.height", height);
                let x = design(&mut c, "position_control.gains.horizontal", horizontal);
                h.zip(x).map(|(h, x)| PositionGains::from_designs(&h, &x))
            }
        };
        c.positive("position_control.thrust_min", pc.thrust_min);
        c.positive("position_control.thrust_max", pc.thrust_max);
        if pc.thrust_min >= pc.thrust_max {
            c.fail("position_control.thrust_min", format!("must be below position_control.thrust_max, got thrust_min = {} N >= thrust_max = {} N", pc.thrust_min, pc.thrust_max));
        }
        if !(pc.tilt_max_deg > 0.0 && pc.tilt_max_deg < 90.0) {
            c.fail(
                "position_control.tilt_max_deg",
                format!("must lie strictly between 0 and 90 degrees, got {}", pc.tilt_max_deg),
            );
        }
        let position_controller = gains.and_then(|gains| {
            PositionController::new(PositionControllerConfig {
                mass: v.mass,
                gravity: env.gravity,
                gains,
                limits: PositionLimits {
                    thrust_min: pc.thrust_min,
                    thrust_max: pc.thrust_max,
                    tilt_max: pc.tilt_max_deg.to_radians(),
                },
                height_law: match pc.height_law {
                    HeightLawSpec::Free => HeightLaw::Free,
                    HeightLawSpec::Tethered => HeightLaw::Tethered,
                },
                normal_in_height_law: match pc.normal_in_height_law {
                    NormalInHeightLawSpec::Measured => NormalInHeightLaw::Measured,
                    NormalInHeightLawSpec::Unity => NormalInHeightLaw::Unity,
                },
                thrust_in_horizontal_law: match pc.thrust_in_horizontal_law {
                    ThrustInHorizontalLawSpec::Current => ThrustInHorizontalLaw::Current,
                    ThrustInHorizontalLawSpec::Hover => ThrustInHorizontalLaw::Hover,
                },
            })
            .ok()
        });
        let force_vector = force_vector_law(&mut c, &spec, gains);

        let attitude_mode = match &spec.attitude_control {
            AttitudeControlSpec::Ideal => Some(AttitudeMode::Ideal),
            AttitudeControlSpec::InnerLoop(InnerLoopSpec { natural_frequency, damping_ratio }) => {
                c.positive("attitude_control.natural_frequency", *natural_frequency);
                c.positive("attitude_control.damping_ratio", *damping_ratio);
                if dt_ok && natural_frequency.is_finite() && natural_frequency * sim.dt > 0.5 {
                    c.fail("attitude_control.natural_frequency", format!("must be well below the step rate: natural_frequency * dt = {} > 0.5 leaves the sampled loop unstable or badly distorted", natural_frequency * sim.dt));
                } else if dt_ok && *damping_ratio > 1.0 && damping_ratio.is_finite() {
                    // An overdamped loop's fast pole, wn (zeta + sqrt(zeta^2 - 1)), is faster
                    // than wn: the same limit applies to it.
                    let fast_pole = natural_frequency
                        * (damping_ratio + (damping_ratio * damping_ratio - 1.0).sqrt());
                    if fast_pole * sim.dt > 0.5 {
                        c.fail("attitude_control.damping_ratio", format!("makes the loop's fast pole natural_frequency * (damping_ratio + sqrt(damping_ratio^2 - 1)) = {fast_pole} rad/s, and {fast_pole} * dt = {} > 0.5 leaves the sampled loop unstable or badly distorted", fast_pole * sim.dt));
                    }
                }
                AttitudeController::new(
                    DVec3::from_array(v.inertia),
                    *natural_frequency,
                    *damping_ratio,
                )
                .ok()
                .map(AttitudeMode::InnerLoop)
            }
        };

        let mut lumped = None;
        let tether = match &spec.tether {
            TetherSpec::None => None,
            TetherSpec::LumpedMass(lumped_spec) => crate::lumped_tether::validate(
                &mut c,
                lumped_spec,
                dt_ok.then_some(sim.dt),
                env.gravity,
                env.air_density,
                &initial_body,
            )
            .map(|(setup, model)| {
                lumped = Some(model);
                setup
            }),
            TetherSpec::Viscoelastic(ViscoelasticTetherSpec {
                diameter,
                parallel_modulus,
                series_modulus,
                viscosity,
                initial_length,
                initial_inner_elongation,
                anchor,
                attachment_offset_body,
                coefficient_length,
                winch,
                tension_control,
            }) => {
                for (path, value) in [
                    ("diameter", diameter),
                    ("parallel_modulus", parallel_modulus),
                    ("series_modulus", series_modulus),
                    ("viscosity", viscosity),
                    ("initial_length", initial_length),
                ] {
                    c.positive(&format!("tether.{path}"), *value);
                }
                c.finite("tether.initial_inner_elongation", *initial_inner_elongation);
                let anchor = c.vector("tether.anchor", *anchor);
                let offset = c.vector("tether.attachment_offset_body", *attachment_offset_body);
                let material =
                    TetherMaterial::new(*diameter, *parallel_modulus, *series_modulus, *viscosity)
                        .ok();
                let winch = winch_from_spec(&mut c, winch);
                c.positive("tether.tension_control.gain", tension_control.gain);
                c.non_negative("tether.tension_control.setpoint", tension_control.setpoint);
                let controller =
                    TensionController::new(tension_control.gain, tension_control.setpoint).ok();
                let winch_law =
                    winch_law(&mut c, tension_control, winch.as_ref(), spec.environment.gravity);
                let tension_sensor = tension_sensor(
                    &mut c,
                    &tension_control.tension_sensor,
                    dt_ok.then_some(sim.dt),
                );
                match (material, winch, controller, winch_law, tension_sensor) {
                    (
                        Some(material),
                        Some(winch),
                        Some(tension_controller),
                        Some(winch_law),
                        Some(tension_sensor),
                    ) => Some(TetherSetup {
                        material,
                        anchor,
                        attachment_offset_body: offset,
                        fixed_coefficient_length: match coefficient_length {
                            CoefficientLengthSpec::Deployed => None,
                            CoefficientLengthSpec::Initial => Some(*initial_length),
                        },
                        winch,
                        tension_controller,
                        winch_law,
                        tension_sensor,
                        initial: ViscoelasticState {
                            inner_elongation: *initial_inner_elongation,
                            length: *initial_length,
                        },
                    }),
                    _ => None,
                }
            }
        };

        let waypoints = &spec.reference.waypoints;
        if waypoints.is_empty() {
            c.fail("reference.waypoints", "must hold at least one waypoint");
        }
        let mut times = Vec::with_capacity(waypoints.len());
        let mut positions = Vec::with_capacity(waypoints.len());
        for (i, w) in waypoints.iter().enumerate() {
            let path = format!("reference.waypoints[{i}]");
            c.finite(&format!("{path}.time"), w.time);
            if i == 0 && w.time != 0.0 {
                c.fail(
                    format!("{path}.time"),
                    format!("the first waypoint must start at time 0, got {}", w.time),
                );
            }
            if let Some(&previous) = times.last()
                && (w.time.is_nan() || w.time <= previous)
            {
                c.fail(
                    format!("{path}.time"),
                    format!(
                        "waypoint times must increase strictly, got {} after {previous}",
                        w.time
                    ),
                );
            }
            times.push(w.time);
            positions.push(c.vector(&format!("{path}.position"), w.position));
        }

        let disturbance = match &spec.disturbance {
            DisturbanceSpec::None => None,
            DisturbanceSpec::Sinusoidal(SinusoidalDisturbanceSpec {
                start_time,
                amplitude,
                angular_frequency,
                phase_deg,
            }) => {
                c.non_negative("disturbance.start_time", *start_time);
                let amplitude = c.vector("disturbance.amplitude", *amplitude);
                c.non_negative("disturbance.angular_frequency", *angular_frequency);
                c.finite("disturbance.phase_deg", *phase_deg);
                Some(Disturbance {
                    start_time: *start_time,
                    amplitude,
                    angular_frequency: *angular_frequency,
                    phase: phase_deg.to_radians(),
                })
            }
        };

        let air = crate::air::air_setup(&mut c, &spec, sim.dt);

        let euler_order = match spec.output.euler_order {
            EulerOrderSpec::Zyx => EulerOrder::Zyx,
            EulerOrderSpec::Zxy => EulerOrder::Zxy,
            EulerOrderSpec::Xyz => EulerOrder::Xyz,
            EulerOrderSpec::Yxz => EulerOrder::Yxz,
            EulerOrderSpec::Xzy => EulerOrder::Xzy,
            EulerOrderSpec::Yzx => EulerOrder::Yzx,
        };

        refuse_discrete_states_in_continuous_timing(&mut c, &spec);

        if !c.errors.is_empty() {
            return Err(c.errors);
        }
        // Every constructor above succeeded when no rule was broken; a None here would be a
        // rule missing from the checks, reported rather than unwrapped.
        let force_vector = match force_vector {
            None => None,
            Some(Some(law)) => Some(law),
            Some(None) => {
                return Err(vec![ScenarioError::new(
                    "position_control.law",
                    "internal: the force-vector law was refused by its model without a matching rule here",
                )]);
            }
        };
        let (Some(body), Some(position_controller), Some(attitude)) =
            (body, position_controller, attitude_mode)
        else {
            return Err(vec![ScenarioError::new(
                "",
                "internal: a parameter was refused by its model without a matching rule here",
            )]);
        };
        if !matches!(spec.tether, TetherSpec::None) && tether.is_none() {
            return Err(vec![ScenarioError::new(
                "tether",
                "internal: tether refused by its model without a matching rule here",
            )]);
        }
        let method = match sim.integrator {
            IntegratorSpec::Rk4 => Method::Rk4,
            IntegratorSpec::Euler => Method::Euler,
        };
        let control_timing = match sim.control_timing {
            ControlTimingSpec::ZeroOrderHold => ControlTiming::ZeroOrderHold,
            ControlTimingSpec::Continuous => ControlTiming::Continuous,
        };
        Ok(Scenario {
            dt: sim.dt,
            n_steps,
            method,
            control_timing,
            sample_stride,
            euler_order,
            gravity: env.gravity,
            ground,
            body,
            fixed: v.motion == MotionSpec::Fixed,
            initial_body,
            thrust_axis_to_z,
            position_controller,
            force_vector,
            attitude,
            tether,
            lumped,
            reference: Reference { times, positions },
            disturbance,
            air,
            spec,
        })
    }

    /// The scenario's name.
    #[must_use]
    pub fn name(&self) -> &str {
        &self.spec.name
    }

    /// Simulated duration, s.
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.n_steps as f64 * self.dt
    }
}

/// The force-vector law of `position_control.law`: `None` for the paper's law, `Some(None)`
/// when a rule was broken.
fn force_vector_law(
    c: &mut Checker,
    spec: &ScenarioSpec,
    gains: Option<PositionGains>,
) -> Option<Option<ForceVectorLaw>> {
    let pc = &spec.position_control;
    let PositionLawSpec::ForceVector(ForceVectorLawSpec {
        tether_force,
        integral,
        radial_speed_limit,
        reference_shaping,
    }) = &pc.law
    else {
        return None;
    };
    if pc.height_law == HeightLawSpec::Tethered {
        c.fail(
            "position_control.height_law",
            "must be \"free\" with law force_vector: eq. 26 adds the tension to the thrust, while the force-vector law compensates the tether force through law.tether_force",
        );
    }
    let tether_force = match tether_force {
        TetherForceSpec::None => TetherForceSource::None,
        TetherForceSpec::Measured => TetherForceSource::Measured,
        TetherForceSpec::Setpoint(SetpointForceSpec { engage_tension }) => {
            c.positive("position_control.law.tether_force.engage_tension", *engage_tension);
            TetherForceSource::Setpoint { engage_tension: *engage_tension, weight_per_length: 0.0 }
        }
        TetherForceSpec::HangingSetpoint(HangingSetpointForceSpec {
            engage_tension,
            weight_per_length,
        }) => {
            c.positive("position_control.law.tether_force.engage_tension", *engage_tension);
            c.positive("position_control.law.tether_force.weight_per_length", *weight_per_length);
            TetherForceSource::Setpoint {
                engage_tension: *engage_tension,
                weight_per_length: *weight_per_length,
            }
        }
    };
    if tether_force != TetherForceSource::None && spec.tether == TetherSpec::None {
        c.fail(
            "position_control.law.tether_force",
            "must be none without a tether: there is no tether force to compensate",
        );
    }
    let integral = match integral {
        IntegralSpec::None => IntegralAction::None,
        IntegralSpec::Conditional(ConditionalIntegralSpec {
            height_gain,
            horizontal_gain,
            max_acceleration,
        }) => {
            let path = "position_control.law.integral";
            c.non_negative(&format!("{path}.height_gain"), *height_gain);
            c.non_negative(&format!("{path}.horizontal_gain"), *horizontal_gain);
            c.positive(&format!("{path}.max_acceleration"), *max_acceleration);
            IntegralAction::Conditional {
                height_gain: *height_gain,
                horizontal_gain: *horizontal_gain,
                max_acceleration: *max_acceleration,
            }
        }
    };
    let radial_speed_limit = match radial_speed_limit {
        RadialSpeedLimitSpec::None => None,
        RadialSpeedLimitSpec::Limited(RadialSpeedSpec { max_speed }) => {
            c.positive("position_control.law.radial_speed_limit.max_speed", *max_speed);
            Some(*max_speed)
        }
    };
    if radial_speed_limit.is_some() && spec.tether == TetherSpec::None {
        c.fail(
            "position_control.law.radial_speed_limit",
            "must be none without a tether: there is no anchor to be radial to",
        );
    }
    let reference_shaper = match reference_shaping {
        ReferenceShapingSpec::None => Some(None),
        ReferenceShapingSpec::Limited(ReferenceLimitsSpec { max_speed, max_acceleration }) => {
            let path = "position_control.law.reference_shaping";
            let valid = c.positive(&format!("{path}.max_speed"), *max_speed)
                & c.positive(&format!("{path}.max_acceleration"), *max_acceleration);
            let limits =
                ReferenceLimits { max_speed: *max_speed, max_acceleration: *max_acceleration };
            valid.then(|| ReferenceShaper::new(limits).ok()).flatten().map(Some)
        }
    };
    let controller = gains.and_then(|gains| {
        ForceVectorController::new(ForceVectorConfig {
            mass: spec.vehicle.mass,
            gravity: spec.environment.gravity,
            gains,
            limits: PositionLimits {
                thrust_min: pc.thrust_min,
                thrust_max: pc.thrust_max,
                tilt_max: pc.tilt_max_deg.to_radians(),
            },
            radial_speed_limit,
            integral,
        })
        .ok()
    });
    Some(controller.zip(reference_shaper).map(|(controller, reference_shaper)| ForceVectorLaw {
        controller,
        tether_force,
        reference_shaper,
    }))
}

/// The winch of `tether.winch`.
pub(crate) fn winch_from_spec(c: &mut Checker, winch: &WinchSpec) -> Option<Winch> {
    match winch {
        WinchSpec::Ideal => Some(Winch::IDEAL),
        WinchSpec::SpeedLimited(SpeedLimitedWinchSpec { max_speed }) => {
            c.positive("tether.winch.max_speed", *max_speed);
            Winch::speed_limited(*max_speed).ok()
        }
        WinchSpec::Dynamic(DynamicWinchSpec { max_speed, max_acceleration, time_constant }) => {
            c.positive("tether.winch.max_speed", *max_speed);
            c.positive("tether.winch.max_acceleration", *max_acceleration);
            c.non_negative("tether.winch.time_constant", *time_constant);
            Winch::new(*max_speed, *max_acceleration, *time_constant).ok()
        }
    }
}

/// The winch law of `tether.tension_control`; the feedforward law is told the winch's limits.
pub(crate) fn winch_law(
    c: &mut Checker,
    spec: &TensionControlSpec,
    winch: Option<&Winch>,
    gravity: f64,
) -> Option<WinchLaw> {
    let WinchLawSpec::Feedforward(FeedforwardWinchLawSpec {
        integral_gain,
        slack_gain,
        slack_threshold,
        min_length,
        radial_assist,
        tension_model,
    }) = &spec.law
    else {
        return Some(WinchLaw::Proportional);
    };
    let path = "tether.tension_control.law";
    c.non_negative(&format!("{path}.integral_gain"), *integral_gain);
    c.non_negative(&format!("{path}.slack_gain"), *slack_gain);
    c.non_negative(&format!("{path}.slack_threshold"), *slack_threshold);
    c.non_negative(&format!("{path}.min_length"), *min_length);
    let radial_assist = match radial_assist {
        RadialAssistSpec::None => RadialAssist::None,
        RadialAssistSpec::Spring(SpringAssistSpec {
            stiffness,
            damping,
            tension_min,
            tension_max,
        }) => {
            let path = format!("{path}.radial_assist");
            c.non_negative(&format!("{path}.stiffness"), *stiffness);
            c.non_negative(&format!("{path}.damping"), *damping);
            if c.positive(&format!("{path}.tension_min"), *tension_min)
                && *tension_min > spec.setpoint
            {
                c.fail(
                    format!("{path}.tension_min"),
                    format!(
                        "must not exceed tether.tension_control.setpoint = {} N, got {tension_min} N",
                        spec.setpoint
                    ),
                );
            }
            if c.positive(&format!("{path}.tension_max"), *tension_max)
                && *tension_max < spec.setpoint
            {
                c.fail(
                    format!("{path}.tension_max"),
                    format!(
                        "must be at least tether.tension_control.setpoint = {} N, got {tension_max} N",
                        spec.setpoint
                    ),
                );
            }
            RadialAssist::Spring {
                stiffness: *stiffness,
                damping: *damping,
                tension_min: *tension_min,
                tension_max: *tension_max,
            }
        }
    };
    let tension_model = match tension_model {
        TensionModelSpec::Stiff => Some(TensionModel::Stiff),
        TensionModelSpec::Hanging(HangingTensionModelSpec {
            weight_per_length,
            axial_stiffness,
            length_gain,
            tension_bandwidth,
            impedance_fraction,
            filter_time_constant,
        }) => {
            let path = format!("{path}.tension_model");
            let valid = c.positive(&format!("{path}.weight_per_length"), *weight_per_length)
                & c.positive(&format!("{path}.axial_stiffness"), *axial_stiffness)
                & c.positive(&format!("{path}.length_gain"), *length_gain)
                & c.positive(&format!("{path}.tension_bandwidth"), *tension_bandwidth)
                & c.positive(&format!("{path}.impedance_fraction"), *impedance_fraction)
                & c.non_negative(&format!("{path}.filter_time_constant"), *filter_time_constant);
            let tether = HangingTether {
                weight_per_length: *weight_per_length,
                axial_stiffness: *axial_stiffness,
            };
            (valid && gravity > 0.0).then(|| TensionModel::Hanging {
                tether,
                length_gain: *length_gain,
                tension_bandwidth: *tension_bandwidth,
                max_feedback_gain: impedance_fraction / tether.wave_impedance(gravity),
                filter_time_constant: *filter_time_constant,
            })
        }
    };
    let (winch, tension_model) = (winch?, tension_model?);
    FeedforwardTensionController::new(FeedforwardTensionConfig {
        setpoint: spec.setpoint,
        proportional_gain: spec.gain,
        integral_gain: *integral_gain,
        slack_gain: *slack_gain,
        slack_threshold: *slack_threshold,
        min_length: *min_length,
        radial_assist,
        tension_model,
        limits: WinchLimits {
            max_speed: winch.max_speed(),
            max_acceleration: winch.max_acceleration(),
            time_constant: winch.time_constant(),
        },
    })
    .ok()
    .map(WinchLaw::Feedforward)
}

/// The tension sensor; `dt` is the step when it is valid (the delay must be whole steps).
pub(crate) fn tension_sensor(
    c: &mut Checker,
    spec: &TensionSensorSpec,
    dt: Option<f64>,
) -> Option<TensionSensor> {
    let TensionSensorSpec::LoadCell(LoadCellSpec { delay, noise }) = spec else {
        return Some(TensionSensor::IDEAL);
    };
    let path = "tether.tension_control.tension_sensor";
    let noise = match noise {
        NoiseSpec::None => None,
        NoiseSpec::Gaussian(GaussianNoiseSpec { standard_deviation, seed }) => {
            c.non_negative(&format!("{path}.noise.standard_deviation"), *standard_deviation);
            Some(NoiseSettings { standard_deviation: *standard_deviation, seed: *seed })
        }
    };
    if !c.non_negative(&format!("{path}.delay"), *delay) {
        return None;
    }
    let dt = dt?;
    let steps = delay / dt;
    if (steps - steps.round()).abs() > 1e-6 * steps.max(1.0) {
        c.fail(
            format!("{path}.delay"),
            format!("must be a whole number of steps dt = {dt} s, got {delay} s = {steps} steps"),
        );
        return None;
    }
    if steps.round() > MAX_DELAY_STEPS as f64 {
        c.fail(
            format!("{path}.delay"),
            format!("must be at most {MAX_DELAY_STEPS} steps, got {steps:.0}"),
        );
        return None;
    }
    Some(TensionSensor { delay_steps: steps.round() as usize, noise })
}

/// The controllers' per-step states (integrators, rate limits, a dynamic winch's speed, a
/// load cell's delay line and noise) advance once per control step; evaluated at every
/// integrator stage they would have no defined meaning, so `continuous` timing refuses them.
fn refuse_discrete_states_in_continuous_timing(c: &mut Checker, spec: &ScenarioSpec) {
    if spec.simulation.control_timing != ControlTimingSpec::Continuous {
        return;
    }
    let mut discrete = Vec::new();
    if let PositionLawSpec::ForceVector(ForceVectorLawSpec {
        integral: IntegralSpec::Conditional(_),
        ..
    }) = &spec.position_control.law
    {
        discrete.push("position_control.law.integral (an integrator)");
    }
    if let PositionLawSpec::ForceVector(ForceVectorLawSpec {
        reference_shaping: ReferenceShapingSpec::Limited(_),
        ..
    }) = &spec.position_control.law
    {
        discrete.push("position_control.law.reference_shaping (the shaped reference's state)");
    }
    if let TetherSpec::LumpedMass(_) = &spec.tether {
        discrete.push("tether (a lumped-mass tether advances once per step)");
    }
    if let TetherSpec::Viscoelastic(ViscoelasticTetherSpec { winch, tension_control, .. }) =
        &spec.tether
    {
        if matches!(winch, WinchSpec::Dynamic(_)) {
            discrete.push("tether.winch (a dynamic winch's speed)");
        }
        if matches!(tension_control.law, WinchLawSpec::Feedforward(_)) {
            discrete.push(
                "tether.tension_control.law (the feedforward law's integrator and rate limit)",
            );
        }
        if matches!(tension_control.tension_sensor, TensionSensorSpec::LoadCell(_)) {
            discrete
                .push("tether.tension_control.tension_sensor (a load cell's delay line and noise)");
        }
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

fn design(c: &mut Checker, path: &str, response: &ResponseSpec) -> Option<SecondOrderDesign> {
    if !(response.overshoot > 0.0 && response.overshoot < 1.0) {
        c.fail(
            format!("{path}.overshoot"),
            format!(
                "must lie strictly between 0 and 1 (a fraction: 0.02 is 2 %), got {}",
                response.overshoot
            ),
        );
        return None;
    }
    if !c.positive(&format!("{path}.peak_time"), response.peak_time) {
        return None;
    }
    design_second_order(response.overshoot, response.peak_time).ok()
}
