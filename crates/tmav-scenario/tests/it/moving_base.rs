//! A moving base (issue 15): Galilean invariance of the whole closed loop, with each tether
//! model, and the refusal of bad base sections.

use glam::DVec3;
use tmav_scenario::spec::{
    BaseFrameSpec, BaseSpec, FeedforwardSpec, GroundSpec, ListedWavesSpec, MeanWindSpec,
    PositionControlSpec, ReferenceFrameSpec, ReferenceShapingSpec, ScenarioSpec, ShearProfileSpec,
    ShipSpec, TetherSpec, TurbulenceSpec, WavesSpec, WindFieldSpec, WindSpec,
};
use tmav_scenario::{RunOutput, run};

use crate::{fixture_spec, validated};

/// The base's speed in the invariance checks, m/s (a truck's: big enough that anything the
/// plant computed in the wrong frame would show by metres).
const BASE_SPEED: f64 = 10.0;

/// Height everything is lifted by, m: the winch then stands on a mast and nothing touches a
/// ground (a ground fixed in the inertial frame would break the invariance: it does not move
/// with the base, so a tether node or a vehicle resting on it would feel friction).
const LIFT: f64 = 20.0;

/// `name`'s flight, lifted off the ground, for 20 s (the first waypoint step at 14 s and the
/// disturbance from 15 s included), with drag on the vehicle so its apparent wind matters.
fn lifted(name: &str) -> ScenarioSpec {
    let mut spec = fixture_spec(name);
    spec.simulation.duration = 20.0;
    spec.environment.ground = GroundSpec::None;
    spec.vehicle.drag_area = 0.1;
    spec.vehicle.initial_position[2] += LIFT;
    for waypoint in &mut spec.reference.waypoints {
        waypoint.position[2] += LIFT;
    }
    match &mut spec.tether {
        TetherSpec::Viscoelastic(t) => t.anchor[2] += LIFT,
        TetherSpec::LumpedMass(t) => t.anchor[2] += LIFT,
        TetherSpec::None => {}
    }
    if let PositionControlSpec::ForceVector(law) = &mut spec.position_control {
        law.reference_shaping = ReferenceShapingSpec::None;
    }
    spec
}

/// The same flight on a ship sailing at [`BASE_SPEED`] along +X without waves, the air
/// moving with it, the vehicle starting with its speed, the waypoints in the ship's frame
/// (whose origin is the inertial origin at t = 0) with the fullest feedforward the law takes.
fn carried(fixed: &ScenarioSpec) -> ScenarioSpec {
    let mut spec = fixed.clone();
    let no_motion = no_waves();
    spec.base = BaseSpec::Ship(ShipSpec {
        position: [0.0; 3],
        heading_deg: 0.0,
        speed: BASE_SPEED,
        waves: WavesSpec::Listed(no_motion),
    });
    let feedforward = match spec.position_control {
        PositionControlSpec::Paper(_) => FeedforwardSpec::Velocity,
        _ => FeedforwardSpec::VelocityAndAcceleration,
    };
    spec.reference.frame = ReferenceFrameSpec::Base(BaseFrameSpec { feedforward });
    spec.vehicle.initial_velocity[0] += BASE_SPEED;
    spec.environment.wind = WindSpec::Field(WindFieldSpec {
        mean: MeanWindSpec {
            speed_at_reference: BASE_SPEED,
            reference_height: 10.0,
            direction_deg: 0.0,
            profile: ShearProfileSpec::Uniform,
        },
        gusts: Vec::new(),
        turbulence: TurbulenceSpec::None,
    });
    spec
}

/// A calm sea: no motion about the ship's mean.
fn no_waves() -> ListedWavesSpec {
    ListedWavesSpec {
        surge: Vec::new(),
        sway: Vec::new(),
        heave: Vec::new(),
        roll: Vec::new(),
        pitch: Vec::new(),
        yaw: Vec::new(),
    }
}

fn flown(spec: ScenarioSpec) -> RunOutput {
    run(&validated(spec)).expect("runs")
}

/// The largest distance between the fixed-base flight and the carried flight seen from the
/// base (its position less `BASE_SPEED t` along X), m, and the largest tension difference, N.
fn invariance_gap(name: &str) -> (f64, f64) {
    let fixed_spec = lifted(name);
    let fixed = flown(fixed_spec.clone());
    let moving = flown(carried(&fixed_spec));
    assert_eq!(fixed.samples.len(), moving.samples.len());
    let mut gap: (f64, f64) = (0.0, 0.0);
    for (f, m) in fixed.samples.iter().zip(&moving.samples) {
        assert_eq!(f.time, m.time);
        let seen_from_base = m.position - DVec3::X * (BASE_SPEED * m.time);
        gap.0 = gap.0.max((seen_from_base - f.position).length());
        gap.1 = gap.1.max((m.tension - f.tension).abs());
    }
    let swing = fixed.samples.iter().map(|s| s.position.x).fold(0.0_f64, f64::max);
    assert!(swing > 1.0, "{name}: the flight must move (max x {swing} m)");
    (gap.0, gap.1)
}

