//! The lumped-mass tether in the closed loop: validation of its spec, and the coupling.
//!
//! The tether is not part of the RK4 state: it is stiff and has its own implicit scheme
//! (`tmav_tether::lumped`). Each vehicle step the vehicle is integrated under the tether
//! force extrapolated linearly from the last two tether steps ([`TetherForceHold`]), then
//! the tether advances once with its top node prescribed at the vehicle's new attachment
//! point; the coupling is second order in the step (docs/lumped-tether.md).

use std::io::{self, Write};

use glam::DVec3;
use tmav_multirotor::RigidBodyState;
use tmav_tether::lumped::{
    DragCoefficients, IntegrationSettings, LumpedConfig, LumpedParams, LumpedState, MAX_SEGMENTS,
    StaticSettings, TetherOutput, WinchDrive, settle,
};
use tmav_tether::{Span, TetherMaterial, ViscoelasticState};

use crate::closed_loop::TetherReading;
use crate::scenario::{Checker, TetherSetup, tension_sensor, winch_from_spec, winch_law};
use crate::spec::{InitialShapeSpec, LumpedMassTetherSpec, MeasuredTensionSpec};
use tmav_control::TensionController;

/// Which tension the controllers measure.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeasuredTension {
    /// At the winch (a load cell there).
    Winch,
    /// At the vehicle.
    Vehicle,
}

/// The lumped-mass model of a tethered scenario (its winch, controllers and sensor are in
/// the scenario's [`TetherSetup`]).
#[derive(Clone, Debug, PartialEq)]
pub struct LumpedSetup {
    /// The validated parameters.
    pub params: LumpedParams,
    /// The tether at t = 0, its top node at the vehicle's attachment point.
    pub initial: LumpedState,
    /// Which tension the controllers measure.
    pub measured_tension: MeasuredTension,
}

/// The tether force on the vehicle over a step: `force + slope (t - time)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TetherForceHold {
    /// Start of the step, s.
    pub time: f64,
    /// Force at the start, N.
    pub force: DVec3,
    /// Its rate, N/s (from the last two tether steps; zero on the first).
    pub slope: DVec3,
}

impl TetherForceHold {
    /// No force.
    pub const ZERO: Self = Self { time: 0.0, force: DVec3::ZERO, slope: DVec3::ZERO };

    /// The force at time `t`, N.
    #[must_use]
    #[inline]
    pub fn at(&self, t: f64) -> DVec3 {
        self.force + self.slope * (t - self.time)
    }
}

/// The attachment point and its velocity for a body state, inertial.
#[must_use]
#[inline]
pub fn attachment(setup: &TetherSetup, body: &RigidBodyState) -> (DVec3, DVec3) {
    if setup.attachment_offset_body == DVec3::ZERO {
        (body.position, body.velocity)
    } else {
        let arm = body.attitude * setup.attachment_offset_body;
        let omega_world = body.attitude * body.rate_body;
        (body.position + arm, body.velocity + omega_world.cross(arm))
    }
}

/// The tether as the controllers and the records see it, from the lumped model's output at the
/// body state `body`: its tension is the one the controllers measure (the winch's by
/// default); slack means the top segment carries nothing.
#[must_use]
pub fn lumped_reading(
    setup: &TetherSetup,
    lumped: &LumpedSetup,
    tether: &LumpedState,
    out: &TetherOutput,
    body: &RigidBodyState,
) -> TetherReading {
    let (position, velocity) = attachment(setup, body);
    let span = Span::new(setup.anchor, position, velocity);
    let tension = match lumped.measured_tension {
        MeasuredTension::Winch => out.tension_winch,
        MeasuredTension::Vehicle => out.tension_vehicle,
    };
    let top_segment = tether.segment_tensions().last().copied().unwrap_or(0.0);
    TetherReading {
        span,
        tension,
        slack: top_segment <= 0.0,
        attachment: position,
        force: out.force_on_attachment,
        coefficients: setup.material.coefficients(tether.deployed_length()),
    }
}

