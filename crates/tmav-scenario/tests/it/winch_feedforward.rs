//! The feedforward winch law on the paper's viscoelastic tether, with the far end moving
//! radially: at constant speed the tension stays at its set point, where the paper's
//! proportional law settles at the analytic `T* + v/kp` (its type-1 loop has a ramp error);
//! the integral removes what a softening tether leaves; and the lead cancels a lagging
//! winch's ramp error for an accelerating vehicle.
//!
//! The tether state `[x1, L]` is integrated with RK4 under the zero-order hold, the vehicle's
//! distance is prescribed, `d(t) = d0 + v t + a t^2 / 2`, and the tension is
//! `kb (d - L - x1)`, with the coefficients frozen at the initial length (the linear tether of
//! the paper's `G(s)`), or at the deployed length (D8: the tether softens as it is paid out).

use tmav_control::{
    FeedforwardTensionConfig, FeedforwardTensionController, FeedforwardTensionState, RadialAssist,
    TensionController, TensionModel, WinchFeedback, WinchLimits,
};
use tmav_integrate::{Method, System, step};
use tmav_tether::{TetherMaterial, ViscoelasticCoefficients, Winch};

const DT: f64 = 0.002;
const SETPOINT: f64 = 5.0;

/// How the far end moves, what tether it pulls and what winch reels it.
struct Case {
    speed: f64,
    acceleration: f64,
    linear: bool,
    winch: Winch,
}

/// `[x1, L]` with the winch's reel-in speed held over the step.
struct Tether {
    material: TetherMaterial,
    /// `Some(L0)` freezes the coefficients at `L0`; `None` follows the deployed length.
    coefficient_length: Option<f64>,
    start_distance: f64,
    speed: f64,
    acceleration: f64,
    reel_in_speed: f64,
}

impl Tether {
    fn coefficients(&self, length: f64) -> ViscoelasticCoefficients {
        self.material.coefficients(self.coefficient_length.unwrap_or(length))
    }

    /// The prescribed distance and its rate at `t`.
    fn distance(&self, t: f64) -> (f64, f64) {
        let distance = self.start_distance + self.speed * t + 0.5 * self.acceleration * t * t;
        (distance, self.speed + self.acceleration * t)
    }

    fn tension(&self, t: f64, state: &[f64; 2]) -> f64 {
        let [inner, length] = *state;
        self.coefficients(length).tension(self.distance(t).0 - length, inner)
    }
}

impl System for Tether {
    type State = [f64; 2];
    fn derivative(&self, t: f64, state: &[f64; 2]) -> [f64; 2] {
        let c = self.coefficients(state[1]);
        [(self.tension(t, state) - c.ka * state[0]) / c.da, -self.reel_in_speed]
    }
}

/// Runs `seconds` of the loop, the law given as a function of (tension, distance, distance
/// rate, deployed length) returning the reel-in command, starting at `T*` in equilibrium
/// (x1 = T*/ka, stretch T*/kb + x1) with the winch already reeling at the initial speed;
/// returns the final tension.
fn run(case: &Case, seconds: f64, mut law: impl FnMut(f64, f64, f64, f64) -> f64) -> f64 {
    let start_distance = 10.0;
    let material = TetherMaterial::new(10e-3, 0.194e9, 0.543e9, 0.096e9).expect("Table 1");
    let c = material.coefficients(start_distance);
    let inner = SETPOINT / c.ka;
    let mut state = [inner, start_distance - SETPOINT / c.kb - inner];
    let mut tether = Tether {
        material,
        coefficient_length: case.linear.then_some(state[1]),
        start_distance,
        speed: case.speed,
        acceleration: case.acceleration,
        reel_in_speed: -case.speed,
    };
    let steps = (seconds / DT).round() as usize;
    for k in 0..steps {
        let t = k as f64 * DT;
        let tension = tether.tension(t, &state);
        let (distance, rate) = tether.distance(t);
        let command = law(tension, distance, rate, state[1]);
        tether.reel_in_speed = case.winch.reel_in_speed_after(tether.reel_in_speed, command, DT);
        state = step(&tether, Method::Rk4, t, &state, DT);
    }
    tether.tension(steps as f64 * DT, &state)
}

/// A vehicle at constant radial speed, on the fixtures' winch limits (3 m/s, 10 m/s^2).
fn constant_speed(speed: f64, linear: bool) -> Case {
    Case { speed, acceleration: 0.0, linear, winch: Winch::new(3.0, 10.0, 0.0).expect("valid") }
}

fn law(integral_gain: f64, limits: WinchLimits) -> FeedforwardTensionController {
    FeedforwardTensionController::new(FeedforwardTensionConfig {
        setpoint: SETPOINT,
        proportional_gain: 0.01,
        integral_gain,
        slack_gain: 1.0,
        slack_threshold: 0.5,
        min_length: 1.0,
        radial_assist: RadialAssist::None,
        tension_model: TensionModel::Stiff,
        limits,
    })
    .expect("valid")
}

