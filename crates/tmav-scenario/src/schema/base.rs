//! The `base` section: what the winch stands on. Fixed (its frame is the inertial one: today's
//! anchor), a ground vehicle driven along a path at a speed profile, or a ship in waves
//! (listed sinusoids, or drawn from a wave spectrum through response operators). The tether's
//! `anchor` is the winch's position on the base, in the base's axes (x forward, y left, z up).

use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};
use tmav_base::waves::{SeaState, SecondOrderResponse, ShipResponses, WaveSpectrum, ship_motions};
use tmav_base::{
    BaseError, BaseMotion, GroundPath, PathConfig, PathPoint, ShipConfig, ShipMotion, ShipMotions,
    Sinusoid,
};

use crate::checker::Checker;
use crate::tagged::tagged_enum;

/// The base.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
// A spec is parsed once per file; boxing the variant would only add noise to the schema (as
// for `TetherSpec`).
#[allow(clippy::large_enum_variant)]
pub enum BaseSpec {
    /// Nothing moves: `tether.anchor` is the winch's inertial position (the default).
    #[default]
    Fixed,
    /// A ground vehicle (a truck) driven along a path.
    GroundVehicle(GroundVehicleSpec),
    /// A ship in waves.
    Ship(ShipSpec),
}

tagged_enum!(BaseSpec {
    "fixed" => Fixed,
    "ground_vehicle" => GroundVehicle(GroundVehicleSpec),
    "ship" => Ship(ShipSpec),
});

impl BaseSpec {
    /// Whether the base is fixed (the default, left out when written).
    #[must_use]
    pub fn is_fixed(&self) -> bool {
        matches!(self, Self::Fixed)
    }
}

/// A ground vehicle's path and speed profile (docs/moving-base.md).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GroundVehicleSpec {
    /// Height of the base's reference point, m.
    pub height: f64,
    /// The base waits at rest at the first point until then, s.
    pub start_time: f64,
    /// Radius of every turn, m.
    pub turn_radius: f64,
    /// Length of each transition spiral into and out of a turn, m.
    pub transition_length: f64,
    /// Peak acceleration of the speed changes, m/s^2.
    pub max_acceleration: f64,
    /// The waypoints, at least two.
    pub points: Vec<PathPointSpec>,
}

/// A waypoint of a ground vehicle's path.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathPointSpec {
    /// `[x, y]`, m.
    pub position: [f64; 2],
    /// The speed the base passes it at, m/s.
    pub speed: f64,
}

/// A ship: its mean motion and its waves.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShipSpec {
    /// Mean position of the base's reference point at t = 0, m.
    pub position: [f64; 3],
    /// Mean heading, degrees from +X counter-clockwise.
    pub heading_deg: f64,
    /// Speed along the mean heading, m/s.
    pub speed: f64,
    /// The motions about the mean.
    pub waves: WavesSpec,
}

/// A ship's motions about its mean.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum WavesSpec {
    /// Sums of sinusoids, listed.
    Listed(ListedWavesSpec),
    /// Drawn from a wave spectrum through response operators.
    Spectrum(SpectrumWavesSpec),
}

tagged_enum!(WavesSpec {
    "listed" => Listed(ListedWavesSpec),
    "spectrum" => Spectrum(SpectrumWavesSpec),
});

/// The six motions, each a list of sinusoids (empty: none).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ListedWavesSpec {
    /// Forward, m.
    pub surge: Vec<TranslationSpec>,
    /// To the left, m.
    pub sway: Vec<TranslationSpec>,
    /// Up, m.
    pub heave: Vec<TranslationSpec>,
    /// About x (positive: starboard down).
    pub roll: Vec<RotationSpec>,
    /// About y (positive: bow down).
    pub pitch: Vec<RotationSpec>,
    /// About z.
    pub yaw: Vec<RotationSpec>,
}

/// `amplitude sin(angular_frequency t + phase)`, m.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TranslationSpec {
    /// m.
    pub amplitude: f64,
    /// rad/s.
    pub angular_frequency: f64,
    /// Degrees.
    pub phase_deg: f64,
}

