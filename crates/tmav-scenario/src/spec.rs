//! The scenario file schema: plain serde mirrors of the domain parameters.
//!
//! Every field is required (no serde defaults): a scenario file states every choice the
//! paper leaves open. Unknown fields are refused. Optional parts are tagged enums with a
//! `"kind"` field (`{"kind": "none"}`), never missing fields; a variant's fields are a struct
//! of their own, read by the crate's private `tagged` module so that errors inside keep their field path. Angles
//! carry a `_deg` suffix
//! and are the only non-SI values. These types are converted to validated domain types by
//! [`crate::Scenario::from_spec`]; nothing else reads them.

use serde::de::MapAccess;
use serde::{Deserialize, Deserializer, Serialize};

use crate::tagged::{self, Body, Tagged};

/// A whole scenario file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioSpec {
    /// Name of the run; also its output folder name (letters, digits, `-`, `_`, `.`).
    pub name: String,
    /// What the scenario shows, for people.
    pub description: String,
    /// Time span, step and integrator.
    pub simulation: SimulationSpec,
    /// Gravity and ground.
    pub environment: EnvironmentSpec,
    /// The rigid body and its initial state.
    pub vehicle: VehicleSpec,
    /// The outer (position) loop.
    pub position_control: PositionControlSpec,
    /// The inner (attitude) loop, or the ideal-attitude assumption.
    pub attitude_control: AttitudeControlSpec,
    /// The tether, winch and tension controller, or none (free flight).
    pub tether: TetherSpec,
    /// The desired position over time.
    pub reference: ReferenceSpec,
    /// An external force on the vehicle.
    pub disturbance: DisturbanceSpec,
    /// What is recorded.
    pub output: OutputSpec,
}

/// Time span and integration.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulationSpec {
    /// Simulated time, s.
    pub duration: f64,
    /// Integration step, s; the controllers are sampled at this step too.
    pub dt: f64,
    /// The scheme.
    pub integrator: IntegratorSpec,
    /// When the controllers are evaluated (D14).
    pub control_timing: ControlTimingSpec,
}

/// Integration scheme.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum IntegratorSpec {
    /// Classical fourth-order Runge-Kutta.
    Rk4,
    /// Explicit Euler.
    Euler,
}

/// When controller outputs are computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ControlTimingSpec {
    /// Once per step from the state at its start, held over the step (D14, a digital controller).
    ZeroOrderHold,
    /// At every integrator stage (a continuous-time controller), for comparison with analysis.
    /// The reference is still read at each step's start, so waypoint switches fall on step
    /// boundaries.
    Continuous,
}

/// Gravity and ground.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvironmentSpec {
    /// Gravitational acceleration, m/s^2, along -Z.
    pub gravity: f64,
    /// Air density, kg/m^3 (1.225 at sea level, 15 C), for drag.
    pub air_density: f64,
    /// The ground (D13).
    pub ground: GroundSpec,
    /// The air's motion (the paper's future work: real wind profiles).
    pub wind: WindSpec,
}

/// The wind.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum WindSpec {
    /// Still air.
    Calm,
    /// A sheared mean wind, gusts and turbulence, added up.
    Field(WindFieldSpec),
}

/// The parts of a wind field.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WindFieldSpec {
    /// The steady wind and its shear (a zero speed for none).
    pub mean: MeanWindSpec,
    /// Discrete 1-cosine gusts (an empty list for none).
    pub gusts: Vec<GustSpec>,
    /// Random turbulence.
    pub turbulence: TurbulenceSpec,
}

/// The steady horizontal wind.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeanWindSpec {
    /// Speed at the reference height, m/s.
    pub speed_at_reference: f64,
    /// The reference height, m (10 m is the meteorological standard).
    pub reference_height: f64,
    /// The direction the wind blows towards, degrees counter-clockwise from +X.
    pub direction_deg: f64,
    /// How the speed varies with height.
    pub profile: ShearProfileSpec,
}

/// The vertical wind shear.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum ShearProfileSpec {
    /// The same speed at every height.
    Uniform,
    /// `V(z) = V_ref (z/z_ref)^exponent`.
    PowerLaw(PowerLawSpec),
    /// `V(z) = V_ref ln(z/z0)/ln(z_ref/z0)`.
    Logarithmic(LogarithmicSpec),
}

/// A power-law profile.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PowerLawSpec {
    /// The shear exponent (1/7 over open terrain).
    pub exponent: f64,
}

