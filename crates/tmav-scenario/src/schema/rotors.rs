//! `vehicle.rotors`: none (the vehicle is a thrust along its thrust axis, the paper's model), or
//! an airframe rotor by rotor (D15-D18): its layout, the rotors' coefficients, speed range, motor
//! lag and drag, the speeds at t = 0, and rotor failures with their detection.

use glam::DVec3;
use serde::{Deserialize, Serialize};
use tmav_control::{ControlAllocator, MAX_ROTORS, RotorAllocation, RotorThrustLimits};
use tmav_multirotor::{
    Airframe, AirframeError, MotorLag, Rotor, RotorCondition, RotorDrag, RotorProperties, Spin,
};
use tmav_sim::{RotorFailure, RotorPlant};

use crate::checker::Checker;

/// The largest thrust (N) and torque (N m) a rotor may make at `speed_max`. Far above any
/// rotor; it keeps the effectiveness matrix's rank test (`det(B B^T)`, eighth powers of
/// thrust times arm) within f64, which a `thrust_coefficient` of 1e300 overflowed into a
/// misleading "the rotors cannot control the vehicle".
pub const MAX_ROTOR_THRUST: f64 = 1e6;
use crate::tagged::tagged_enum;

/// The vehicle's rotors.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
// A spec is parsed once per file; boxing the variant would only add noise to the schema.
#[allow(clippy::large_enum_variant)]
pub enum RotorsSpec {
    /// No rotors: a total thrust along the thrust axis within `vehicle.thrust_min..thrust_max`.
    None,
    /// Rotors, each with its motor, allocated by the built-in attitude loop.
    Airframe(AirframeSpec),
}

/// An airframe.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AirframeSpec {
    /// Where the rotors are and which way they spin.
    pub layout: LayoutSpec,
    /// Every rotor's coefficients, speed range, motor and drag.
    pub rotor: RotorSpec,
    /// The rotors' speeds at t = 0.
    pub initial_speed: InitialSpeedSpec,
    /// Rotor failures (an empty list for none).
    pub failures: Vec<FailureSpec>,
}

/// The rotors' places (D16), or a list.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum LayoutSpec {
    /// Eight rotors on a ring at `22.5 + 45 k` degrees, spins alternating, rotor 1 (front-left)
    /// counter-clockwise.
    OctoX(ArmSpec),
    /// As octo_x with rotor 1 on the nose.
    OctoPlus(ArmSpec),
    /// Four arms at `45 + 90 j` degrees with an upper and a lower rotor each, spinning opposite.
    CoaxialX8(CoaxialSpec),
    /// Rotor by rotor.
    List(RotorListSpec),
}

/// A ring of arms.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArmSpec {
    /// Centre of mass to each hub, m (positive).
    pub arm_length: f64,
}

/// A coaxial X8.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CoaxialSpec {
    /// Centre of mass to each arm's hubs, m.
    pub arm_length: f64,
    /// Height between an arm's upper and lower rotor, m (>= 0).
    pub separation: f64,
    /// The lower rotor's thrust coefficient as a fraction of the upper one's, in (0, 1] (D16: 1).
    pub lower_efficiency: f64,
}

/// Rotors listed one by one.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotorListSpec {
    /// The rotors, numbered from 1 in this order.
    pub rotors: Vec<RotorPlacementSpec>,
}

/// One rotor's place.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotorPlacementSpec {
    /// Hub position, body axes (FLU), m.
    pub position: [f64; 3],
    /// Thrust direction, body axes, a unit vector.
    pub thrust_axis: [f64; 3],
    /// Spin seen from above (D15).
    pub spin: SpinSpec,
}

/// Spin direction.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SpinSpec {
    /// Counter-clockwise (`s = +1`): its drag torque yaws the body clockwise.
    CounterClockwise,
    /// Clockwise (`s = -1`).
    Clockwise,
}

/// A rotor's properties (D15, D17).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotorSpec {
    /// `kT` in `T = kT w^2`, N/(rad/s)^2.
    pub thrust_coefficient: f64,
    /// `kQ` in `Q = kQ w^2`, N m/(rad/s)^2.
    pub torque_coefficient: f64,
    /// Idle speed, rad/s (>= 0).
    pub speed_min: f64,
    /// Top speed, rad/s.
    pub speed_max: f64,
    /// Motor lag while speeding up, s (>= 0; 0: none).
    pub time_constant_up: f64,
    /// Motor lag while slowing down, s (>= 0; 0: none).
    pub time_constant_down: f64,
    /// The rotor's in-plane drag.
    pub drag: RotorDragSpec,
}

