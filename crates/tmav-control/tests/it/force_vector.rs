//! The force-vector law against independent facts: unsaturated, thrust plus tether force is
//! exactly the designed force, whatever the tether pulls; its integral removes a constant
//! unmodelled force that leaves the PD law with the analytic offset `F/(m k)`; anti-windup
//! freezes the integral while saturation persists; and no input breaks the bounds.

use glam::DVec3;
use proptest::prelude::*;
use tmav_control::*;

const MASS: f64 = 2.132;
const GRAVITY: f64 = 9.796;

fn paper_gains() -> PositionGains {
    PositionGains { k1: 6.29, k2: 3.91, k3: 2.78, k4: 2.61 }
}

fn paper_limits() -> PositionLimits {
    PositionLimits { thrust_min: 2.0, thrust_max: 40.0, tilt_max: 30f64.to_radians() }
}

fn controller(integral: IntegralAction) -> ForceVectorController {
    ForceVectorController::new(ForceVectorConfig {
        mass: MASS,
        gravity: GRAVITY,
        gains: paper_gains(),
        limits: paper_limits(),
        integral,
        radial_speed_limit: None,
    })
    .expect("valid configuration")
}

fn feedback(position: DVec3, velocity: DVec3, tether_force: DVec3) -> ForceVectorFeedback {
    ForceVectorFeedback { position, velocity, tether_force, away_from_anchor: DVec3::ZERO }
}

/// Unsaturated, `f n + F_t = m (a_PD + g e_z)`: the tether force is cancelled in all three
/// axes, so the vehicle feels exactly the free-flight PD force. Tolerance 1e-12 N: the
/// allocation normalises and multiplies back a ~25 N vector (a few ulps of 25 N).
#[test]
fn compensation_cancels_a_constant_tether_force_exactly() {
    let law = controller(IntegralAction::None);
    let reference = DVec3::new(4.24, 4.24, 8.0);
    for (position, velocity, tether) in [
        (DVec3::new(4.0, 4.5, 7.8), DVec3::new(0.1, -0.2, 0.05), DVec3::new(-2.1, -2.1, -4.0)),
        (DVec3::new(4.24, 4.24, 8.0), DVec3::ZERO, DVec3::new(-2.12, -2.12, -4.0)),
        (DVec3::new(4.5, 4.0, 8.3), DVec3::new(-0.3, 0.1, 0.0), DVec3::new(-0.9, -0.9, -1.7)),
    ] {
        let free = law.command(&feedback(position, velocity, DVec3::ZERO), reference, DVec3::ZERO);
        let tethered = law.command(&feedback(position, velocity, tether), reference, DVec3::ZERO);
        assert!(!tethered.horizontal && tethered.vertical == VerticalSaturation::None);
        let designed = (law.desired_acceleration(
            &feedback(position, velocity, tether),
            reference,
            DVec3::ZERO,
        ) + DVec3::new(0.0, 0.0, GRAVITY))
            * MASS;
        let felt = tethered.normal * tethered.thrust + tether;
        assert!((felt - designed).length() < 1e-12, "{felt} vs {designed}");
        assert!((felt - free.normal * free.thrust).length() < 1e-12);
    }
}

/// Simulates a point mass under the law (ideal attitude, zero-order hold, exact integration
/// of the constant acceleration over each step) with a constant force `unmodelled` the law
/// does not know about, and returns the final position error.
fn settle(integral: IntegralAction, unmodelled: DVec3, seconds: f64) -> DVec3 {
    let law = controller(integral);
    let dt = 0.002;
    let reference = DVec3::new(1.0, -2.0, 8.0);
    let (mut position, mut velocity, mut state) = (reference, DVec3::ZERO, DVec3::ZERO);
    for _ in 0..(seconds / dt).round() as usize {
        let fb = feedback(position, velocity, DVec3::ZERO);
        let command = law.command(&fb, reference, state);
        state = law.integral_after(state, &fb, reference, &command, dt);
        let acceleration =
            (command.normal * command.thrust + unmodelled) / MASS - DVec3::new(0.0, 0.0, GRAVITY);
        position += velocity * dt + acceleration * (0.5 * dt * dt);
        velocity += acceleration * dt;
    }
    position - reference
}

