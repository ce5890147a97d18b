//! The feedforward winch law against closed forms: slack is taken up in the number of steps
//! the geometric recursion predicts; on a spring tether moving at constant speed the P law
//! holds the tension exactly, keeps the analytic offset `-b/kp` under a feedforward bias `b`
//! and the PI law removes it; the spring assist gives the tension it is designed to; and no
//! input breaks the winch's limits.

use proptest::prelude::*;
use tmav_control::*;

const DT: f64 = 0.002;

fn config(
    integral_gain: f64,
    limits: WinchLimits,
    radial_assist: RadialAssist,
) -> FeedforwardTensionConfig {
    FeedforwardTensionConfig {
        setpoint: 5.0,
        proportional_gain: 0.01,
        integral_gain,
        slack_gain: 1.5,
        slack_threshold: 0.5,
        min_length: 1.0,
        radial_assist,
        tension_model: TensionModel::Stiff,
        limits,
    }
}

const UNLIMITED: WinchLimits =
    WinchLimits { max_speed: f64::INFINITY, max_acceleration: f64::INFINITY, time_constant: 0.0 };

fn law(integral_gain: f64, limits: WinchLimits) -> FeedforwardTensionController {
    FeedforwardTensionController::new(config(integral_gain, limits, RadialAssist::None))
        .expect("valid")
}

/// A slack tether (no tension) of deployed length `length` to a vehicle at rest at `distance`.
fn at_rest_slack(distance: f64, length: f64) -> WinchFeedback {
    WinchFeedback {
        tension: 0.0,
        distance,
        rise: 0.0,
        distance_rate: 0.0,
        deployed_length: length,
        reference_distance: distance,
    }
}

/// The real-valued step count of the slack take-up recursion below from slack `s0`, checked
/// to be away from an integer (so that rounding cannot move its ceiling).
fn take_up_steps(law: &FeedforwardTensionController, s0: f64) -> f64 {
    let c = law.config();
    let offset = c.proportional_gain * c.setpoint / c.slack_gain;
    let real_steps = (offset / (s0 + offset)).ln() / (1.0 - c.slack_gain * DT).ln();
    assert!(
        (real_steps - real_steps.round()).abs() > 1e-3,
        "choose other parameters: {real_steps}"
    );
    real_steps
}

/// A vehicle at rest at distance `d` with slack `s0 = L - d`: while slack the law reels in
/// at `ks s + kp T*`, so `s_k = (s0 + c)(1 - ks dt)^k - c` with `c = kp T*/ks`, and the tether
/// is first taut at `k* = ceil(ln(c/(s0 + c)) / ln(1 - ks dt))`. The parameters keep `k*`'s
/// real value away from an integer, so rounding cannot move the count; the closing speed
/// at contact is then between `kp T*` and `kp T* + ks |s_{k*-1}|`.
#[test]
fn slack_is_taken_up_in_the_predicted_number_of_steps() {
    let law = law(0.0, UNLIMITED);
    let c = law.config();
    let (distance, mut length) = (9.0, 10.0);
    let real_steps = take_up_steps(&law, length - distance);
    let mut state = FeedforwardTensionState::default();
    let mut steps = 0;
    let mut last_speed = 0.0;
    while length > distance {
        let feedback = at_rest_slack(distance, length);
        let command = law.command(&feedback, &state, DT);
        assert!(command.slack && !command.limited);
        state = law.state_after(&state, &feedback, &command, DT);
        length -= command.reel_in_speed * DT;
        last_speed = command.reel_in_speed;
        steps += 1;
        assert!(steps < 100_000);
    }
    assert_eq!(steps, real_steps.ceil() as usize);
    let closing_floor = c.proportional_gain * c.setpoint;
    assert!(
        last_speed >= closing_floor && last_speed < closing_floor + c.slack_gain * 0.01,
        "{last_speed}"
    );
}