/// A logarithmic profile.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LogarithmicSpec {
    /// The roughness length `z0`, m (0.03 m over open grass).
    pub roughness_length: f64,
}

/// A 1-cosine gust.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GustSpec {
    /// When it starts, s.
    pub start_time: f64,
    /// How long it lasts, s.
    pub duration: f64,
    /// The air velocity at its peak (mid-gust), m/s.
    pub peak_velocity: [f64; 3],
}

/// Turbulence.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum TurbulenceSpec {
    /// None.
    None,
    /// Dryden turbulence with given intensities and scale lengths.
    Dryden(DrydenSpec),
    /// Dryden turbulence with MIL-F-8785C's low-altitude intensities and scales.
    DrydenLowAltitude(DrydenLowAltitudeSpec),
}

/// Dryden turbulence, explicit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DrydenSpec {
    /// `[sigma_u, sigma_v, sigma_w]` (along, across, up), m/s.
    pub intensity: [f64; 3],
    /// `[L_u, L_v, L_w]`, m.
    pub length_scale: [f64; 3],
    /// Seed of the noise generator (the same seed gives the same bits).
    pub seed: u64,
}

/// Dryden turbulence from the MIL-F-8785C low-altitude model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DrydenLowAltitudeSpec {
    /// The height the intensities and scales are evaluated at, m.
    pub height: f64,
    /// The wind speed at 20 ft (6.1 m), m/s: light turbulence 7.7, moderate 15.4, severe 23.
    pub wind_speed_at_6m: f64,
    /// Seed of the noise generator.
    pub seed: u64,
}

impl Tagged for WindSpec {
    const KINDS: &'static [&'static str] = &["calm", "field"];

    fn from_body<'de, A: MapAccess<'de>>(kind: &str, body: Body<A>) -> Result<Self, A::Error> {
        match kind {
            "calm" => body.unit().map(|()| Self::Calm),
            _ => body.fields().map(Self::Field),
        }
    }
}

impl<'de> Deserialize<'de> for WindSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        tagged::deserialize(deserializer)
    }
}

impl Tagged for ShearProfileSpec {
    const KINDS: &'static [&'static str] = &["uniform", "power_law", "logarithmic"];

    fn from_body<'de, A: MapAccess<'de>>(kind: &str, body: Body<A>) -> Result<Self, A::Error> {
        match kind {
            "uniform" => body.unit().map(|()| Self::Uniform),
            "power_law" => body.fields().map(Self::PowerLaw),
            _ => body.fields().map(Self::Logarithmic),
        }
    }
}

impl<'de> Deserialize<'de> for ShearProfileSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        tagged::deserialize(deserializer)
    }
}

impl Tagged for TurbulenceSpec {
    const KINDS: &'static [&'static str] = &["none", "dryden", "dryden_low_altitude"];

    fn from_body<'de, A: MapAccess<'de>>(kind: &str, body: Body<A>) -> Result<Self, A::Error> {
        match kind {
            "none" => body.unit().map(|()| Self::None),
            "dryden" => body.fields().map(Self::Dryden),
            _ => body.fields().map(Self::DrydenLowAltitude),
        }
    }
}

impl<'de> Deserialize<'de> for TurbulenceSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        tagged::deserialize(deserializer)
    }
}

/// The ground.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum GroundSpec {
    /// No ground: the vehicle may go below z = 0.
    None,
    /// A horizontal plane the vehicle rests on and cannot sink through.
    Plane(PlaneSpec),
}

/// A ground plane.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlaneSpec {
    /// Height of the plane, m.
    pub height: f64,
}

impl Tagged for GroundSpec {
    const KINDS: &'static [&'static str] = &["none", "plane"];

    fn from_body<'de, A: MapAccess<'de>>(kind: &str, body: Body<A>) -> Result<Self, A::Error> {
        match kind {
            "none" => body.unit().map(|()| Self::None),
            _ => body.fields().map(Self::Plane),
        }
    }
}

impl<'de> Deserialize<'de> for GroundSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        tagged::deserialize(deserializer)
    }
}