/// `amplitude sin(angular_frequency t + phase)`, degrees.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotationSpec {
    /// Degrees.
    pub amplitude_deg: f64,
    /// rad/s.
    pub angular_frequency: f64,
    /// Degrees.
    pub phase_deg: f64,
}

/// A sea state and the ship's response to it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpectrumWavesSpec {
    /// The wave spectrum.
    pub spectrum: SpectrumSpec,
    /// Number of frequencies.
    pub components: usize,
    /// Lower end of the band, rad/s.
    pub min_frequency: f64,
    /// Upper end, rad/s.
    pub max_frequency: f64,
    /// Seed of the phases.
    pub seed: u64,
    /// Each motion's response operator.
    pub response: MotionResponsesSpec,
}

/// A wave spectrum (DNV-RP-C205).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum SpectrumSpec {
    /// Pierson-Moskowitz.
    PiersonMoskowitz(PiersonMoskowitzSpec),
    /// JONSWAP.
    Jonswap(JonswapSpec),
}

tagged_enum!(SpectrumSpec {
    "pierson_moskowitz" => PiersonMoskowitz(PiersonMoskowitzSpec),
    "jonswap" => Jonswap(JonswapSpec),
});

/// A Pierson-Moskowitz spectrum.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PiersonMoskowitzSpec {
    /// `Hs`, m.
    pub significant_wave_height: f64,
    /// `Tp`, s.
    pub peak_period: f64,
}

/// A JONSWAP spectrum.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JonswapSpec {
    /// `Hs`, m.
    pub significant_wave_height: f64,
    /// `Tp`, s.
    pub peak_period: f64,
    /// Peak enhancement factor, in [1, 7].
    pub peak_enhancement: f64,
}

/// The response operators of the six motions.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotionResponsesSpec {
    /// To the elevation.
    pub surge: MotionResponseSpec,
    /// To the elevation.
    pub sway: MotionResponseSpec,
    /// To the elevation.
    pub heave: MotionResponseSpec,
    /// To the wave slope.
    pub roll: MotionResponseSpec,
    /// To the wave slope.
    pub pitch: MotionResponseSpec,
    /// To the wave slope.
    pub yaw: MotionResponseSpec,
}

/// One motion's response operator.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum MotionResponseSpec {
    /// The motion does not respond.
    None,
    /// `G wn^2 / (wn^2 - w^2 + 2 i z wn w)`.
    SecondOrder(SecondOrderResponseSpec),
}

tagged_enum!(MotionResponseSpec { "none" => None, "second_order" => SecondOrder(SecondOrderResponseSpec) });

/// A second-order response operator.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SecondOrderResponseSpec {
    /// Low-frequency gain (m/m, or rad/rad of the wave slope).
    pub gain: f64,
    /// rad/s.
    pub natural_frequency: f64,
    /// Damping ratio.
    pub damping_ratio: f64,
}