/// A snap winds the integral up to pay out (here 500 N s, 10 m/s at `ki` = 0.02). Once the
/// tether is slack the integral keeps no pay-out, so after the first slack step (which still
/// pays out with it) the slack is taken up exactly as without an integral: the recursion of
/// the test above, from the slack that step left, gives the count. A frozen integral would
/// instead hold the slack at `(ki I - kp T*) / ks` = 6.6 m for good.
#[test]
fn a_snap_s_wound_up_integral_does_not_keep_the_tether_slack() {
    let law = law(0.02, UNLIMITED);
    let (distance, mut length) = (9.0, 10.0);
    let mut state = FeedforwardTensionState {
        tension_error_integral: 500.0,
        ..FeedforwardTensionState::default()
    };
    let first = law.command(&at_rest_slack(distance, length), &state, DT);
    assert!(first.slack && first.reel_in_speed < 0.0, "the wound-up integral pays out once");
    state = law.state_after(&state, &at_rest_slack(distance, length), &first, DT);
    length -= first.reel_in_speed * DT;
    assert_eq!(state.tension_error_integral, 0.0);
    let real_steps = take_up_steps(&law, length - distance);
    let mut steps = 0;
    while length > distance {
        let feedback = at_rest_slack(distance, length);
        let command = law.command(&feedback, &state, DT);
        assert!(command.slack && command.reel_in_speed > 0.0);
        state = law.state_after(&state, &feedback, &command, DT);
        assert_eq!(state.tension_error_integral, 0.0);
        length -= command.reel_in_speed * DT;
        steps += 1;
        assert!(steps < 100_000, "the tether stays slack");
    }
    assert_eq!(steps, real_steps.ceil() as usize);
}

/// Runs the law on a linear spring tether `T = k (d - L)` whose far end moves away at
/// constant speed `v`, with the feedforward measured as `v + bias`; returns the tension
/// after `steps` steps, started at `T*`.
fn spring_tether_tension(
    law: &FeedforwardTensionController,
    speed: f64,
    bias: f64,
    steps: usize,
) -> f64 {
    let stiffness = 1000.0;
    let mut distance = 10.0;
    let mut length = distance - law.config().setpoint / stiffness;
    let mut state =
        FeedforwardTensionState { previous_reel_out_speed: speed, ..Default::default() };
    let mut tension = stiffness * (distance - length);
    for _ in 0..steps {
        let feedback = WinchFeedback {
            tension,
            distance,
            rise: 0.0,
            distance_rate: speed + bias,
            deployed_length: length,
            reference_distance: 10.0,
        };
        let command = law.command(&feedback, &state, DT);
        state = law.state_after(&state, &feedback, &command, DT);
        distance += speed * DT;
        length -= command.reel_in_speed * DT;
        tension = stiffness * (distance - length);
    }
    tension
}

/// With exact feedforward the stretch never changes, so the tension stays at `T*`; only the
/// rounding of `d` and `L` (~1e-15 of 10 m, times k = 1000 N/m, over 5000 additions) moves
/// it: 1e-9 N. The paper's law on the same tether would settle at `T* + v/kp` = 25 N.
#[test]
fn feedforward_holds_the_tension_while_the_vehicle_moves_radially() {
    let tension = spring_tether_tension(&law(0.0, UNLIMITED), 0.2, 0.0, 5000);
    assert!((tension - 5.0).abs() < 1e-9, "{tension}");
}

/// A feedforward bias `b` (a mis-measured `d_dot`) leaves the P law at the fixed point of
/// `T_{k+1} = T_k - k dt (b + kp (T_k - T*))`, `T* - b/kp`; the recursion contracts by
/// `1 - k kp dt = 0.98` per step, so after 20000 steps it is there to rounding (1e-9 N).
/// The PI law's integrator removes the offset (poles well inside the unit circle for
/// ki = 0.02: 1e-6 N after 20000 steps, 40 s).
#[test]
fn integral_removes_the_tension_offset_of_a_biased_feedforward() {
    let bias = 0.01;
    let p = spring_tether_tension(&law(0.0, UNLIMITED), 0.2, bias, 20_000);
    assert!((p - (5.0 - bias / 0.01)).abs() < 1e-9, "{p}");
    let pi = spring_tether_tension(&law(0.02, UNLIMITED), 0.2, bias, 20_000);
    assert!((pi - 5.0).abs() < 1e-6, "{pi}");
}

/// When the vehicle runs away faster than the winch can reel out, the tension rises above
/// target and the command sits at the speed limit: integrating would only push further into
/// the limit, so the integral must stay exactly zero.
#[test]
fn integral_does_not_wind_up_against_the_speed_limit() {
    let limits =
        WinchLimits { max_speed: 0.5, max_acceleration: f64::INFINITY, time_constant: 0.0 };
    let law = law(0.05, limits);
    let mut state = FeedforwardTensionState::default();
    for tension in [6.0, 8.0, 12.0, 20.0] {
        let feedback = WinchFeedback {
            tension,
            distance: 10.0,
            rise: 0.0,
            distance_rate: 2.0,
            deployed_length: 9.99,
            reference_distance: 10.0,
        };
        let command = law.command(&feedback, &state, DT);
        assert!(command.limited && (command.reel_in_speed + 0.5).abs() < 1e-15);
        state = law.state_after(&state, &feedback, &command, DT);
        assert_eq!(state.tension_error_integral, 0.0);
    }
}