/// Rotor drag.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum RotorDragSpec {
    /// None (the paper's model).
    None,
    /// `F = -c w v_perp` at the hub (Martin and Salaün 2010).
    Linear(LinearRotorDragSpec),
}

/// Linear rotor drag.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinearRotorDragSpec {
    /// `c`, N per (m/s) per (rad/s) (>= 0).
    pub coefficient: f64,
}

/// The rotors' speeds at t = 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InitialSpeedSpec {
    /// At idle, `speed_min` (a vehicle on the ground).
    Idle,
    /// Each rotor at the speed of `m g / n` (a vehicle starting in hover).
    Hover,
}

/// A rotor failure.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FailureSpec {
    /// When it strikes, s (it acts from the first step that starts at or after it).
    pub time: f64,
    /// Which rotor, numbered from 1.
    pub rotor: usize,
    /// What happens to it.
    pub fault: FaultSpec,
    /// When the controllers learn of it.
    pub detection: DetectionSpec,
}

/// A rotor's fault.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum FaultSpec {
    /// Thrust and drag torque scaled by `factor` in [0, 1] (0: off).
    Effectiveness(EffectivenessSpec),
    /// The motor keeps the speed it had.
    Stuck,
}

/// A loss of effectiveness.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EffectivenessSpec {
    /// `eta` in [0, 1].
    pub factor: f64,
}

/// When the controllers learn of a failure.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum DetectionSpec {
    /// After a delay (they then reallocate without the rotor).
    After(DelaySpec),
    /// Never (an unaware controller).
    Never,
}

/// A detection delay.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DelaySpec {
    /// s (>= 0).
    pub delay: f64,
}

tagged_enum!(RotorsSpec { "none" => None, "airframe" => Airframe(AirframeSpec) });
tagged_enum!(LayoutSpec {
    "octo_x" => OctoX(ArmSpec),
    "octo_plus" => OctoPlus(ArmSpec),
    "coaxial_x8" => CoaxialX8(CoaxialSpec),
    "list" => List(RotorListSpec),
});
tagged_enum!(RotorDragSpec { "none" => None, "linear" => Linear(LinearRotorDragSpec) });
tagged_enum!(FaultSpec { "effectiveness" => Effectiveness(EffectivenessSpec), "stuck" => Stuck });
tagged_enum!(DetectionSpec { "after" => After(DelaySpec), "never" => Never });

const PATH: &str = "vehicle.rotors";

/// What the rotors' validation needs of the rest of the scenario.
pub(crate) struct RotorContext {
    /// The run's duration, s (failures must fall within it).
    pub(crate) duration: f64,
    /// `m g`, N (the hover speed's thrust).
    pub(crate) weight: f64,
}

/// The validated rotors: the plant's and the allocation's.
pub(crate) struct Rotors {
    pub(crate) plant: RotorPlant,
    pub(crate) allocation: RotorAllocation,
}

/// Validates `vehicle.rotors`; `Ok(None)` without rotors, `Err(())` when a rule was broken.
pub(crate) fn validate(
    c: &mut Checker,
    spec: &RotorsSpec,
    context: &RotorContext,
) -> Result<Option<Rotors>, ()> {
    let RotorsSpec::Airframe(airframe) = spec else {
        return Ok(None);
    };
    let properties = properties(c, &airframe.rotor);
    let built = properties.and_then(|p| layout(c, &airframe.layout, &p));
    let failures = failures(
        c,
        &airframe.failures,
        built.as_ref().map(Airframe::rotor_count),
        context.duration,
    );
    let (airframe_model, failures) = match (built, failures) {
        (Some(a), Some(f)) => (a, f),
        _ => return Err(()),
    };
    let count = airframe_model.rotor_count();
    if count > MAX_ROTORS {
        c.fail(
            format!("{PATH}.layout"),
            format!("must have at most {MAX_ROTORS} rotors, got {count}"),
        );
        return Err(());
    }
    let initial_speeds = airframe_model
        .rotors()
        .iter()
        .map(|rotor| match airframe.initial_speed {
            InitialSpeedSpec::Idle => rotor.properties.speed_min,
            InitialSpeedSpec::Hover => {
                rotor.properties.speed_for_thrust(context.weight / count as f64)
            }
        })
        .collect();
    let limits: Vec<RotorThrustLimits> = airframe_model
        .rotors()
        .iter()
        .map(|rotor| {
            let [min, max] = rotor.properties.thrust_range();
            RotorThrustLimits { min, max }
        })
        .collect();
    let allocator = c
        .from(
            &format!("{PATH}.layout"),
            ControlAllocator::new(airframe_model.effectiveness(), &limits),
        )
        .ok_or(())?;
    let allocation = RotorAllocation {
        allocator,
        thrust_coefficients: airframe_model
            .rotors()
            .iter()
            .map(|r| r.properties.thrust_coefficient)
            .collect(),
    };
    Ok(Some(Rotors {
        plant: RotorPlant { airframe: airframe_model, initial_speeds, failures },
        allocation,
    }))
}