/// The rigid body.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleSpec {
    /// Mass, kg.
    pub mass: f64,
    /// Principal inertia `[Ix, Iy, Iz]`, kg m^2 (D4).
    pub inertia: [f64; 3],
    /// Direction of the total thrust in body axes, a unit vector (D6: `[0, 0, 1]`, body Z).
    pub thrust_axis_body: [f64; 3],
    /// Drag coefficient times reference area, m^2, for `F = 1/2 rho CdA |v| v` with `v` the
    /// air velocity relative to the vehicle (0: the paper's drag-free vehicle).
    pub drag_area: f64,
    /// Whether the vehicle flies or is held fixed at its initial state.
    pub motion: MotionSpec,
    /// Initial position, m.
    pub initial_position: [f64; 3],
    /// Initial velocity, m/s.
    pub initial_velocity: [f64; 3],
    /// Initial roll, degrees (ZYX Euler).
    pub initial_roll_deg: f64,
    /// Initial pitch, degrees.
    pub initial_pitch_deg: f64,
    /// Initial yaw, degrees.
    pub initial_yaw_deg: f64,
    /// Initial body rate, rad/s.
    pub initial_rate_body: [f64; 3],
}

/// Whether the vehicle moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MotionSpec {
    /// Integrated under the forces.
    Free,
    /// Held at its initial state (a test stand): the tether and winch still run.
    Fixed,
}

/// The position loop.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PositionControlSpec {
    /// `k1..k4`, given or designed.
    pub gains: GainsSpec,
    /// `fmin`, N.
    pub thrust_min: f64,
    /// `fmax`, N.
    pub thrust_max: f64,
    /// `phi_max`, degrees, in (0, 90).
    pub tilt_max_deg: f64,
    /// Free (eq. 18) or tethered (eq. 26) height law.
    pub height_law: HeightLawSpec,
    /// D10: the `nz` the height law divides by.
    pub normal_in_height_law: NormalInHeightLawSpec,
    /// D10: the thrust the horizontal law divides by.
    pub thrust_in_horizontal_law: ThrustInHorizontalLawSpec,
    /// The paper's law (eqs. 17-26, configured by the three fields above) or the
    /// tether-aware force-vector law (which needs `height_law` free and does not use the
    /// two D10 fields).
    pub law: PositionLawSpec,
}

/// Which position law runs.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum PositionLawSpec {
    /// The paper's saturated PD law with the free (eq. 18) or tethered (eq. 26) height law.
    Paper,
    /// The desired force `m (a + g e_z) - F_t`, allocated with height priority within the
    /// thrust and tilt bounds (docs/control.md).
    ForceVector(ForceVectorLawSpec),
}

/// The force-vector position law.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ForceVectorLawSpec {
    /// Which tether force `F_t` is compensated.
    pub tether_force: TetherForceSpec,
    /// The optional integral term.
    pub integral: IntegralSpec,
    /// The largest speed towards or away from the anchor the law asks for.
    pub radial_speed_limit: RadialSpeedLimitSpec,
    /// How the waypoint steps reach the law.
    pub reference_shaping: ReferenceShapingSpec,
}

/// The force-vector law's reference shaping.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum ReferenceShapingSpec {
    /// The waypoints as steps (the paper's reference).
    None,
    /// A reference point moved towards each waypoint within a speed and an acceleration
    /// limit, its velocity fed forward.
    Limited(ReferenceLimitsSpec),
}

/// The limits of a shaped reference.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceLimitsSpec {
    /// m/s, positive.
    pub max_speed: f64,
    /// m/s^2, positive.
    pub max_acceleration: f64,
}

impl Tagged for ReferenceShapingSpec {
    const KINDS: &'static [&'static str] = &["none", "limited"];

    fn from_body<'de, A: MapAccess<'de>>(kind: &str, body: Body<A>) -> Result<Self, A::Error> {
        match kind {
            "none" => body.unit().map(|()| Self::None),
            _ => body.fields().map(Self::Limited),
        }
    }
}

impl<'de> Deserialize<'de> for ReferenceShapingSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        tagged::deserialize(deserializer)
    }
}

/// The force-vector law's radial speed limit.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum RadialSpeedLimitSpec {
    /// No limit: the plain PD law.
    None,
    /// The wanted velocity's radial part is clamped to `[-max_speed, max_speed]`.
    Limited(RadialSpeedSpec),
}

/// A radial speed limit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RadialSpeedSpec {
    /// m/s, positive.
    pub max_speed: f64,
}

impl Tagged for RadialSpeedLimitSpec {
    const KINDS: &'static [&'static str] = &["none", "limited"];

    fn from_body<'de, A: MapAccess<'de>>(kind: &str, body: Body<A>) -> Result<Self, A::Error> {
        match kind {
            "none" => body.unit().map(|()| Self::None),
            _ => body.fields().map(Self::Limited),
        }
    }
}

impl<'de> Deserialize<'de> for RadialSpeedLimitSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        tagged::deserialize(deserializer)
    }
}