/// A vehicle resting at the anchor: the law reels the slack in down to `L_min` and stops
/// there (within one step of the slowest reel-in, `kp T* dt`), instead of reeling in the
/// whole tether.
#[test]
fn law_never_reels_in_below_the_minimum_length() {
    let law = law(0.0, UNLIMITED);
    let mut length = 10.0;
    let mut state = FeedforwardTensionState::default();
    for _ in 0..50_000 {
        let feedback = WinchFeedback {
            tension: 0.0,
            distance: 0.0,
            rise: 0.0,
            distance_rate: 0.0,
            deployed_length: length,
            reference_distance: 10.0,
        };
        let command = law.command(&feedback, &state, DT);
        state = law.state_after(&state, &feedback, &command, DT);
        length -= command.reel_in_speed * DT;
    }
    let floor = law.config().min_length;
    assert!(length >= floor - 0.05 * DT - 1e-12 && length <= floor, "{length}");
}

/// The spring assist asks for `T*` at the reference distance at rest, moves by
/// `stiffness * (d - d_ref) + damping * d_dot`, and is clamped to its bounds.
#[test]
fn spring_assist_gives_its_designed_tension() {
    let assist =
        RadialAssist::Spring { stiffness: 20.0, damping: 8.0, tension_min: 1.5, tension_max: 12.0 };
    let law = FeedforwardTensionController::new(config(0.0, UNLIMITED, assist)).expect("valid");
    let at = |distance: f64, distance_rate: f64| {
        law.tension_target(&WinchFeedback {
            tension: 5.0,
            distance,
            rise: 0.0,
            distance_rate,
            deployed_length: 10.0,
            reference_distance: 10.0,
        })
    };
    assert!((at(10.0, 0.0) - 5.0).abs() < 1e-15);
    assert!((at(10.1, 0.05) - (5.0 + 2.0 + 0.4)).abs() < 1e-12);
    assert!((at(9.9, -0.1) - (5.0 - 2.0 - 0.8)).abs() < 1e-12);
    assert_eq!(at(11.0, 0.0), 12.0);
    assert_eq!(at(9.0, 0.0), 1.5);
    let bad =
        RadialAssist::Spring { stiffness: 20.0, damping: 8.0, tension_min: 6.0, tension_max: 12.0 };
    let error = FeedforwardTensionController::new(config(0.0, UNLIMITED, bad)).unwrap_err();
    assert!(error.to_string().contains("tension_min must not exceed setpoint"), "{error}");
}

proptest! {
    /// Whatever it measures (and however the lead amplifies a jump of `d_dot`), with either
    /// tension model, the law's command stays within the speed limit and within `a dt` of its
    /// previous command (tolerance 1e-12 m/s for the rounding of `prev ± a dt`).
    #[test]
    fn winch_law_respects_the_winch_limits(
        max_speed in 0.1f64..10.0,
        max_acceleration in 0.1f64..100.0,
        previous_fraction in -1.0f64..=1.0,
        integral in -1e3f64..1e3,
        tension in -50.0f64..500.0,
        distance in 0.0f64..100.0,
        distance_rate in -50.0f64..50.0,
        deployed_length in 0.0f64..100.0,
        integral_gain in 0.0f64..1.0,
        time_constant in 0.0f64..0.2,
        previous_distance_rate in -50.0f64..50.0,
        hanging in proptest::option::of((0.01f64..5.0, 1e2f64..1e6, 0.1f64..20.0, 0.1f64..500.0)),
        hanging_feedback_limits in (1e-4f64..1.0, 0.0f64..0.1),
        filtered_tension in proptest::option::of(-50.0f64..500.0),
        rise_fraction in -1.0f64..=1.0,
    ) {
        let limits = WinchLimits { max_speed, max_acceleration, time_constant };
        let assist = RadialAssist::Spring { stiffness: 20.0, damping: 8.0, tension_min: 1.0, tension_max: 14.0 };
        // Either tension model: the hanging one over any tether, gains and geometry (the
        // attachment anywhere from below the anchor to straight above it).
        let tension_model = hanging.map_or(TensionModel::Stiff, |(w, ea, length_gain, tension_bandwidth)| {
            TensionModel::Hanging {
                tether: HangingTether::new(w, ea).expect("valid"),
                length_gain,
                tension_bandwidth,
                max_feedback_gain: hanging_feedback_limits.0,
                filter_time_constant: hanging_feedback_limits.1,
            }
        });
        let rise = rise_fraction * distance;
        let law = FeedforwardTensionController::new(FeedforwardTensionConfig {
            tension_model,
            ..config(integral_gain, limits, assist)
        })
        .expect("valid");
        let state = FeedforwardTensionState {
            tension_error_integral: integral,
            previous_reel_out_speed: previous_fraction * max_speed,
            previous_distance_rate: Some(previous_distance_rate),
            filtered_tension,
        };
        let feedback = WinchFeedback { tension, distance, rise, distance_rate, deployed_length, reference_distance: 10.0 };
        let command = law.command(&feedback, &state, DT);
        let reel_out = -command.reel_in_speed;
        prop_assert!(reel_out.is_finite());
        prop_assert!(reel_out.abs() <= max_speed);
        prop_assert!((reel_out - state.previous_reel_out_speed).abs() <= max_acceleration * DT + 1e-12);
        prop_assert!(command.tension_target >= 1.0 && command.tension_target <= 14.0);
        let next = law.state_after(&state, &feedback, &command, DT);
        prop_assert!(next.tension_error_integral.is_finite());
    }
}