/// Galilean invariance with the viscoelastic tether and the paper's laws: a base at a
/// constant 10 m/s, the air moving with it, the reference carried by it (velocity fed
/// forward, so the law damps the velocity relative to the base), and the vehicle starting
/// with the base's speed fly the fixed-base flight, seen from the base. Nothing in the
/// physics or the laws may depend on the frame, so the two flights differ only by rounding:
/// positions near 200 m carry ulps of ~3e-14 m, and the loop is stable, so 10^4 steps of
/// rounding stay far inside 1e-9 m (the bound); tension to 1e-6 N (the tether's
/// stiffness, ~1e3 N/m, times the position bound).
#[test]
fn a_uniformly_moving_base_flies_the_fixed_flight_viscoelastic() {
    let (position, tension) = invariance_gap("paper-tethered");
    assert!(position < 1e-9, "position gap {position:e} m");
    assert!(tension < 1e-6, "tension gap {tension:e} N");
}

/// The same with the lumped-mass tether and the tether-aware laws (force-vector law with
/// velocity and acceleration fed forward, feedforward winch law on the base-relative distance
/// rate, hanging model): the tether's nodes see their apparent wind, the bottom node is
/// carried with the winch, the first step's force on the vehicle has the drag of the air at
/// t = 0 (this check found it computed in still air). Tolerances as for the viscoelastic
/// check: the Newton passes make the same decisions in both frames here, so their 1e-3 N
/// acceptance does not show. (paper-tethered-lumped, whose vehicle starts at the winch with
/// the tether slack, is not used: there the gap jumps from below 1e-13 m to 2.5e-6 m in one
/// sample at 0.63 s, while slack, as a discrete decision of the model flips on rounding, and
/// the slack chain amplifies it to centimetres; not a frame error, but not a 1e-9 m check.)
#[test]
fn a_uniformly_moving_base_flies_the_fixed_flight_lumped() {
    let (position, tension) = invariance_gap("tethered-aware-lumped");
    assert!(position < 1e-9, "position gap {position:e} m");
    assert!(tension < 1e-6, "tension gap {tension:e} N");
}

/// `(re, im)` products and quotients, enough for one transfer function.
fn times(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}

fn over(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let norm = b.0 * b.0 + b.1 * b.1;
    times(a, (b.0 / norm, -b.1 / norm))
}

/// The tension's response to the winch heaving by `h` under a held vehicle straight above
/// it, at `s = i omega`, from MODEL.md alone: the distance is `d = d0 - h`, so the tether's
/// stretch rate is `U = d' - L' = -h' + kp (T* - T)` (eq. 25: the winch reels in at `kp (T* -
/// T)`), and `T = G(s) U` (eq. 11) gives `T/h = -s G / (1 + kp G)`, with `s G = kb (ka + da s)
/// / (ka + kb + da s)`. Returns (amplitude ratio, N/m; phase, rad).
fn heave_response(ka: f64, kb: f64, da: f64, kp: f64, omega: f64) -> (f64, f64) {
    let s = (0.0, omega);
    let s_g = over(times((kb, 0.0), (ka + da * s.0, da * s.1)), (ka + kb + da * s.0, da * s.1));
    let g = over(s_g, s);
    let response = over((-s_g.0, -s_g.1), (1.0 + kp * g.0, kp * g.1));
    (response.0.hypot(response.1), response.1.atan2(response.0))
}