impl Tagged for PositionLawSpec {
    const KINDS: &'static [&'static str] = &["paper", "force_vector"];

    fn from_body<'de, A: MapAccess<'de>>(kind: &str, body: Body<A>) -> Result<Self, A::Error> {
        match kind {
            "paper" => body.unit().map(|()| Self::Paper),
            _ => body.fields().map(Self::ForceVector),
        }
    }
}

impl<'de> Deserialize<'de> for PositionLawSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        tagged::deserialize(deserializer)
    }
}

/// The tether force the force-vector law compensates. Its direction is the geometric one
/// (from the attachment point towards the anchor), its magnitude from the tension sensor.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum TetherForceSpec {
    /// None (free flight, or to let the whole tether force act).
    None,
    /// The measured tension along the tether: the vehicle then feels no tether at all.
    Measured,
    /// The set point `T*` along the tether, faded in with the measured tension: the nominal
    /// pull is compensated, the deviations from it act.
    Setpoint(SetpointForceSpec),
    /// As `setpoint`, plus the weight of the tether hanging below the vehicle: a heavy tether
    /// whose winch end is held at `T*` pulls on the vehicle with `T* + w * rise`.
    HangingSetpoint(HangingSetpointForceSpec),
}

/// Compensation of the set-point pull of a heavy tether at the vehicle.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HangingSetpointForceSpec {
    /// Measured tension at which the full set point is compensated, N (positive).
    pub engage_tension: f64,
    /// The tether's weight per length as the law knows it, `mu g`, N/m (positive).
    pub weight_per_length: f64,
}

/// Compensation of the set-point pull.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SetpointForceSpec {
    /// Measured tension at which the full set point is compensated, N (positive).
    pub engage_tension: f64,
}

impl Tagged for TetherForceSpec {
    const KINDS: &'static [&'static str] = &["none", "measured", "setpoint", "hanging_setpoint"];

    fn from_body<'de, A: MapAccess<'de>>(kind: &str, body: Body<A>) -> Result<Self, A::Error> {
        match kind {
            "none" => body.unit().map(|()| Self::None),
            "measured" => body.unit().map(|()| Self::Measured),
            "setpoint" => body.fields().map(Self::Setpoint),
            _ => body.fields().map(Self::HangingSetpoint),
        }
    }
}

impl<'de> Deserialize<'de> for TetherForceSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        tagged::deserialize(deserializer)
    }
}

/// The integral term of the force-vector law.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum IntegralSpec {
    /// A pure PD law.
    None,
    /// `-k_i * integral(error)` with conditional integration (anti-windup).
    Conditional(ConditionalIntegralSpec),
}

/// An integral term with conditional integration.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConditionalIntegralSpec {
    /// `k_i` of the height channel, 1/s^3.
    pub height_gain: f64,
    /// `k_i` of the horizontal channels, 1/s^3.
    pub horizontal_gain: f64,
    /// Largest acceleration the integral contributes per axis, m/s^2.
    pub max_acceleration: f64,
}

impl Tagged for IntegralSpec {
    const KINDS: &'static [&'static str] = &["none", "conditional"];

    fn from_body<'de, A: MapAccess<'de>>(kind: &str, body: Body<A>) -> Result<Self, A::Error> {
        match kind {
            "none" => body.unit().map(|()| Self::None),
            _ => body.fields().map(Self::Conditional),
        }
    }
}

impl<'de> Deserialize<'de> for IntegralSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        tagged::deserialize(deserializer)
    }
}

/// Position gains.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum GainsSpec {
    /// The four gains as numbers.
    Explicit(ExplicitGainsSpec),
    /// Designed from second-order step responses (Section 4).
    Designed(DesignedGainsSpec),
}

/// The four position gains as numbers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExplicitGainsSpec {
    /// Height position gain, 1/s^2.
    pub k1: f64,
    /// Height velocity gain, 1/s.
    pub k2: f64,
    /// Horizontal position gain, 1/s^2.
    pub k3: f64,
    /// Horizontal velocity gain, 1/s.
    pub k4: f64,
}

/// Position gains designed from second-order step responses.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DesignedGainsSpec {
    /// Height channel: gives k1, k2.
    pub height: ResponseSpec,
    /// Horizontal channels: give k3, k4.
    pub horizontal: ResponseSpec,
}