/// The paper's tether as the hanging model knows it: `mu g` = 0.08 * 9.796 N/m and the
/// static `EA` of the 10 mm section, 11 224 N.
fn hanging_model() -> HangingTether {
    HangingTether::new(0.08 * 9.796, 11_224.0).expect("valid")
}

/// A hanging-model law whose tension feedback is never cut by the bandwidth (1e6/s): at the
/// 6 m span the compliance is ~0.05 m/N, so `kp` = 0.01 m/(s N) stays in force.
fn hanging_law(length_gain: f64) -> Result<FeedforwardTensionController, ControlError> {
    hanging_law_with_bandwidth(length_gain, 1e6)
}

fn hanging_law_with_bandwidth(
    length_gain: f64,
    tension_bandwidth: f64,
) -> Result<FeedforwardTensionController, ControlError> {
    let limits = WinchLimits { max_speed: 1.0, max_acceleration: 100.0, time_constant: 0.0 };
    FeedforwardTensionController::new(FeedforwardTensionConfig {
        tension_model: TensionModel::Hanging {
            tether: hanging_model(),
            length_gain,
            tension_bandwidth,
            max_feedback_gain: f64::INFINITY,
            filter_time_constant: 0.0,
        },
        ..config(0.0, limits, RadialAssist::None)
    })
}

/// The attachment 10 m from the anchor and 8 m above it: a 6 m span (exact in floating
/// point, `sqrt(100 - 64)`), at rest, at deployed length `length`, measuring `tension`.
fn hanging_feedback(tension: f64, length: f64) -> WinchFeedback {
    WinchFeedback {
        tension,
        distance: 10.0,
        rise: 8.0,
        distance_rate: 0.0,
        deployed_length: length,
        reference_distance: 10.0,
    }
}

/// With the hanging model the law reels towards `L_ref`, the length at which the static
/// catenary over the 6 m span and 8 m rise carries the 5 N target at the winch (computed
/// here with the model itself, `deployed_length(6, 8, 5)`): at `L_ref`, on target and at rest
/// the command is exactly zero (every term vanishes); `delta` = 0.05 m short of it the law
/// pays out at `length_gain delta` = 0.1 m/s, and as much too long it reels in at 0.1 m/s
/// (both within the 1 m/s, 100 m/s^2 winch, so unlimited). Tolerance 1e-12 m/s: the rounding
/// of `L_ref - delta` (an ulp of 10 m) times the gain of 2/s.
#[test]
fn hanging_model_reels_towards_the_catenary_length() {
    let law = hanging_law(2.0).expect("valid");
    let reference = hanging_model().deployed_length(6.0, 8.0, 5.0);
    let state = FeedforwardTensionState::default();
    let command = law.command(&hanging_feedback(5.0, reference), &state, DT);
    assert_eq!(command.reel_in_speed, 0.0);
    assert!(!command.limited && !command.slack && command.tension_target == 5.0);
    for delta in [0.05, -0.05] {
        let command = law.command(&hanging_feedback(5.0, reference - delta), &state, DT);
        assert!(!command.limited, "{command:?}");
        assert!((-command.reel_in_speed - 2.0 * delta).abs() < 1e-12, "{delta}: {command:?}");
    }
}