/// The tether's nodes at one recorded instant.
#[derive(Clone, Debug, PartialEq)]
pub struct TetherSample {
    /// Time, s.
    pub time: f64,
    /// Node positions, winch first, m.
    pub positions: Vec<DVec3>,
    /// Tension of the segment above each node, N (one fewer than the nodes).
    pub segment_tensions: Vec<f64>,
}

impl TetherSample {
    /// The sample of `tether` at time `time`.
    #[must_use]
    pub fn of(time: f64, tether: &LumpedState) -> Self {
        Self {
            time,
            positions: tether.positions().to_vec(),
            segment_tensions: tether.segment_tensions().to_vec(),
        }
    }
}

/// The `tether.csv` header.
pub const TETHER_COLUMNS: [&str; 6] = ["t", "node", "x", "y", "z", "segment_tension"];

/// Writes `tether.csv`: one row per node per sample, `t,node,x,y,z,segment_tension`, nodes
/// numbered from the winch (0) to the vehicle; the tension is that of the segment above the
/// node, 0 for the top node.
pub fn write_tether_csv(samples: &[TetherSample], mut out: impl Write) -> io::Result<()> {
    writeln!(out, "{}", TETHER_COLUMNS.join(","))?;
    for sample in samples {
        for (node, p) in sample.positions.iter().enumerate() {
            let tension = sample.segment_tensions.get(node).copied().unwrap_or(0.0);
            writeln!(out, "{},{node},{},{},{},{tension}", sample.time, p.x, p.y, p.z)?;
        }
    }
    Ok(())
}

