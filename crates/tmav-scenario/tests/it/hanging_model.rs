//! The winch law's static tether model ([`HangingTether`]) against two independent references
//! of the same physics: the crate `tmav-tether`'s closed-form elastic catenary
//! ([`ElasticCatenary`], the continuum) and the lumped-mass plant itself, settled to its exact
//! discrete equilibrium ([`settle`]). At the model's deployed length `L_ref` for a winch-end
//! tension `T`, both must carry `T` at the winch and `T + w rise` at the vehicle: that is what
//! lets the `hanging` tension model regulate the plant's tension through its length.

use glam::DVec3;
use tmav_control::HangingTether;
use tmav_tether::TetherMaterial;
use tmav_tether::lumped::{
    AirVelocity, DragCoefficients, ElasticCatenary, IntegrationSettings, LumpedConfig,
    LumpedParams, LumpedState, StaticSettings, WinchDrive, output, settle,
};

const GRAVITY: f64 = 9.796;
/// kg/m.
const LINEAR_DENSITY: f64 = 0.08;
/// The paper's material: diameter, E1 (parallel), E2 (series), viscosity.
const DIAMETER: f64 = 0.01;
const E1: f64 = 194e6;
const E2: f64 = 543e6;
const VISCOSITY: f64 = 96e6;
/// The top point: 6 m out, 8 m up.
const SPAN: f64 = 6.0;
const RISE: f64 = 8.0;

fn weight_per_length() -> f64 {
    LINEAR_DENSITY * GRAVITY
}

/// `EA` at rest from the material, by hand: the two springs in series on the section
/// `q = pi d^2 / 4`.
fn static_stiffness() -> f64 {
    let q = std::f64::consts::PI * DIAMETER * DIAMETER / 4.0;
    q * E1 * E2 / (E1 + E2)
}

fn model() -> HangingTether {
    HangingTether::new(weight_per_length(), static_stiffness()).expect("valid")
}

/// A lumped tether of `segments` segments and deployed length `length`, anchored at the
/// origin on the ground; no drag (irrelevant at rest) and no ground friction (the model's
/// ground is frictionless, and so is the static solver's).
fn lumped(segments: usize, length: f64) -> LumpedParams {
    let params = LumpedParams::new(LumpedConfig {
        material: TetherMaterial::new(DIAMETER, E1, E2, VISCOSITY).expect("material"),
        linear_density: LINEAR_DENSITY,
        segments,
        deployed_length: length,
        anchor: DVec3::ZERO,
        gravity: GRAVITY,
        drag: DragCoefficients { normal: 0.0, tangential: 0.0, air_density: 0.0 },
        ground_friction: 0.0,
        winch: WinchDrive { max_speed: 1.0, time_constant: 0.0, min_length: 0.5, max_length: 60.0 },
        max_strain: 0.05,
        integration: IntegrationSettings {
            spectral_radius: 0.8,
            max_iterations: 40,
            tension_tolerance: 1e-6,
        },
    })
    .expect("valid lumped tether");
    // The model's EA is the plant's static rigidity.
    assert!((params.static_rigidity() - static_stiffness()).abs() < 1e-9 * static_stiffness());
    params
}

/// The settled lumped tether of `segments` segments at the model's `L_ref` for the winch-end
/// tension `tension`, top at (SPAN, 0, RISE): its winch-end and vehicle-end tensions (as the
/// scenario's sensors read them, [`output`]) and the number of interior nodes on the ground.
fn settled(segments: usize, tension: f64) -> (f64, f64, usize) {
    let length = model().deployed_length(SPAN, RISE, tension);
    let params = lumped(segments, length);
    let top = DVec3::new(SPAN, 0.0, RISE);
    let mut state = LumpedState::straight(&params, top, DVec3::ZERO).expect("in reach");
    let settings = StaticSettings { force_tolerance: 1e-9, max_iterations: 20_000 };
    let report = settle(&params, &mut state, settings).expect("static equilibrium");
    assert!(report.residual <= 1e-9, "{report:?}");
    let out = output(&params, &state, AirVelocity::Uniform(DVec3::ZERO));
    let n = state.segment_count();
    let grounded = state.positions()[1..n].iter().filter(|p| p.z <= 0.0).count();
    (out.tension_winch, out.tension_vehicle, grounded)
}