/// A slack tether is longer than `L_ref`, so the hanging model needs no slack take-up: at
/// `L_ref` with 0.2 N measured (below the 0.5 N slack threshold) the law reels in at the
/// tension feedback alone, `kp (T* - T)` = 0.01 * 4.8 = 0.048 m/s, where the stiff law adds
/// `ks (L - d)` = 1.5 (L_ref - 10 m) for the apparent 0.17 m of slack (before the winch's
/// acceleration limit, which cuts that larger command). Tolerance 1e-15 m/s
/// (one product and a sum near 0.05).
#[test]
fn hanging_model_skips_the_slack_take_up() {
    let law = hanging_law(2.0).expect("valid");
    let reference = hanging_model().deployed_length(6.0, 8.0, 5.0);
    let feedback = hanging_feedback(0.2, reference);
    let state = FeedforwardTensionState::default();
    let command = law.command(&feedback, &state, DT);
    assert!(command.slack);
    assert!((command.reel_in_speed - 0.048).abs() < 1e-15, "{command:?}");
    let stiff = FeedforwardTensionController::new(config(
        0.0,
        WinchLimits { max_speed: 1.0, max_acceleration: 100.0, time_constant: 0.0 },
        RadialAssist::None,
    ))
    .expect("valid");
    let stiff = stiff.command(&feedback, &state, DT);
    let take_up = 1.5 * (reference - 10.0);
    assert!((-stiff.unlimited_reel_out_speed - (0.048 + take_up)).abs() < 1e-12, "{stiff:?}");
}

/// A hanging model with a non-positive or non-finite length gain is refused, naming
/// `tension_model.length_gain`.
#[test]
fn hanging_model_needs_a_positive_length_gain() {
    for gain in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let error = hanging_law(gain).expect_err("refused");
        assert!(error.to_string().contains("tension_model.length_gain"), "{gain}: {error}");
    }
}

/// The tension feedback's gain is scheduled on the model's compliance: on a short vertical
/// tether (1 m straight up, where the model's compliance is its elasticity's, `L / EA` at the
/// mean tension) a 1 N error with a 50/s bandwidth pays out at `50 C` m/s, far below the
/// 0.01 m/s the full `kp` would give; on the sagging 10-m tether the full `kp` applies. The
/// expected compliance is the closed form of the vertical case, `d/dT [b / (1 + (T + w b/2)/EA)]`,
/// evaluated independently; tolerance 1e-9 m/s covers the central difference's truncation
/// (its second-order error on this smooth function is ~1e-16 relative).
#[test]
fn hanging_model_schedules_the_tension_gain_on_the_compliance() {
    let law = hanging_law_with_bandwidth(2.0, 50.0).expect("valid");
    let tether = hanging_model();
    let (rise, target) = (1.0, 5.0);
    let vertical = |tension: f64| {
        rise / (1.0 + (tension + 0.5 * tether.weight_per_length * rise) / tether.axial_stiffness)
    };
    let reference = vertical(target);
    let feedback = WinchFeedback {
        tension: target + 1.0,
        distance: rise,
        rise,
        distance_rate: 0.0,
        deployed_length: reference,
        reference_distance: rise,
    };
    let command = law.command(&feedback, &FeedforwardTensionState::default(), DT);
    let compliance = (vertical(target - 0.05) - vertical(target + 0.05)) / 0.1;
    assert!(compliance > 0.0 && 50.0 * compliance < 0.01);
    assert!((-command.reel_in_speed - 50.0 * compliance).abs() < 1e-9, "{command:?}");
    // Sagging: 50/s times ~0.05 m/N is far above kp, which then applies in full.
    let sagging = hanging_feedback(6.0, tether.deployed_length(6.0, 8.0, 5.0));
    let command = law.command(&sagging, &FeedforwardTensionState::default(), DT);
    assert!((-command.reel_in_speed - 0.01).abs() < 1e-12, "{command:?}");
}

/// A non-positive tension bandwidth is refused, naming `tension_model.tension_bandwidth`.
#[test]
fn hanging_model_needs_a_positive_tension_bandwidth() {
    for bandwidth in [0.0, -1.0, f64::NAN] {
        let error = hanging_law_with_bandwidth(2.0, bandwidth).expect_err("refused");
        assert!(error.to_string().contains("tension_model.tension_bandwidth"), "{error}");
    }
}