/// A motor time constant: not negative, at most tmav-multirotor's bound.
fn motor_time_constant(c: &mut Checker, path: &str, value: f64) -> bool {
    let bound = tmav_multirotor::MAX_MOTOR_TIME_CONSTANT;
    if !c.non_negative(path, value) {
        return false;
    }
    if value > bound {
        c.fail(
            path,
            format!("must be at most {bound:e} s (tmav_multirotor::MAX_MOTOR_TIME_CONSTANT), got {value:e} s"),
        );
        return false;
    }
    true
}

fn properties(c: &mut Checker, spec: &RotorSpec) -> Option<RotorProperties> {
    let path = format!("{PATH}.rotor");
    let valid = c.positive(&format!("{path}.thrust_coefficient"), spec.thrust_coefficient)
        & c.positive(&format!("{path}.torque_coefficient"), spec.torque_coefficient)
        & c.non_negative(&format!("{path}.speed_min"), spec.speed_min)
        & c.positive(&format!("{path}.speed_max"), spec.speed_max)
        & motor_time_constant(c, &format!("{path}.time_constant_up"), spec.time_constant_up)
        & motor_time_constant(c, &format!("{path}.time_constant_down"), spec.time_constant_down);
    if spec.speed_min >= spec.speed_max {
        c.fail(
            format!("{path}.speed_min"),
            format!(
                "must be below speed_max, got speed_min = {} rad/s >= speed_max = {} rad/s",
                spec.speed_min, spec.speed_max
            ),
        );
        return None;
    }
    let thrust = spec.thrust_coefficient * spec.speed_max * spec.speed_max;
    let torque = spec.torque_coefficient * spec.speed_max * spec.speed_max;
    if valid && !(thrust <= MAX_ROTOR_THRUST && torque <= MAX_ROTOR_THRUST) {
        c.fail(
            format!("{path}.speed_max"),
            format!(
                "the rotor's thrust and torque at speed_max (thrust_coefficient and torque_coefficient times speed_max^2, {thrust:e} N and {torque:e} N m) must be at most {MAX_ROTOR_THRUST:e} (tmav_scenario::MAX_ROTOR_THRUST)"
            ),
        );
        return None;
    }
    let drag = match &spec.drag {
        RotorDragSpec::None => RotorDrag::None,
        RotorDragSpec::Linear(LinearRotorDragSpec { coefficient }) => {
            if !c.non_negative(&format!("{path}.drag.coefficient"), *coefficient) {
                return None;
            }
            RotorDrag::Linear { coefficient: *coefficient }
        }
    };
    valid.then_some(RotorProperties {
        thrust_coefficient: spec.thrust_coefficient,
        torque_coefficient: spec.torque_coefficient,
        speed_min: spec.speed_min,
        speed_max: spec.speed_max,
        motor: MotorLag {
            time_constant_up: spec.time_constant_up,
            time_constant_down: spec.time_constant_down,
        },
        drag,
    })
}

fn layout(c: &mut Checker, spec: &LayoutSpec, properties: &RotorProperties) -> Option<Airframe> {
    let path = format!("{PATH}.layout");
    if !arm_within_bound(c, &path, spec) {
        return None;
    }
    let built = match spec {
        LayoutSpec::OctoX(ArmSpec { arm_length }) => Airframe::octo_x(*arm_length, properties),
        LayoutSpec::OctoPlus(ArmSpec { arm_length }) => {
            Airframe::octo_plus(*arm_length, properties)
        }
        LayoutSpec::CoaxialX8(CoaxialSpec { arm_length, separation, lower_efficiency }) => {
            Airframe::coaxial_x8(*arm_length, *separation, *lower_efficiency, properties)
        }
        LayoutSpec::List(RotorListSpec { rotors }) => {
            if rotors.len() > MAX_ROTORS {
                c.fail(
                    format!("{path}.rotors"),
                    format!("must list at most {MAX_ROTORS} rotors, got {}", rotors.len()),
                );
                return None;
            }
            let listed = rotors
                .iter()
                .enumerate()
                .map(|(i, r)| Rotor {
                    position_body: c.position(&format!("{path}.rotors[{i}].position"), r.position),
                    thrust_axis_body: c
                        .vector(&format!("{path}.rotors[{i}].thrust_axis"), r.thrust_axis),
                    spin: match r.spin {
                        SpinSpec::CounterClockwise => Spin::CounterClockwise,
                        SpinSpec::Clockwise => Spin::Clockwise,
                    },
                    properties: *properties,
                })
                .collect();
            Airframe::new(listed)
        }
    };
    built.map_err(|e| c.fail(airframe_error_path(&path, spec, &e), e.to_string())).ok()
}