/// What the base's validation needs of the rest of the scenario.
pub(crate) struct BaseContext {
    pub(crate) gravity: f64,
    /// The winch's offset on the base and the lowest height it may reach (the ground's), when
    /// tethered.
    pub(crate) winch: Option<(DVec3, f64, &'static str)>,
}

/// Validates the base; `None` when a rule was broken.
pub(crate) fn validate(
    c: &mut Checker,
    spec: &BaseSpec,
    context: &BaseContext,
) -> Option<BaseMotion> {
    let (base, lowest_path) = match spec {
        BaseSpec::Fixed => return Some(BaseMotion::Fixed),
        BaseSpec::GroundVehicle(vehicle) => {
            if !path_within_bounds(c, vehicle) {
                return None;
            }
            let path = GroundPath::new(path_config(vehicle));
            (BaseMotion::GroundVehicle(report(c, "base", path)?), "base.height")
        }
        BaseSpec::Ship(ship) => {
            (BaseMotion::Ship(ship_motion(c, ship, context.gravity)?), "base.waves")
        }
    };
    if let Some((offset, ground, ground_name)) = context.winch {
        let lowest = base.lowest_height(offset);
        if lowest < ground {
            // Huge amplitudes would print as hundreds of digits.
            let lowest = tmav_sim::Readable(lowest);
            c.fail(
                lowest_path,
                format!(
                    "the winch (tether.anchor on the base) can go down to z = {lowest} m, below {ground_name} at z = {ground} m"
                ),
            );
            return None;
        }
    }
    Some(base)
}

/// A model's refusal, its field put under `prefix`.
fn report<T>(c: &mut Checker, prefix: &str, result: Result<T, BaseError>) -> Option<T> {
    result.map_err(|e| c.fail(format!("{prefix}.{}", e.field), e.rule)).ok()
}

/// The path's points within the divergence check's reach and its speeds within its speed
/// bound (the path model checks the rest); `false` when one is not.
fn path_within_bounds(c: &mut Checker, spec: &GroundVehicleSpec) -> bool {
    let errors = c.error_count();
    for (i, point) in spec.points.iter().enumerate() {
        let [x, y] = point.position;
        c.position(&format!("base.points[{i}].position"), [x, y, 0.0]);
        speed_within_bound(c, &format!("base.points[{i}].speed"), point.speed);
    }
    c.error_count() == errors
}

/// A base speed beyond the divergence check's [`tmav_sim::MAX_SPEED`] is refused (negative
/// or not finite speeds are the base models' to refuse, with their rule).
fn speed_within_bound(c: &mut Checker, path: &str, speed: f64) {
    if speed.is_finite() && speed > tmav_sim::MAX_SPEED {
        c.fail(
            path,
            format!(
                "must be at most {:e} m/s (the divergence check's bound), got {speed}",
                tmav_sim::MAX_SPEED
            ),
        );
    }
}

fn path_config(spec: &GroundVehicleSpec) -> PathConfig {
    PathConfig {
        points: spec
            .points
            .iter()
            .map(|p| PathPoint { position: DVec2::from_array(p.position), speed: p.speed })
            .collect(),
        height: spec.height,
        turn_radius: spec.turn_radius,
        transition_length: spec.transition_length,
        max_acceleration: spec.max_acceleration,
        start_time: spec.start_time,
    }
}

fn ship_motion(c: &mut Checker, spec: &ShipSpec, gravity: f64) -> Option<ShipMotion> {
    let errors = c.error_count();
    let position = c.position("base.position", spec.position);
    angle_within_bound(c, "base.heading_deg", spec.heading_deg);
    if c.non_negative("base.speed", spec.speed) {
        speed_within_bound(c, "base.speed", spec.speed);
    }
    let (motions, prefix) = match &spec.waves {
        WavesSpec::Listed(listed) => (listed_motions(c, listed), "base.waves"),
        WavesSpec::Spectrum(sea) => {
            let elevation = report(c, "base.waves", sea_state(sea).elevation());
            let motions = elevation.and_then(|elevation| {
                report(
                    c,
                    "base.waves",
                    ship_motions(&elevation, &responses(&sea.response), gravity),
                )
            });
            (motions, "base.waves.response")
        }
    };
    if c.error_count() > errors {
        return None;
    }
    let config = ShipConfig {
        position,
        heading: spec.heading_deg.to_radians(),
        speed: spec.speed,
        motions: motions?,
    };
    report(c, prefix, ShipMotion::new(config))
}

/// The largest angle a base's `_deg` field may hold, degrees: beyond a million degrees (2,778
/// turns) an angle is a typo, and its sine no longer means what was written (1e300 degrees has
/// no meaningful remainder by 360, and was refused far away, at `tether.initial_length`).
pub const MAX_ANGLE_DEG: f64 = 1e6;

/// A finite angle in degrees, at most [`MAX_ANGLE_DEG`] in magnitude, refused at `path`.
fn angle_within_bound(c: &mut Checker, path: &str, degrees: f64) {
    if c.finite(path, degrees) && degrees.abs() > MAX_ANGLE_DEG {
        c.fail(
            path,
            format!(
                "must lie within +-{MAX_ANGLE_DEG:e} degrees (tmav_scenario::MAX_ANGLE_DEG), got {degrees:e}"
            ),
        );
    }
}

fn listed_motions(c: &mut Checker, spec: &ListedWavesSpec) -> Option<ShipMotions> {
    let metres = |list: &[TranslationSpec]| -> Vec<[f64; 3]> {
        list.iter().map(|s| [s.amplitude, s.angular_frequency, s.phase_deg]).collect()
    };
    let degrees = |list: &[RotationSpec]| -> Vec<[f64; 3]> {
        list.iter().map(|s| [s.amplitude_deg, s.angular_frequency, s.phase_deg]).collect()
    };
    let mut each = |name: &str, entries: Vec<[f64; 3]>, amplitude: &str, scale: f64| {
        sinusoids(c, name, &entries, amplitude, scale)
    };
    let radians = std::f64::consts::PI / 180.0;
    Some(ShipMotions {
        surge: each("surge", metres(&spec.surge), "amplitude", 1.0),
        sway: each("sway", metres(&spec.sway), "amplitude", 1.0),
        heave: each("heave", metres(&spec.heave), "amplitude", 1.0),
        roll: each("roll", degrees(&spec.roll), "amplitude_deg", radians),
        pitch: each("pitch", degrees(&spec.pitch), "amplitude_deg", radians),
        yaw: each("yaw", degrees(&spec.yaw), "amplitude_deg", radians),
    })
}

/// The sinusoids `[amplitude, angular_frequency, phase_deg]` of `base.waves.NAME`, amplitudes
/// times `scale` (1 for metres, pi/180 for degrees), checked.
fn sinusoids(
    c: &mut Checker,
    name: &str,
    entries: &[[f64; 3]],
    amplitude_field: &str,
    scale: f64,
) -> Vec<Sinusoid> {
    entries
        .iter()
        .enumerate()
        .map(|(i, &[amplitude, angular_frequency, phase_deg])| {
            let path = format!("base.waves.{name}[{i}]");
            let amplitude_path = format!("{path}.{amplitude_field}");
            if c.non_negative(&amplitude_path, amplitude) && amplitude_field.ends_with("_deg") {
                angle_within_bound(c, &amplitude_path, amplitude);
            }
            c.non_negative(&format!("{path}.angular_frequency"), angular_frequency);
            angle_within_bound(c, &format!("{path}.phase_deg"), phase_deg);
            Sinusoid {
                amplitude: amplitude * scale,
                angular_frequency,
                phase: phase_deg.to_radians(),
            }
        })
        .collect()
}

fn sea_state(spec: &SpectrumWavesSpec) -> SeaState {
    SeaState {
        spectrum: match &spec.spectrum {
            SpectrumSpec::PiersonMoskowitz(s) => WaveSpectrum::PiersonMoskowitz {
                significant_wave_height: s.significant_wave_height,
                peak_period: s.peak_period,
            },
            SpectrumSpec::Jonswap(s) => WaveSpectrum::Jonswap {
                significant_wave_height: s.significant_wave_height,
                peak_period: s.peak_period,
                peak_enhancement: s.peak_enhancement,
            },
        },
        components: spec.components,
        min_frequency: spec.min_frequency,
        max_frequency: spec.max_frequency,
        seed: spec.seed,
    }
}

fn responses(spec: &MotionResponsesSpec) -> ShipResponses {
    let one = |r: &MotionResponseSpec| match r {
        MotionResponseSpec::None => None,
        MotionResponseSpec::SecondOrder(s) => Some(SecondOrderResponse {
            gain: s.gain,
            natural_frequency: s.natural_frequency,
            damping_ratio: s.damping_ratio,
        }),
    };
    ShipResponses {
        surge: one(&spec.surge),
        sway: one(&spec.sway),
        heave: one(&spec.heave),
        roll: one(&spec.roll),
        pitch: one(&spec.pitch),
        yaw: one(&spec.yaw),
    }
}