impl Tagged for GainsSpec {
    const KINDS: &'static [&'static str] = &["explicit", "designed"];

    fn from_body<'de, A: MapAccess<'de>>(kind: &str, body: Body<A>) -> Result<Self, A::Error> {
        match kind {
            "explicit" => body.fields().map(Self::Explicit),
            _ => body.fields().map(Self::Designed),
        }
    }
}

impl<'de> Deserialize<'de> for GainsSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        tagged::deserialize(deserializer)
    }
}

/// A second-order step response.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ResponseSpec {
    /// Overshoot as a fraction (0.02 = 2 %).
    pub overshoot: f64,
    /// Peak time, s.
    pub peak_time: f64,
}

/// Height law.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HeightLawSpec {
    /// Eq. 18.
    Free,
    /// Eq. 26.
    Tethered,
}

/// D10, height channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NormalInHeightLawSpec {
    /// The current measured `nz`.
    Measured,
    /// `nz = 1`.
    Unity,
}

/// D10, horizontal channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ThrustInHorizontalLawSpec {
    /// The thrust just computed.
    Current,
    /// `m g`.
    Hover,
}

/// The attitude loop (D5).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum AttitudeControlSpec {
    /// The normal follows the command at once (the paper's analysis); no rotational dynamics.
    Ideal,
    /// Rotational dynamics with a quaternion PD loop.
    InnerLoop(InnerLoopSpec),
}

/// The quaternion PD attitude loop.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InnerLoopSpec {
    /// Natural frequency of each axis, rad/s.
    pub natural_frequency: f64,
    /// Damping ratio of each axis.
    pub damping_ratio: f64,
}

impl Tagged for AttitudeControlSpec {
    const KINDS: &'static [&'static str] = &["ideal", "inner_loop"];

    fn from_body<'de, A: MapAccess<'de>>(kind: &str, body: Body<A>) -> Result<Self, A::Error> {
        match kind {
            "ideal" => body.unit().map(|()| Self::Ideal),
            _ => body.fields().map(Self::InnerLoop),
        }
    }
}

impl<'de> Deserialize<'de> for AttitudeControlSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        tagged::deserialize(deserializer)
    }
}

/// The tether.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
// A spec is parsed once per file; boxing the variant would only add noise to the schema.
#[allow(clippy::large_enum_variant)]
pub enum TetherSpec {
    /// Free flight.
    None,
    /// The paper's massless viscoelastic tether.
    Viscoelastic(ViscoelasticTetherSpec),
    /// A lumped-mass tether: segments of the same viscoelastic element with mass, drag,
    /// ground contact and a winch that adds and removes nodes (docs/lumped-tether.md).
    LumpedMass(LumpedMassTetherSpec),
}

/// A lumped-mass tether, its winch and tension controller.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LumpedMassTetherSpec {
    /// Diameter `dC`, m.
    pub diameter: f64,
    /// `E1`, the modulus of the spring parallel to the damper, Pa.
    pub parallel_modulus: f64,
    /// `E2`, the modulus of the series spring, Pa.
    pub series_modulus: f64,
    /// `eta`, Pa s.
    pub viscosity: f64,
    /// Mass per unstretched length `mu`, kg/m.
    pub linear_density: f64,
    /// Number of segments at t = 0 (the winch adds and removes some as it reels).
    pub segments: usize,
    /// Deployed length at t = 0, m; with `segments` it sets the segment length.
    pub initial_length: f64,
    /// The winch (tether anchor) position, m, on or above the ground.
    pub anchor: [f64; 3],
    /// Attachment point in body axes from the centre of mass, m (D7: zero).
    pub attachment_offset_body: [f64; 3],
    /// Aerodynamic drag of the tether.
    pub drag: TetherDragSpec,
    /// Coulomb friction coefficient of the ground under the tether.
    pub ground_friction: f64,
    /// Strain at which the tether counts as broken (the run stops), e.g. 0.05.
    pub max_strain: f64,
    /// The drum's length limits.
    pub drum: DrumSpec,
    /// Time integration of the tether.
    pub integration: LumpedIntegrationSpec,
    /// The tether's shape at t = 0.
    pub initial_shape: InitialShapeSpec,
    /// Which tension the controllers measure: the load cell at the winch or at the vehicle.
    pub measured_tension: MeasuredTensionSpec,
    /// The winch.
    pub winch: WinchSpec,
    /// The tension controller (eq. 25 or the feedforward law).
    pub tension_control: TensionControlSpec,
}

/// Drag of a tether segment (normal on `d l`, tangential on `pi d l`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TetherDragSpec {
    /// Normal drag coefficient.
    pub normal_coefficient: f64,
    /// Tangential drag coefficient.
    pub tangential_coefficient: f64,
}