/// The field an airframe's refusal is about: a listed rotor's, or the layout.
fn airframe_error_path(path: &str, spec: &LayoutSpec, error: &AirframeError) -> String {
    match (spec, error) {
        (LayoutSpec::List(_), AirframeError::ThrustAxis { index, .. }) => {
            format!("{path}.rotors[{index}].thrust_axis")
        }
        (LayoutSpec::List(_), AirframeError::Position { index, .. }) => {
            format!("{path}.rotors[{index}].position")
        }
        (LayoutSpec::List(_), AirframeError::NoRotors) => format!("{path}.rotors"),
        (_, AirframeError::ArmLength(_)) => format!("{path}.arm_length"),
        (_, AirframeError::RotorSeparation(_)) => format!("{path}.separation"),
        (_, AirframeError::LowerRotorEfficiency(_)) => format!("{path}.lower_efficiency"),
        _ => path.to_owned(),
    }
}

/// A layout's arm and separation within the divergence check's [`tmav_sim::MAX_POSITION`]
/// (an arm of 1e308 m overflowed the rank test); the airframe checks the rest of their rules.
fn arm_within_bound(c: &mut Checker, path: &str, spec: &LayoutSpec) -> bool {
    let lengths = match spec {
        LayoutSpec::OctoX(ArmSpec { arm_length })
        | LayoutSpec::OctoPlus(ArmSpec { arm_length }) => {
            vec![("arm_length", *arm_length)]
        }
        LayoutSpec::CoaxialX8(CoaxialSpec { arm_length, separation, .. }) => {
            vec![("arm_length", *arm_length), ("separation", *separation)]
        }
        LayoutSpec::List(_) => Vec::new(),
    };
    let bound = tmav_sim::MAX_POSITION;
    let mut within = true;
    for (field, length) in lengths {
        if length.abs() > bound {
            c.fail(
                format!("{path}.{field}"),
                format!(
                    "must be at most {bound:e} m (the divergence check's bound), got {length:e}"
                ),
            );
            within = false;
        }
    }
    within
}

fn failures(
    c: &mut Checker,
    specs: &[FailureSpec],
    count: Option<usize>,
    duration: f64,
) -> Option<Vec<RotorFailure>> {
    let errors_before = c.error_count();
    let mut failures = Vec::with_capacity(specs.len().min(MAX_ROTORS * 4));
    for (i, spec) in specs.iter().enumerate() {
        let path = format!("{PATH}.failures[{i}]");
        if !(spec.time.is_finite() && (0.0..=duration).contains(&spec.time)) {
            c.fail(
                format!("{path}.time"),
                format!("must lie within the run, [0, {duration}] s, got {}", spec.time),
            );
        }
        if let Some(count) = count
            && !(1..=count).contains(&spec.rotor)
        {
            c.fail(
                format!("{path}.rotor"),
                format!("must name a rotor of the airframe, 1..={count}, got {}", spec.rotor),
            );
        }
        let condition = match &spec.fault {
            FaultSpec::Stuck => Some(RotorCondition::Stuck),
            FaultSpec::Effectiveness(EffectivenessSpec { factor }) => {
                c.from(&format!("{path}.fault.factor"), RotorCondition::degraded(*factor))
            }
        };
        let detection_delay = match &spec.detection {
            DetectionSpec::Never => None,
            DetectionSpec::After(DelaySpec { delay }) => {
                let delay_path = format!("{path}.detection.delay");
                if c.non_negative(&delay_path, *delay) && *delay > duration {
                    c.fail(
                        delay_path,
                        format!(
                            "must lie within the run, [0, {duration}] s (a later detection is none: use detection never), got {delay:e} s"
                        ),
                    );
                }
                Some(*delay)
            }
        };
        if let Some(condition) = condition {
            failures.push(RotorFailure {
                time: spec.time,
                rotor: spec.rotor.saturating_sub(1),
                condition,
                detection_delay,
            });
        }
    }
    (c.error_count() == errors_before).then_some(failures)
}

/// The thrust the rotors give at their limits, `[sum min, sum max]`, N.
pub(crate) fn total_thrust_range(rotors: &Rotors) -> [f64; 2] {
    rotors.plant.thrust_range()
}

/// The direction of the airframe's total thrust in body axes.
pub(crate) fn thrust_axis(rotors: &Rotors) -> DVec3 {
    rotors.plant.airframe.thrust_axis_body()
}