/// A constant unmodelled force `F` leaves the PD law with the steady offset `F/(m k)` per
/// axis (`k = k3` horizontally, `k1` vertically): the equilibrium of the PD balance, which the
/// sampled loop shares. After 60 s the transient (decay rate `zeta wn` >= 1.3/s) is below
/// 1e-30, so 1e-9 m is rounding. The integral term (poles of `s^3 + k4 s^2 + k3 s + ki`, the
/// slowest near -0.68/s for ki = 1) removes it: after 60 s the error is below 1e-9 m too.
#[test]
fn integral_removes_a_constant_offset_the_pd_law_keeps() {
    let unmodelled = DVec3::new(0.8, -0.5, 1.2);
    let offset = settle(IntegralAction::None, unmodelled, 60.0);
    let g = paper_gains();
    let analytic = DVec3::new(
        unmodelled.x / (MASS * g.k3),
        unmodelled.y / (MASS * g.k3),
        unmodelled.z / (MASS * g.k1),
    );
    assert!((offset - analytic).length() < 1e-9, "{offset} vs {analytic}");
    let integral = IntegralAction::Conditional {
        height_gain: 2.0,
        horizontal_gain: 1.0,
        max_acceleration: 3.0,
    };
    let removed = settle(integral, unmodelled, 60.0);
    assert!(removed.length() < 1e-9, "{removed}");
}

/// While the horizontal force is saturated towards a far reference, the error only pushes
/// deeper into saturation, so conditional integration must leave the horizontal integral
/// exactly where it was (zero) instead of winding up; the vertical channel, unsaturated,
/// keeps integrating.
#[test]
fn anti_windup_freezes_the_integral_in_a_saturated_channel() {
    let integral = IntegralAction::Conditional {
        height_gain: 2.0,
        horizontal_gain: 1.0,
        max_acceleration: 3.0,
    };
    let law = controller(integral);
    let reference = DVec3::new(50.0, 0.0, 8.0);
    let fb = feedback(DVec3::new(0.0, 0.0, 7.9), DVec3::ZERO, DVec3::ZERO);
    let mut state = DVec3::ZERO;
    for _ in 0..1000 {
        let command = law.command(&fb, reference, state);
        assert!(command.horizontal);
        state = law.integral_after(state, &fb, reference, &command, 0.002);
    }
    assert_eq!((state.x, state.y), (0.0, 0.0));
    assert!((state.z - (-0.1 * 2.0)).abs() < 1e-9, "{}", state.z);
}

/// The integral's authority is bounded: whatever the error, `|k_i I| <= max_acceleration`.
#[test]
fn integral_authority_is_bounded() {
    let integral = IntegralAction::Conditional {
        height_gain: 2.0,
        horizontal_gain: 1.0,
        max_acceleration: 0.5,
    };
    let law = controller(integral);
    let reference = DVec3::new(0.3, 0.0, 8.0);
    let fb = feedback(DVec3::new(0.0, 0.2, 7.5), DVec3::ZERO, DVec3::ZERO);
    let mut state = DVec3::ZERO;
    for _ in 0..100_000 {
        let command = law.command(&fb, reference, state);
        state = law.integral_after(state, &fb, reference, &command, 0.002);
    }
    let authority = law.integral_gains() * state;
    assert!(authority.abs().max_element() <= 0.5 + 1e-12, "{authority}");
    assert!((authority.abs().max_element() - 0.5).abs() < 1e-12);
}

/// Bad integral parameters are refused, naming the parameter.
#[test]
fn bad_integral_parameters_are_refused() {
    let config = ForceVectorConfig {
        mass: MASS,
        gravity: GRAVITY,
        gains: paper_gains(),
        limits: paper_limits(),
        integral: IntegralAction::Conditional {
            height_gain: -1.0,
            horizontal_gain: 1.0,
            max_acceleration: 1.0,
        },
        radial_speed_limit: None,
    };
    let error = ForceVectorController::new(config).unwrap_err();
    assert!(error.to_string().contains("integral.height_gain"), "{error}");
    let config = ForceVectorConfig {
        integral: IntegralAction::Conditional {
            height_gain: 1.0,
            horizontal_gain: 1.0,
            max_acceleration: 0.0,
        },
        ..config
    };
    assert!(
        ForceVectorController::new(config).unwrap_err().to_string().contains("max_acceleration")
    );
}