/// The winch drum's length limits: the winch stops there.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DrumSpec {
    /// Shortest deployed length, m.
    pub min_length: f64,
    /// Longest deployed length (the drum's capacity), m.
    pub max_length: f64,
}

/// Time integration of the lumped-mass tether.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LumpedIntegrationSpec {
    /// Spectral radius at infinite frequency of the generalised-alpha scheme, in [0, 1].
    pub spectral_radius: f64,
    /// Most Newton passes per step.
    pub max_iterations: usize,
    /// Largest force mismatch a converged pass may leave, N.
    pub tension_tolerance: f64,
}

/// The lumped-mass tether's shape at t = 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InitialShapeSpec {
    /// Nodes on the straight line from the anchor to the attachment point (piled at the
    /// anchor when the vehicle starts there), at rest.
    Straight,
    /// The static equilibrium hanging from the initial attachment point.
    Settled,
}

/// Which tether tension the controllers measure.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MeasuredTensionSpec {
    /// The load cell at the winch (the usual place).
    Winch,
    /// A load cell at the vehicle.
    Vehicle,
}

/// The paper's massless viscoelastic tether, its winch and tension controller.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ViscoelasticTetherSpec {
    /// Diameter `dC`, m.
    pub diameter: f64,
    /// `E1`, the modulus of the spring parallel to the damper, Pa.
    pub parallel_modulus: f64,
    /// `E2`, the modulus of the series spring, Pa.
    pub series_modulus: f64,
    /// `eta`, Pa s.
    pub viscosity: f64,
    /// Deployed length at t = 0, m.
    pub initial_length: f64,
    /// Inner elongation `x1` at t = 0, m.
    pub initial_inner_elongation: f64,
    /// The winch (tether anchor) position, m.
    pub anchor: [f64; 3],
    /// Attachment point in body axes from the centre of mass, m (D7: zero).
    pub attachment_offset_body: [f64; 3],
    /// Which length `ka, kb, da` are evaluated at (D8: the current deployed length).
    pub coefficient_length: CoefficientLengthSpec,
    /// The winch.
    pub winch: WinchSpec,
    /// The tension controller (eq. 25).
    pub tension_control: TensionControlSpec,
}

impl Tagged for TetherSpec {
    const KINDS: &'static [&'static str] = &["none", "viscoelastic", "lumped_mass"];

    fn from_body<'de, A: MapAccess<'de>>(kind: &str, body: Body<A>) -> Result<Self, A::Error> {
        match kind {
            "none" => body.unit().map(|()| Self::None),
            "viscoelastic" => body.fields().map(Self::Viscoelastic),
            _ => body.fields().map(Self::LumpedMass),
        }
    }
}

impl<'de> Deserialize<'de> for TetherSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        tagged::deserialize(deserializer)
    }
}

/// Which length the tether's coefficients follow (eq. 12).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CoefficientLengthSpec {
    /// The current deployed length: reeling out softens the tether (D8).
    Deployed,
    /// The initial length, fixed: a linear time-invariant tether, as in the paper's `G(s)` analysis.
    Initial,
}

/// The winch.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum WinchSpec {
    /// Follows the command at once (D9).
    Ideal,
    /// Reel speed saturates.
    SpeedLimited(SpeedLimitedWinchSpec),
    /// Speed and acceleration limits and a first-order lag; the reel speed is a state,
    /// updated once per step and held over it.
    Dynamic(DynamicWinchSpec),
}

/// A winch with speed and acceleration limits and a lag.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DynamicWinchSpec {
    /// Speed limit either way, m/s.
    pub max_speed: f64,
    /// Acceleration limit, m/s^2.
    pub max_acceleration: f64,
    /// Lag time constant from command to speed, s (zero for none).
    pub time_constant: f64,
}

/// A winch whose reel speed saturates.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpeedLimitedWinchSpec {
    /// Speed limit either way, m/s.
    pub max_speed: f64,
}

impl Tagged for WinchSpec {
    const KINDS: &'static [&'static str] = &["ideal", "speed_limited", "dynamic"];

    fn from_body<'de, A: MapAccess<'de>>(kind: &str, body: Body<A>) -> Result<Self, A::Error> {
        match kind {
            "ideal" => body.unit().map(|()| Self::Ideal),
            "speed_limited" => body.fields().map(Self::SpeedLimited),
            _ => body.fields().map(Self::Dynamic),
        }
    }
}