/// Validates `tether` of kind `lumped_mass`, for a step `dt` (if valid), gravity `gravity`, the
/// environment's air density (its drag acts in the scenario's air) and the vehicle's initial state; every broken rule goes to `c` with its field path.
pub(crate) fn validate(
    c: &mut Checker,
    spec: &LumpedMassTetherSpec,
    dt: Option<f64>,
    gravity: f64,
    air_density: f64,
    initial_body: &RigidBodyState,
) -> Option<(TetherSetup, LumpedSetup)> {
    let errors_before = c.error_count();
    for (path, value) in [
        ("diameter", spec.diameter),
        ("parallel_modulus", spec.parallel_modulus),
        ("series_modulus", spec.series_modulus),
        ("viscosity", spec.viscosity),
        ("linear_density", spec.linear_density),
        ("initial_length", spec.initial_length),
        ("drum.min_length", spec.drum.min_length),
        ("drum.max_length", spec.drum.max_length),
        ("integration.tension_tolerance", spec.integration.tension_tolerance),
    ] {
        c.positive(&format!("tether.{path}"), value);
    }
    for (path, value) in [
        ("drag.normal_coefficient", spec.drag.normal_coefficient),
        ("drag.tangential_coefficient", spec.drag.tangential_coefficient),
        ("ground_friction", spec.ground_friction),
    ] {
        c.non_negative(&format!("tether.{path}"), value);
    }
    if spec.segments == 0 || spec.segments > MAX_SEGMENTS {
        c.fail("tether.segments", format!("must lie in 1..={MAX_SEGMENTS}, got {}", spec.segments));
    }
    let anchor = c.vector("tether.anchor", spec.anchor);
    if anchor.z < 0.0 {
        c.fail(
            "tether.anchor[2]",
            format!("must be on or above the ground (>= 0), got {}", anchor.z),
        );
    }
    let offset = c.vector("tether.attachment_offset_body", spec.attachment_offset_body);
    if !(spec.max_strain > 0.0 && spec.max_strain <= 1.0) {
        c.fail("tether.max_strain", format!("must lie in (0, 1], got {}", spec.max_strain));
    }
    if spec.drum.max_length < spec.drum.min_length {
        c.fail("tether.drum.max_length", "must be at least tether.drum.min_length");
    }
    if spec.initial_length < spec.drum.min_length || spec.initial_length > spec.drum.max_length {
        c.fail(
            "tether.initial_length",
            format!(
                "must lie within the drum's [{}, {}] m, got {} m",
                spec.drum.min_length, spec.drum.max_length, spec.initial_length
            ),
        );
    }
    let integration = &spec.integration;
    if !(0.0..=1.0).contains(&integration.spectral_radius) {
        c.fail(
            "tether.integration.spectral_radius",
            format!("must lie in [0, 1], got {}", integration.spectral_radius),
        );
    }
    if integration.max_iterations == 0 {
        c.fail("tether.integration.max_iterations", "must be at least 1");
    }
    let winch = winch_from_spec(c, &spec.winch);
    // The winch may move the bottom segment's end by at most a fifth of a segment per step,
    // so node management adds or removes at most one node per bound.
    if let (Some(winch), Some(dt)) = (&winch, dt)
        && spec.segments > 0
        && spec.initial_length > 0.0
    {
        let allowed = 0.2 * spec.initial_length / spec.segments as f64 / dt;
        if winch.max_speed().is_nan() || winch.max_speed() > allowed {
            c.fail(
                "tether.winch",
                format!(
                    "must limit the reel speed to a fifth of a segment per step, {allowed} m/s, for a lumped-mass tether (the speed limit is {} m/s)",
                    winch.max_speed()
                ),
            );
        }
    }
    c.positive("tether.tension_control.gain", spec.tension_control.gain);
    c.non_negative("tether.tension_control.setpoint", spec.tension_control.setpoint);
    let controller =
        TensionController::new(spec.tension_control.gain, spec.tension_control.setpoint).ok();
    let winch_law = winch_law(c, &spec.tension_control, winch.as_ref(), gravity);
    let sensor = tension_sensor(c, &spec.tension_control.tension_sensor, dt);
    let material = TetherMaterial::new(
        spec.diameter,
        spec.parallel_modulus,
        spec.series_modulus,
        spec.viscosity,
    )
    .ok();
    if c.error_count() > errors_before {
        return None;
    }
    let (material, winch, controller, winch_law, sensor) =
        (material?, winch?, controller?, winch_law?, sensor?);
    let config = LumpedConfig {
        material,
        linear_density: spec.linear_density,
        segments: spec.segments,
        deployed_length: spec.initial_length,
        anchor,
        gravity,
        drag: DragCoefficients {
            normal: spec.drag.normal_coefficient,
            tangential: spec.drag.tangential_coefficient,
            air_density,
        },
        ground_friction: spec.ground_friction,
        // The scenario's winch sets the reel speed (its limits, lag and acceleration); the
        // lumped model applies it as given and keeps the drum's limits.
        winch: WinchDrive {
            max_speed: f64::INFINITY,
            time_constant: 0.0,
            min_length: spec.drum.min_length,
            max_length: spec.drum.max_length,
        },
        max_strain: spec.max_strain,
        integration: IntegrationSettings {
            spectral_radius: integration.spectral_radius,
            max_iterations: integration.max_iterations,
            tension_tolerance: integration.tension_tolerance,
        },
    };
    let setup = TetherSetup {
        material,
        anchor,
        attachment_offset_body: offset,
        fixed_coefficient_length: None,
        winch,
        tension_controller: controller,
        winch_law,
        tension_sensor: sensor,
        initial: ViscoelasticState { inner_elongation: 0.0, length: spec.initial_length },
    };
    let params = match LumpedParams::new(config) {
        Ok(params) => params,
        Err(e) => {
            c.fail("tether", e.to_string());
            return None;
        }
    };
    let (position, velocity) = attachment(&setup, initial_body);
    let mut initial = match LumpedState::straight(&params, position, velocity) {
        Ok(state) => state,
        Err(e) => {
            c.fail(
                "tether.initial_length",
                format!("must reach the vehicle's attachment point: {e}"),
            );
            return None;
        }
    };
    if spec.initial_shape == InitialShapeSpec::Settled {
        let settings = StaticSettings { force_tolerance: 1e-6, max_iterations: 20_000 };
        if let Err(e) = settle(&params, &mut initial, settings) {
            c.fail("tether.initial_shape", format!("settled: no static equilibrium found ({e})"));
            return None;
        }
    }
    let measured_tension = match spec.measured_tension {
        MeasuredTensionSpec::Winch => MeasuredTension::Winch,
        MeasuredTensionSpec::Vehicle => MeasuredTension::Vehicle,
    };
    Some((setup, LumpedSetup { params, initial, measured_tension }))
}