const FIXTURE_WINCH: WinchLimits =
    WinchLimits { max_speed: 3.0, max_acceleration: 10.0, time_constant: 0.0 };

/// The final tension under the feedforward law after `seconds`.
fn feedforward_tension(law: &FeedforwardTensionController, case: &Case, seconds: f64) -> f64 {
    let mut memory =
        FeedforwardTensionState { previous_reel_out_speed: case.speed, ..Default::default() };
    run(case, seconds, |tension, distance, distance_rate, length| {
        let feedback = WinchFeedback {
            tension,
            distance,
            rise: 0.0,
            distance_rate,
            deployed_length: length,
            reference_distance: distance,
        };
        let command = law.command(&feedback, &memory, DT);
        memory = law.state_after(&memory, &feedback, &command, DT);
        command.reel_in_speed
    })
}

/// On the linear tether, exact feedforward keeps the tether velocity at zero whenever
/// `T = T*`, so the tension can only move by rounding (1e-9 N over 10 s), whether the vehicle
/// moves out or in at 0.3 m/s. The paper's law on the same tether settles at `T* + v/kp`
/// (35 N); after 10 s its slowest pole (`kp ka kb / (ka + kb)` ~ 11/s) has decayed to e^-110,
/// so 1e-6 N is rounding there too.
#[test]
fn feedforward_holds_the_tension_where_the_paper_law_has_a_ramp_error() {
    let feedforward = law(0.0, FIXTURE_WINCH);
    for speed in [0.3, -0.3] {
        let tension = feedforward_tension(&feedforward, &constant_speed(speed, true), 10.0);
        assert!((tension - SETPOINT).abs() < 1e-9, "v = {speed}: {tension}");
    }
    let paper = TensionController::new(0.01, SETPOINT).expect("valid");
    let tension =
        run(&constant_speed(0.3, true), 10.0, |tension, _, _, _| paper.reel_in_speed(tension));
    assert!((tension - (SETPOINT + 0.3 / 0.01)).abs() < 1e-6, "{tension}");
}

/// On the tether that softens as it is paid out (D8), constant stretch no longer means
/// constant tension: the P law is left with a small error (measured 0.013 N at 0.3 m/s), and
/// the PI law's integrator removes it (measured 5e-10 N): at least ten-fold after 10 s.
#[test]
fn integral_removes_the_error_of_a_softening_tether() {
    let case = constant_speed(0.3, false);
    let p_error = (feedforward_tension(&law(0.0, FIXTURE_WINCH), &case, 10.0) - SETPOINT).abs();
    let pi_error = (feedforward_tension(&law(0.02, FIXTURE_WINCH), &case, 10.0) - SETPOINT).abs();
    assert!(p_error > 1e-3, "the softening should show: {p_error}");
    assert!(pi_error < p_error / 10.0, "P {p_error} vs PI {pi_error}");
}

/// A winch lagging by `tau` behind a feedforward that is not led: the winch speed trails a
/// radially accelerating vehicle (`a`) by the first-order lag's ramp error `tau a`, which the
/// P loop can only absorb with a tension error `tau a / kp` (2.5 N for tau = 50 ms,
/// a = 0.5 m/s^2, kp = 0.01: half the set point). Leading the feedforward by `tau` removes it.
/// After 4 s (transients decay at >= 20/s) the law that does not know the lag sits at
/// `T* + tau a / kp` and the led law at `T*`, each within 1 % of the offset (measured: 5e-5
/// and 1.3e-4 of it; the zero-order hold and the backward difference of `d_dot` leave
/// O(dt) residues).
#[test]
fn lead_cancels_the_winch_lag_for_an_accelerating_vehicle() {
    let (tau, acceleration, kp) = (0.05, 0.5, 0.01);
    let lagging = Winch::new(f64::INFINITY, f64::INFINITY, tau).expect("valid");
    let case = Case { speed: 0.0, acceleration, linear: true, winch: lagging };
    let unlimited = |time_constant| WinchLimits {
        max_speed: f64::INFINITY,
        max_acceleration: f64::INFINITY,
        time_constant,
    };
    let offset = tau * acceleration / kp;
    let unaware = feedforward_tension(&law(0.0, unlimited(0.0)), &case, 4.0);
    assert!((unaware - (SETPOINT + offset)).abs() < 0.01 * offset, "{unaware}");
    let led = feedforward_tension(&law(0.0, unlimited(tau)), &case, 4.0);
    assert!((led - SETPOINT).abs() < 0.01 * offset, "{led}");
}