/// Against the closed-form elastic catenary (tmav-tether's, with touchdown on a frictionless
/// ground, written independently of the controller's model), at `L_ref` for 5 N (suspended),
/// 1 N and 0.3 N (part lying on the ground): the winch-end and vehicle-end tensions agree
/// within `w rise T_top / EA` (6.3e-3 N at 5 N). That is the size of what the model
/// simplifies: it takes the stretch at the mean of the end tensions and lets the tension rise
/// by `w` per metre of height, where the elastic tether's rises by `w / (1 + T/EA)`.
/// Measured: winch +8.7e-4, +6.1e-4, +5.3e-4 N; vehicle -3.7e-3, -1.7e-3, -1.4e-3 N.
#[test]
fn model_length_matches_the_elastic_catenary() {
    let w = weight_per_length();
    let ea = static_stiffness();
    for (tension, grounded) in [(5.0, false), (1.0, true), (0.3, true)] {
        let length = model().deployed_length(SPAN, RISE, tension);
        let exact = ElasticCatenary::new(length, w, ea)
            .expect("catenary")
            .solve(SPAN, RISE)
            .expect("solution");
        assert_eq!(exact.grounded_length() > 0.0, grounded, "{tension} N");
        let top = model().vehicle_tension(tension, RISE);
        let tolerance = w * RISE * top / ea;
        let (winch_error, top_error) =
            (exact.anchor_tension() - tension, exact.top_tension() - top);
        assert!(winch_error.abs() < tolerance, "{tension} N: winch off by {winch_error} N");
        assert!(top_error.abs() < tolerance, "{tension} N: vehicle off by {top_error} N");
    }
}

/// The plant at the model's `L_ref` for 5 N, top at (6, 0, 8), the whole tether suspended:
/// settled at 40 segments it carries 5 N at the winch and `5 + 8 w` at the vehicle.
/// Measured errors (lumped minus model): 20 segments winch -1.33e-2 N, vehicle -1.58e-2 N;
/// 40 segments winch -2.68e-3 N, vehicle -6.70e-3 N (80: -1.8e-5, -4.4e-3; 160: +6.5e-4,
/// -3.9e-3). The discrete error is second order in the segment length (the winch error
/// falls fivefold from 20 to 40, asserted at least threefold); what remains at large N is the
/// model's own error against the continuum (+8.7e-4 N and -3.7e-3 N, see
/// [`model_length_matches_the_elastic_catenary`]). Tolerances at 40 segments: 8e-3 N at the
/// winch and 1.5e-2 N at the vehicle, about 3 and 2 times the measured errors.
#[test]
fn settled_lumped_tether_carries_the_model_tension() {
    let tension = 5.0;
    let top = model().vehicle_tension(tension, RISE);
    assert!((top - (5.0 + weight_per_length() * 8.0)).abs() < 1e-12);
    let (winch_20, _, _) = settled(20, tension);
    let (winch, vehicle, grounded) = settled(40, tension);
    assert_eq!(grounded, 0, "suspended");
    assert!((winch - tension).abs() < 8e-3, "winch {winch} N vs {tension} N");
    assert!((vehicle - top).abs() < 1.5e-2, "vehicle {vehicle} N vs {top} N");
    assert!(
        (winch - tension).abs() * 3.0 < (winch_20 - tension).abs(),
        "second order: {} N at 20 segments, {} N at 40",
        winch_20 - tension,
        winch - tension
    );
}

/// The same at 0.3 N, where the model has 4.55 m of the tether lying on the ground (a
/// catenary of parameter `c = T/w` rises 8 m over `c acosh(1 + 8/c)` = 1.45 m of the 6 m
/// span): the settled plant lays the same length down (interior grounded nodes within one
/// of the model's lying unstretched length over the segment length) and carries 0.3 N at the
/// winch, `0.3 + 8 w` at the vehicle. With touchdown the discrete error is first order (the
/// touchdown point falls between nodes, and the error changes sign with N): measured at 20
/// segments winch -2.24e-2 N, vehicle -6.51e-2 N; at 40 winch -4.02e-3 N, vehicle -1.37e-2 N.
/// Tolerances at 40: 1.5e-2 N at the winch (2 l/L of the tension, the touchdown bound the
/// lumped model's own convergence test observes) and 3e-2 N at the vehicle (twice the
/// measured error).
#[test]
fn settled_lumped_tether_lies_on_the_ground_at_low_tension() {
    let tension = 0.3;
    let segments = 40;
    let w = weight_per_length();
    let c = tension / w;
    let u = (1.0 + RISE / c).acosh();
    let lying = SPAN - c * u;
    assert!(lying > 4.0, "the model's shape touches down: {lying} m lie on the ground");
    let length = model().deployed_length(SPAN, RISE, tension);
    let segment = length / segments as f64;
    let lying_nodes = lying / (1.0 + tension / static_stiffness()) / segment;
    let (winch, vehicle, grounded) = settled(segments, tension);
    assert!(
        (grounded as f64 - lying_nodes).abs() <= 1.0,
        "{grounded} nodes on the ground, the model lays {lying_nodes} segments' length"
    );
    let top = model().vehicle_tension(tension, RISE);
    assert!((winch - tension).abs() < 1.5e-2, "winch {winch} N vs {tension} N");
    assert!((vehicle - top).abs() < 3e-2, "vehicle {vehicle} N vs {top} N");
}