impl<'de> Deserialize<'de> for WinchSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        tagged::deserialize(deserializer)
    }
}

/// The tension controller.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TensionControlSpec {
    /// `kp`, m/(s N).
    pub gain: f64,
    /// `T*`, N (D9).
    pub setpoint: f64,
    /// The winch law: the paper's (eq. 25) or the feedforward law.
    pub law: WinchLawSpec,
    /// How the tension the controllers use is measured.
    pub tension_sensor: TensionSensorSpec,
}

/// The winch law.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum WinchLawSpec {
    /// `U* = kp (T* - T)` (eq. 25).
    Proportional,
    /// Reel out at `d_dot + kp (T - T_target) + ki integral - ks slack`, within the winch's
    /// limits (docs/control.md).
    Feedforward(FeedforwardWinchLawSpec),
}

/// The feedforward winch law (its `kp` and `T*` are `gain` and `setpoint`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FeedforwardWinchLawSpec {
    /// `ki`, m/(s^2 N); zero for a P law.
    pub integral_gain: f64,
    /// `ks`, the rate at which slack is reeled in, 1/s.
    pub slack_gain: f64,
    /// Below this measured tension the tether counts as slack, N.
    pub slack_threshold: f64,
    /// The shortest deployed length the law reels in to, m.
    pub min_length: f64,
    /// The tension target's dependence on the radial position.
    pub radial_assist: RadialAssistSpec,
    /// How the tension error becomes reel speed.
    pub tension_model: TensionModelSpec,
}

/// How the feedforward winch law turns a tension error into reel speed.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum TensionModelSpec {
    /// A light, stiff tether: tension feedback and slack take-up.
    Stiff,
    /// A heavy, sagging tether: reel towards the length at which the static catenary carries
    /// the target tension at the winch.
    Hanging(HangingTensionModelSpec),
}

/// The winch law's catenary model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HangingTensionModelSpec {
    /// `mu g`, N/m (positive).
    pub weight_per_length: f64,
    /// `EA` at rest, N (positive).
    pub axial_stiffness: f64,
    /// The rate at which the deployed length closes on the model's, 1/s (positive).
    pub length_gain: f64,
    /// The fastest the tension feedback may close the tension loop, 1/s (positive): its gain
    /// is `min(gain, tension_bandwidth * compliance, impedance_fraction / Z)`.
    pub tension_bandwidth: f64,
    /// The tension feedback's ceiling as a fraction of `1 / Z`, `Z = sqrt(EA mu)` the
    /// tether's axial wave impedance with `mu = weight_per_length / gravity` (positive).
    pub impedance_fraction: f64,
    /// Time constant of the low-pass filter on the measured tension before the feedback, s
    /// (>= 0; zero: none).
    pub filter_time_constant: f64,
}

impl Tagged for TensionModelSpec {
    const KINDS: &'static [&'static str] = &["stiff", "hanging"];

    fn from_body<'de, A: MapAccess<'de>>(kind: &str, body: Body<A>) -> Result<Self, A::Error> {
        match kind {
            "stiff" => body.unit().map(|()| Self::Stiff),
            _ => body.fields().map(Self::Hanging),
        }
    }
}

impl<'de> Deserialize<'de> for TensionModelSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        tagged::deserialize(deserializer)
    }
}

impl Tagged for WinchLawSpec {
    const KINDS: &'static [&'static str] = &["proportional", "feedforward"];

    fn from_body<'de, A: MapAccess<'de>>(kind: &str, body: Body<A>) -> Result<Self, A::Error> {
        match kind {
            "proportional" => body.unit().map(|()| Self::Proportional),
            _ => body.fields().map(Self::Feedforward),
        }
    }
}

impl<'de> Deserialize<'de> for WinchLawSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        tagged::deserialize(deserializer)
    }
}

/// The tension target of the feedforward winch law.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum RadialAssistSpec {
    /// `T_target = T*`.
    None,
    /// `T_target = clamp(T* + stiffness (d - d_ref) + damping d_dot, tension_min, tension_max)`.
    Spring(SpringAssistSpec),
}

/// A bounded radial spring-damper about the reference distance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpringAssistSpec {
    /// N/m.
    pub stiffness: f64,
    /// N s/m.
    pub damping: f64,
    /// N, in `(0, T*]`.
    pub tension_min: f64,
    /// N, at least `T*`.
    pub tension_max: f64,
}