/// Least-squares `c + a sin(w t) + b cos(w t)` through `(t, y)`: returns (amplitude, phase)
/// of `a sin + b cos = R sin(w t + phase)`.
fn sinusoid_fit(points: &[(f64, f64)], omega: f64) -> (f64, f64) {
    let mut normal = [[0.0; 3]; 3];
    let mut rhs = [0.0; 3];
    for &(t, y) in points {
        let row = [1.0, (omega * t).sin(), (omega * t).cos()];
        for i in 0..3 {
            rhs[i] += row[i] * y;
            for j in 0..3 {
                normal[i][j] += row[i] * row[j];
            }
        }
    }
    // Cramer's rule on the 3x3 normal equations.
    let det = |m: &[[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(&normal);
    let solve = |k: usize| {
        let mut m = normal;
        for (i, row) in m.iter_mut().enumerate() {
            row[k] = rhs[i];
        }
        det(&m) / d
    };
    let (a, b) = (solve(1), solve(2));
    (a.hypot(b), b.atan2(a))
}

/// The tension-step fixture (vehicle held 10 m straight above the winch, ideal winch under
/// eq. 25, T* = 10 N) on a ship that only heaves, `h = H sin(omega t)`: controllers at every
/// integrator stage (continuous timing, so no hold delay enters) and the coefficients at the
/// initial length (the tether then is linear time-invariant, as `G(s)` assumes; D8's
/// deployed-length coefficients would add a drift of `dL/L` ~ 1e-3). Run 40 s and fitted from
/// 15 s on, over at least a period (the slowest closed-loop pole, -1.8/s, has decayed by e^-27
/// by then).
fn heaved(omega: f64, amplitude: f64) -> Vec<(f64, f64)> {
    let mut spec = fixture_spec("tension-step");
    spec.name = "heave".to_owned();
    spec.simulation.duration = 40.0;
    spec.simulation.control_timing = tmav_scenario::spec::ControlTimingSpec::Continuous;
    spec.environment.ground = GroundSpec::None;
    let TetherSpec::Viscoelastic(tether) = &mut spec.tether else { unreachable!("viscoelastic") };
    tether.coefficient_length = tmav_scenario::spec::CoefficientLengthSpec::Initial;
    let heave = tmav_scenario::spec::TranslationSpec {
        amplitude,
        angular_frequency: omega,
        phase_deg: 0.0,
    };
    spec.base = BaseSpec::Ship(ShipSpec {
        position: [0.0; 3],
        heading_deg: 0.0,
        speed: 0.0,
        waves: WavesSpec::Listed(ListedWavesSpec { heave: vec![heave], ..no_waves() }),
    });
    let output = flown(spec);
    output.samples.iter().filter(|s| s.time >= 15.0).map(|s| (s.time, s.tension)).collect()
}

/// With the vehicle held and the winch heaving, the tension's amplitude and phase are the
/// loop's linear response `-s G / (1 + kp G)` at 0.3, 1, 3 and 10 rad/s (amplitudes chosen for
/// a 2-N swing about T* = 10 N, so the tether never slackens). The plant is exactly the
/// linear system here (fixed coefficients, a straight vertical tether, continuous control),
/// so what is left is RK4's error at 2-ms steps, ~(|p| dt)^4 / 120 = 7e-7 relative for the
/// fastest pole (-48.5/s), and the fit's, nil for a sinusoid plus a constant: tolerance 1e-6
/// relative in amplitude and 1e-6 rad in phase (measured: at most 2.3e-8 and 1.9e-7 rad, at
/// 10 rad/s).
#[test]
fn heave_response_matches_the_linear_tension_loop() {
    let spec = fixture_spec("tension-step");
    let TetherSpec::Viscoelastic(tether) = &spec.tether else { unreachable!("viscoelastic") };
    let per_length =
        std::f64::consts::PI * tether.diameter * tether.diameter / 4.0 / tether.initial_length;
    let (ka, kb, da) = (
        per_length * tether.parallel_modulus,
        per_length * tether.series_modulus,
        per_length * tether.viscosity,
    );
    let kp = tether.tension_control.gain().expect("proportional");
    for omega in [0.3, 1.0, 3.0, 10.0] {
        let (gain, phase) = heave_response(ka, kb, da, kp, omega);
        let amplitude = 2.0 / gain;
        let (swing, measured_phase) = sinusoid_fit(&heaved(omega, amplitude), omega);
        let phase_error = (measured_phase - phase + std::f64::consts::PI)
            .rem_euclid(std::f64::consts::TAU)
            - std::f64::consts::PI;
        assert!((swing / 2.0 - 1.0).abs() < 1e-6, "omega {omega}: swing {swing} N, expected 2 N");
        assert!(phase_error.abs() < 1e-6, "omega {omega}: phase off by {phase_error} rad");
    }
}

/// A base that drives away faster than the winch can pay out is a valid run, not an error:
/// truck-follow-aware with its reference left in the inertial frame (the vehicle holds its
/// start while the truck leaves at 10 m/s; the winch pays out at most 3 m/s). The records say
/// what happened (measured: the winch at its limit from 14.7 s on, the tension up to 27.4 N
/// against the law's 12-N ceiling, the vehicle dragged 53 m off its reference by 30 s); the
/// bounds sit well inside those values, to tell a run that shows it from one that does not.
#[test]
fn a_base_faster_than_the_winch_is_a_run_whose_tension_says_so() {
    let mut spec = fixture_spec("truck-follow-aware");
    spec.simulation.duration = 30.0;
    spec.reference.frame = ReferenceFrameSpec::Inertial;
    let output = flown(spec);
    assert!(output.summary.max_tension > 20.0, "max tension {} N", output.summary.max_tension);
    assert!(output.summary.final_error > 40.0, "final error {} m", output.summary.final_error);
    let dt = output.samples[1].time - output.samples[0].time;
    let at_limit = output.samples.iter().filter(|s| s.winch_speed <= -3.0 + 1e-9).count();
    assert!(at_limit as f64 * dt > 10.0, "the winch at its limit for {} s", at_limit as f64 * dt);
}

/// A snap does not leave the feedforward winch law slack for good (found with a first version
/// of the truck fixtures, docs/reproduction.md): truck-follow-aware on a fixed base, the
/// vehicle started on the ground 2.55 m from the winch with 10 m of tether and its reference
/// 15.7 m away. It climbs, snaps the tether (measured 694 N) and pays out; the snap's wound-up
/// integral used to cancel the slack take-up (slack 109.9 s of 110, measured before the fix),
/// and now the tether is taken up and stays taut: measured slack 3.7 s in all, none after
/// 4 s. The bounds (a snap above 300 N, no slack from 10 s on, the tension at the end within
/// the law's 2-12 N band) tell the two apart by far.
#[test]
fn a_snap_does_not_leave_the_feedforward_winch_slack() {
    let mut spec = fixture_spec("truck-follow-aware");
    spec.name = "snap-then-take-up".into();
    spec.base = BaseSpec::Fixed;
    spec.simulation.duration = 40.0;
    spec.vehicle.initial_position = [-4.07, 0.0, 0.0];
    let TetherSpec::Viscoelastic(tether) = &mut spec.tether else { panic!("viscoelastic") };
    tether.initial_length = 10.0;
    let output = flown(spec);
    assert!(output.summary.max_tension > 300.0, "no snap: {} N", output.summary.max_tension);
    let last_slack = output.samples.iter().filter(|s| s.slack).map(|s| s.time).fold(0.0, f64::max);
    assert!(last_slack < 10.0, "slack at {last_slack} s");
    let end = output.samples.last().expect("samples");
    assert!((2.0..=12.0).contains(&end.tension), "tension at the end {} N", end.tension);
}

/// The columns a moving base adds, checked against the base model itself: the base's state
/// and the winch from `BaseMotion` at the sample's time, and the base-relative position and
/// error as the inertial ones turned into the track's axes (lengths kept, and the error's
/// inertial length `|position - reference|`). Exact to ulps of 200-m coordinates (1e-9 m).
/// A fixed base adds none of them.
#[test]
fn a_moving_base_records_its_columns() {
    let mut spec = fixture_spec("truck-follow-paper");
    spec.simulation.duration = 40.0;
    let scenario = validated(spec);
    let output = run(&scenario).expect("runs");
    let base = &scenario.config.plant.base;
    let offset = scenario.config.plant.tether.as_ref().expect("tethered").anchor;
    let extra = &output.extra_columns;
    let column = |name: &str| -> Vec<f64> {
        extra.column(name).unwrap_or_else(|| panic!("no {name}")).collect()
    };
    let vector = |prefix: &str, names: [&str; 3]| -> Vec<DVec3> {
        let [x, y, z] = names.map(|n| column(&format!("{prefix}{n}")));
        (0..x.len()).map(|i| DVec3::new(x[i], y[i], z[i])).collect()
    };
    let (base_p, base_v) = (vector("base_", ["x", "y", "z"]), vector("base_", ["vx", "vy", "vz"]));
    let winch = vector("winch_", ["x", "y", "z"]);
    let (rel, rel_error) = (vector("rel_", ["x", "y", "z"]), vector("rel_error_", ["x", "y", "z"]));
    assert_eq!(base_p.len(), output.samples.len());
    let mut worst: f64 = 0.0;
    for (i, s) in output.samples.iter().enumerate() {
        let state = base.state_at(s.time);
        worst = worst
            .max((base_p[i] - state.position).length())
            .max((base_v[i] - state.velocity).length())
            .max((winch[i] - base.point_at(s.time, offset).position).length())
            .max((rel[i].length() - (s.position - state.position).length()).abs())
            .max((rel_error[i].length() - (s.position - s.reference).length()).abs());
    }
    assert!(worst < 1e-9, "columns off by {worst:e}");
    assert!(base_v.iter().any(|v| v.length() > 9.9), "the truck reaches 10 m/s by 40 s");
    let fixed = run(&validated(fixture_spec("paper-tethered"))).expect("runs");
    assert!(fixed.extra_columns.names().iter().all(|n| !n.starts_with("base_")));
}