/// `sqrt(EA mu)` for the paper's tether: `sqrt(11 224 N * 0.08 kg/m)` = 29.966 N s/m, with
/// `mu` recovered from `w / g` (tolerance 1e-12 relative: one square root and a division).
#[test]
fn wave_impedance_is_the_square_root_of_stiffness_times_density() {
    let impedance = hanging_model().wave_impedance(9.796);
    let expected = (11_224.0f64 * 0.08).sqrt();
    assert!((impedance - expected).abs() < 1e-12 * expected, "{impedance} vs {expected}");
}

fn hanging_law_with_feedback_limits(
    proportional_gain: f64,
    max_feedback_gain: f64,
    filter_time_constant: f64,
) -> Result<FeedforwardTensionController, ControlError> {
    let limits = WinchLimits { max_speed: 1.0, max_acceleration: 100.0, time_constant: 0.0 };
    FeedforwardTensionController::new(FeedforwardTensionConfig {
        proportional_gain,
        tension_model: TensionModel::Hanging {
            tether: hanging_model(),
            length_gain: 2.0,
            tension_bandwidth: 1e6,
            max_feedback_gain,
            filter_time_constant,
        },
        ..config(0.0, limits, RadialAssist::None)
    })
}

/// The ceiling on the feedback gain applies whatever the compliance: on the sagging tether
/// (where the bandwidth leaves `kp` = 0.1 m/(s N) in full) a 1 N error at the model's own
/// length pays out `min(kp, max_feedback_gain) * 1 N` and nothing else (tolerance 1e-12 m/s:
/// the length term is `length_gain (L_ref - L)` with `L = L_ref` computed the same way).
#[test]
fn feedback_gain_is_capped_by_the_ceiling() {
    let tether = hanging_model();
    let at_reference = hanging_feedback(6.0, tether.deployed_length(6.0, 8.0, 5.0));
    for (ceiling, expected) in [(f64::INFINITY, 0.1), (0.5 / 29.966, 0.5 / 29.966), (1.0, 0.1)] {
        let law = hanging_law_with_feedback_limits(0.1, ceiling, 0.0).expect("valid");
        let command = law.command(&at_reference, &FeedforwardTensionState::default(), DT);
        assert!(
            (-command.reel_in_speed - expected).abs() < 1e-12,
            "ceiling {ceiling}: {command:?}"
        );
    }
}

/// The filter is the exact discretisation of `tau T_f' = T - T_f` for a measurement held over
/// the step: a step of the measured tension from 5 N to 6 N reaches `1 - exp(-k dt / tau)` of
/// the step after `k` steps (tolerance 1e-12 N: the recursion's rounding over 50 steps). The
/// first step (no filter state yet) and a zero time constant pass the measurement through.
#[test]
fn tension_filter_is_a_first_order_lag() {
    let tau = 0.01;
    let law = hanging_law_with_feedback_limits(0.1, f64::INFINITY, tau).expect("valid");
    let tether = hanging_model();
    let mut feedback = hanging_feedback(5.0, tether.deployed_length(6.0, 8.0, 5.0));
    let first = FeedforwardTensionState::default();
    assert_eq!(law.filtered_tension(&first, &feedback, DT), 5.0);
    let mut state = FeedforwardTensionState { filtered_tension: Some(5.0), ..first };
    feedback.tension = 6.0;
    for k in 1..=50 {
        let command = law.command(&feedback, &state, DT);
        state = law.state_after(&state, &feedback, &command, DT);
        let expected = 5.0 + (1.0 - (-(k as f64) * DT / tau).exp());
        let filtered = state.filtered_tension.expect("set after a step");
        assert!((filtered - expected).abs() < 1e-12, "step {k}: {filtered} vs {expected}");
    }
    let unfiltered = hanging_law_with_feedback_limits(0.1, f64::INFINITY, 0.0).expect("valid");
    assert_eq!(unfiltered.filtered_tension(&state, &feedback, DT), 6.0);
}

/// A ceiling that is not positive and a negative or NaN filter time constant are refused,
/// naming the field.
#[test]
fn hanging_model_feedback_limits_are_checked() {
    for ceiling in [0.0, -1.0, f64::NAN] {
        let error = hanging_law_with_feedback_limits(0.1, ceiling, 0.0).expect_err("refused");
        assert!(error.to_string().contains("tension_model.max_feedback_gain"), "{error}");
    }
    for tau in [-0.01, f64::NAN, f64::INFINITY] {
        let error = hanging_law_with_feedback_limits(0.1, 1.0, tau).expect_err("refused");
        assert!(error.to_string().contains("tension_model.filter_time_constant"), "{error}");
    }
}