impl Tagged for RadialAssistSpec {
    const KINDS: &'static [&'static str] = &["none", "spring"];

    fn from_body<'de, A: MapAccess<'de>>(kind: &str, body: Body<A>) -> Result<Self, A::Error> {
        match kind {
            "none" => body.unit().map(|()| Self::None),
            _ => body.fields().map(Self::Spring),
        }
    }
}

impl<'de> Deserialize<'de> for RadialAssistSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        tagged::deserialize(deserializer)
    }
}

/// The tension sensor (a load cell at the winch).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum TensionSensorSpec {
    /// The controllers see the true tension at the winch.
    Ideal,
    /// The tension at the winch delayed by whole steps, plus optional noise.
    LoadCell(LoadCellSpec),
}

/// A load cell.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadCellSpec {
    /// Delay, s: a whole number of steps `dt` (zero for none).
    pub delay: f64,
    /// Measurement noise.
    pub noise: NoiseSpec,
}

impl Tagged for TensionSensorSpec {
    const KINDS: &'static [&'static str] = &["ideal", "load_cell"];

    fn from_body<'de, A: MapAccess<'de>>(kind: &str, body: Body<A>) -> Result<Self, A::Error> {
        match kind {
            "ideal" => body.unit().map(|()| Self::Ideal),
            _ => body.fields().map(Self::LoadCell),
        }
    }
}

impl<'de> Deserialize<'de> for TensionSensorSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        tagged::deserialize(deserializer)
    }
}

/// Measurement noise.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum NoiseSpec {
    /// None.
    None,
    /// White Gaussian noise, one independent sample per step, from a seeded generator
    /// (ChaCha8): the same seed gives bit-identical runs.
    Gaussian(GaussianNoiseSpec),
}

/// White Gaussian noise.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GaussianNoiseSpec {
    /// Standard deviation, N.
    pub standard_deviation: f64,
    /// Seed of the generator.
    pub seed: u64,
}

impl Tagged for NoiseSpec {
    const KINDS: &'static [&'static str] = &["none", "gaussian"];

    fn from_body<'de, A: MapAccess<'de>>(kind: &str, body: Body<A>) -> Result<Self, A::Error> {
        match kind {
            "none" => body.unit().map(|()| Self::None),
            _ => body.fields().map(Self::Gaussian),
        }
    }
}

impl<'de> Deserialize<'de> for NoiseSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        tagged::deserialize(deserializer)
    }
}

/// The reference.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceSpec {
    /// Desired positions, each held from its time until the next (D11); the first at t = 0.
    pub waypoints: Vec<WaypointSpec>,
}

/// One waypoint.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WaypointSpec {
    /// When the reference steps to this position, s.
    pub time: f64,
    /// The desired position, m.
    pub position: [f64; 3],
}

/// External force on the vehicle.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum DisturbanceSpec {
    /// None.
    None,
    /// `F = A sin(W (t - t0) + phase)` per axis for `t >= t0`, zero before (D12).
    Sinusoidal(SinusoidalDisturbanceSpec),
}

/// A sinusoidal force per axis from a start time.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SinusoidalDisturbanceSpec {
    /// `t0`, s.
    pub start_time: f64,
    /// Amplitude per axis, N.
    pub amplitude: [f64; 3],
    /// `W`, rad/s.
    pub angular_frequency: f64,
    /// Phase, degrees.
    pub phase_deg: f64,
}

impl Tagged for DisturbanceSpec {
    const KINDS: &'static [&'static str] = &["none", "sinusoidal"];

    fn from_body<'de, A: MapAccess<'de>>(kind: &str, body: Body<A>) -> Result<Self, A::Error> {
        match kind {
            "none" => body.unit().map(|()| Self::None),
            _ => body.fields().map(Self::Sinusoidal),
        }
    }
}

impl<'de> Deserialize<'de> for DisturbanceSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        tagged::deserialize(deserializer)
    }
}

/// Recording.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSpec {
    /// Time between trajectory samples, s; a whole multiple of `dt`. The end of the run is
    /// recorded too, even when the duration is not a whole number of intervals.
    pub sample_interval: f64,
    /// Euler order for the roll/pitch/yaw columns (D3).
    pub euler_order: EulerOrderSpec,
}

/// Euler order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EulerOrderSpec {
    /// Yaw, pitch, roll (D3).
    Zyx,
    /// Yaw, roll, pitch.
    Zxy,
    /// Roll, pitch, yaw.
    Xyz,
    /// Pitch, roll, yaw.
    Yxz,
    /// Roll, yaw, pitch.
    Xzy,
    /// Pitch, yaw, roll.
    Yzx,
}