fn limits_strategy() -> impl Strategy<Value = PositionLimits> {
    (0.1f64..10.0, 1.0f64..100.0, 1.0f64..89.0).prop_map(|(thrust_min, span, tilt_deg)| {
        PositionLimits {
            thrust_min,
            thrust_max: thrust_min + span,
            tilt_max: tilt_deg.to_radians(),
        }
    })
}

fn vector(range: f64) -> impl Strategy<Value = DVec3> {
    (-range..range, -range..range, -range..range).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn assert_bounds(thrust: f64, normal: DVec3, limits: &PositionLimits) -> Result<(), TestCaseError> {
    prop_assert!(thrust.is_finite() && normal.is_finite());
    prop_assert!(thrust >= limits.thrust_min && thrust <= limits.thrust_max, "thrust {thrust}");
    prop_assert!((normal.length() - 1.0).abs() < 1e-12, "|n| = {}", normal.length());
    // nz >= cos(phi_max): 1e-12 covers the rounding of normalising.
    prop_assert!(
        normal.z >= limits.tilt_max.cos() - 1e-12,
        "nz {} < cos {}",
        normal.z,
        limits.tilt_max.cos()
    );
    Ok(())
}

proptest! {
    /// The saturation guarantees of the paper's law carry over: for any state, tether force,
    /// integral, radial speed limit and limits, `fmin <= f <= fmax`, `|n| = 1`, tilt
    /// `<= phi_max`.
    #[test]
    fn force_vector_law_keeps_thrust_and_tilt_bounds(
        limits in limits_strategy(),
        position in vector(1e3),
        velocity in vector(1e2),
        tether in vector(1e3),
        integral in vector(1e3),
        reference in vector(1e2),
        ki in (0.0f64..10.0, 0.0f64..10.0, 0.01f64..100.0),
        radial_speed_limit in proptest::option::of(0.01f64..100.0),
        away in vector(1.0),
    ) {
        let away_from_anchor = away.normalize_or_zero();
        let law = ForceVectorController::new(ForceVectorConfig {
            mass: MASS,
            gravity: GRAVITY,
            gains: paper_gains(),
            limits,
            integral: IntegralAction::Conditional { height_gain: ki.0, horizontal_gain: ki.1, max_acceleration: ki.2 },
            radial_speed_limit,
        }).expect("valid");
        let fb = ForceVectorFeedback { position, velocity, tether_force: tether, away_from_anchor };
        let command = law.command(&fb, reference, integral);
        assert_bounds(command.thrust, command.normal, &limits)?;
        // The integral state after a step stays within its authority bound.
        let next = law.integral_after(integral, &fb, reference, &command, 0.002);
        let authority = law.integral_gains() * next;
        prop_assert!(authority.abs().max_element() <= ki.2 * (1.0 + 1e-12));
    }

    /// The allocation realises any force inside the bounds exactly and flags any force
    /// outside them; tolerance 1e-9 relative to the force's size (normalise, multiply back).
    #[test]
    fn allocation_is_exact_inside_the_bounds(limits in limits_strategy(), desired in vector(200.0)) {
        let a = allocate_force(desired, &limits);
        assert_bounds(a.thrust, a.normal, &limits)?;
        let tilt_ok = desired.z > 0.0 && desired.truncate().length() <= desired.z * limits.tilt_max.tan();
        let inside = tilt_ok
            && desired.length() >= limits.thrust_min
            && desired.length() <= limits.thrust_max
            && desired.z >= limits.thrust_min * limits.tilt_max.cos();
        if inside {
            prop_assert!((a.normal * a.thrust - desired).length() <= 1e-9 * desired.length().max(1.0));
            prop_assert!(!a.horizontal && a.vertical == VerticalSaturation::None);
        } else {
            prop_assert!(a.horizontal || a.vertical != VerticalSaturation::None);
        }
    }
}
