//! A tether-aware winch law: the winch follows the vehicle's radial motion (feedforward of
//! the measured anchor-distance rate) and corrects the tension by feedback, within the
//! winch's speed and acceleration limits.
//!
//! The paper's law (eq. 25, [`crate::TensionController`]) only reels at `kp (T* - T)`: at most
//! `kp T*` (0.05 m/s) once the tether is slack, so any faster approach of the vehicle leaves
//! the tether slack until it snaps taut. Here the reel-out speed is
//!
//! `v = d_dot + kp (T - T_target) + ki * integral(T - T_target) - ks * slack`
//!
//! - `d_dot` (feedforward): the rate of the anchor distance. Reeling out at `d_dot` keeps the
//!   stretch `d - L` constant, so with perfect feedforward the tether velocity is
//!   `U = d_dot - L_dot = -kp (T - T_target) - ...`: the tension obeys the same loop as in
//!   the paper's Figure 4 whatever the vehicle does.
//! - tension feedback, P or PI, on the measured tension; the integral only runs while the
//!   tether is taut and the command is not limited (conditional integration), and keeps no
//!   pay-out while the tether is slack (a snap's would cancel the slack take-up).
//! - slack take-up: while the measured tension is below `slack_threshold`, the slack
//!   `max(L - max(d, L_min), 0)` is reeled in at the rate `ks`; it fades as the slack does, so
//!   the tether meets the vehicle at the small closing speed `kp T_target`.
//! - never below `L_min`: at or below that length the law does not reel in.
//! - `T_target` is `T*`, or with a [`RadialAssist::Spring`] a tension that rises when the
//!   vehicle is farther from the anchor than its reference and falls when nearer, clamped
//!   to `[tension_min, tension_max]`: the tether then acts as a bounded radial spring-damper
//!   about the reference distance.
//!
//! The law is told the winch's limits and lag ([`WinchLimits`]) and keeps its command within
//! the limits: `|v| <= max_speed` and `|v - v_previous| <= max_acceleration * dt`. A winch
//! with the same limits and no lag then follows the command exactly, so the law's idea of the
//! reel speed is the true one and its integrator cannot wind up against a limit it does not
//! know. A winch that lags by `tau` would follow the feedforward `tau` late, and the tether's
//! stretch at a few newtons is only millimetres: so the feedforward is led by the lag,
//! `d_dot + tau * d_ddot` (the inverse of `1/(1 + tau s)` on the feedforward path), with
//! `d_ddot` the step-to-step difference of the measured `d_dot`.
//!
//! All of this assumes a light, stiff tether whose tension follows its stretch at once
//! ([`TensionModel::Stiff`]). A heavy tether's tension is set by its sag, a spring some hundred
//! times softer: [`TensionModel::Hanging`] then reels towards the length a catenary model
//! gives for the target tension, with the tension feedback's gain scheduled on that model's
//! compliance (docs/control.md §6).

use crate::error::{ControlError, non_negative, positive};
use crate::hanging::HangingTether;

/// The limits and lag of the winch the law drives, as the law knows them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WinchLimits {
    /// Largest reel speed either way, m/s (may be infinite).
    pub max_speed: f64,
    /// Largest reel acceleration, m/s^2 (may be infinite).
    pub max_acceleration: f64,
    /// Time constant of the winch's first-order lag, s (zero for none): the lead of the
    /// feedforward.
    pub time_constant: f64,
}

/// What the tension target does with the vehicle's radial position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RadialAssist {
    /// `T_target = T*`: a constant-tension tether.
    None,
    /// `T_target = clamp(T* + stiffness (d - d_ref) + damping d_dot, tension_min, tension_max)`.
    Spring {
        /// N/m.
        stiffness: f64,
        /// N s/m.
        damping: f64,
        /// Lowest tension asked for, N (positive: the tether stays taut).
        tension_min: f64,
        /// Highest tension asked for, N.
        tension_max: f64,
    },
}

/// How the law turns a tension error into reel speed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TensionModel {
    /// A light, stiff tether: its tension follows its stretch at once, so the tension error is
    /// fed back directly (`kp`, `ki`) and slack is taken up at `ks`.
    Stiff,
    /// A heavy, sagging tether: the law reels towards the deployed length `L_ref` at which the
    /// static tether ([`HangingTether`]) would carry the target tension at the winch,
    /// `v = d_dot + lead + length_gain (L_ref - L) + kp' e + ki integral(e)`, and slack needs
    /// no take-up of its own (a slack tether is longer than `L_ref`). The tension feedback
    /// catches what the static model misses (a tether swinging after a fast transit); its gain
    /// is scheduled on the model's compliance `C = -dL_ref/dT` so the tension loop's rate
    /// `kp' / C` never exceeds `tension_bandwidth`, and capped by `max_feedback_gain`:
    /// `kp' = min(kp, tension_bandwidth C, max_feedback_gain)`, `e` the filtered tension's
    /// error. A sagging tether is soft (C ~ 0.05 m/N) and gets the full `kp`; a short straight
    /// one is as stiff as its elasticity (C = L/EA ~ 1e-4 m/N), where the full `kp` would make
    /// the sampled loop unstable. The compliance is static: faster than the sag can move, the
    /// tether answers a reel-speed change with its wave impedance, hence the cap.
    Hanging {
        /// The law's model of the tether.
        tether: HangingTether,
        /// 1/s: the rate at which the deployed length closes on `L_ref`.
        length_gain: f64,
        /// 1/s: the fastest the tension feedback may close the tension loop.
        tension_bandwidth: f64,
        /// m/(s N): the tension feedback's ceiling whatever the compliance. A change `dv` of
        /// the reel speed changes the winch-end tension at once by `Z dv`, `Z = sqrt(EA mu)`
        /// the tether's axial wave impedance ([`HangingTether::wave_impedance`]), before the
        /// tether's sag has had time to respond; a sampled feedback of gain `kp'` then loops
        /// with gain `kp' Z` per step, and chatters from one step to the next above 1. A
        /// fraction of `1 / Z` keeps it clear (infinite: no ceiling).
        max_feedback_gain: f64,
        /// s: time constant of the first-order low-pass filter the measured tension passes
        /// before the feedback (zero: none). It keeps the tether's string and axial modes,
        /// which the winch cannot follow, out of the feedback.
        filter_time_constant: f64,
    },
}

/// Everything that configures a [`FeedforwardTensionController`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FeedforwardTensionConfig {
    /// `T*`, N.
    pub setpoint: f64,
    /// `kp`, m/(s N).
    pub proportional_gain: f64,
    /// `ki`, m/(s^2 N); zero for a P law.
    pub integral_gain: f64,
    /// `ks`, 1/s.
    pub slack_gain: f64,
    /// Below this measured tension the tether counts as slack, N.
    pub slack_threshold: f64,
    /// `L_min`, the shortest deployed length the law reels in to, m.
    pub min_length: f64,
    /// The tension target's dependence on the radial position.
    pub radial_assist: RadialAssist,
    /// How the tension error becomes reel speed.
    pub tension_model: TensionModel,
    /// The winch's limits.
    pub limits: WinchLimits,
}

/// What the winch law measures.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WinchFeedback {
    /// Tension measured at the winch, N.
    pub tension: f64,
    /// Distance from the anchor to the attachment point, m.
    pub distance: f64,
    /// Height of the attachment point above the anchor, m (used by the hanging model).
    pub rise: f64,
    /// The distance's rate, m/s (positive when moving away).
    pub distance_rate: f64,
    /// Deployed length (the winch's encoder), m.
    pub deployed_length: f64,
    /// Distance from the anchor to the desired position, m.
    pub reference_distance: f64,
}

/// The law's memory between steps.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FeedforwardTensionState {
    /// `integral(T - T_target) dt`, N s.
    pub tension_error_integral: f64,
    /// The measured tension after the law's low-pass filter, N (`None` before the first
    /// step; the raw measurement without a filter).
    pub filtered_tension: Option<f64>,
    /// The reel-out speed commanded at the previous step, m/s.
    pub previous_reel_out_speed: f64,
    /// The anchor-distance rate measured at the previous step, m/s (`None` before the
    /// first step: no lead then).
    pub previous_distance_rate: Option<f64>,
}

/// One step's output of the winch law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WinchCommand {
    /// The commanded reel-in speed, m/s (negative: reel out), within the winch's limits.
    pub reel_in_speed: f64,
    /// The tension the law aims at, N.
    pub tension_target: f64,
    /// Whether the speed or acceleration limit cut the command.
    pub limited: bool,
    /// Whether the measured tension counted as slack.
    pub slack: bool,
    /// The reel-out speed before the limits, m/s.
    pub unlimited_reel_out_speed: f64,
}

/// The feedforward-plus-feedback winch law (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FeedforwardTensionController {
    config: FeedforwardTensionConfig,
}

impl FeedforwardTensionController {
    /// Validates: `T* >= 0`, `kp > 0`, `ki, ks, slack_threshold, L_min >= 0`, positive limits,
    /// and for a spring assist non-negative stiffness and damping with
    /// `0 < tension_min <= T* <= tension_max`.
    pub fn new(config: FeedforwardTensionConfig) -> Result<Self, ControlError> {
        non_negative("setpoint", config.setpoint)?;
        positive("proportional_gain", config.proportional_gain)?;
        non_negative("integral_gain", config.integral_gain)?;
        non_negative("slack_gain", config.slack_gain)?;
        non_negative("slack_threshold", config.slack_threshold)?;
        non_negative("min_length", config.min_length)?;
        for (name, value) in [
            ("max_speed", config.limits.max_speed),
            ("max_acceleration", config.limits.max_acceleration),
        ] {
            if value.is_nan() || value <= 0.0 {
                return Err(ControlError::NotPositive { parameter: name, value });
            }
        }
        non_negative("time_constant", config.limits.time_constant)?;
        if let TensionModel::Hanging {
            length_gain,
            tension_bandwidth,
            max_feedback_gain,
            filter_time_constant,
            ..
        } = config.tension_model
        {
            positive("tension_model.length_gain", length_gain)?;
            positive("tension_model.tension_bandwidth", tension_bandwidth)?;
            if max_feedback_gain.is_nan() || max_feedback_gain <= 0.0 {
                return Err(ControlError::NotPositive {
                    parameter: "tension_model.max_feedback_gain",
                    value: max_feedback_gain,
                });
            }
            non_negative("tension_model.filter_time_constant", filter_time_constant)?;
        }
        if let RadialAssist::Spring { stiffness, damping, tension_min, tension_max } =
            config.radial_assist
        {
            non_negative("radial_assist.stiffness", stiffness)?;
            non_negative("radial_assist.damping", damping)?;
            positive("radial_assist.tension_min", tension_min)?;
            positive("radial_assist.tension_max", tension_max)?;
            if tension_min > config.setpoint {
                return Err(ControlError::NotOrdered {
                    low: "radial_assist.tension_min",
                    low_value: tension_min,
                    high: "setpoint",
                    high_value: config.setpoint,
                });
            }
            if config.setpoint > tension_max {
                return Err(ControlError::NotOrdered {
                    low: "setpoint",
                    low_value: config.setpoint,
                    high: "radial_assist.tension_max",
                    high_value: tension_max,
                });
            }
        }
        Ok(Self { config })
    }

    /// The validated configuration.
    #[must_use]
    pub fn config(&self) -> &FeedforwardTensionConfig {
        &self.config
    }

    /// The tension the law aims at for this feedback, N.
    #[must_use]
    #[inline]
    pub fn tension_target(&self, feedback: &WinchFeedback) -> f64 {
        match self.config.radial_assist {
            RadialAssist::None => self.config.setpoint,
            RadialAssist::Spring { stiffness, damping, tension_min, tension_max } => {
                let target = self.config.setpoint
                    + stiffness * (feedback.distance - feedback.reference_distance)
                    + damping * feedback.distance_rate;
                if target.is_nan() {
                    self.config.setpoint
                } else {
                    target.clamp(tension_min, tension_max)
                }
            }
        }
    }

    /// The command for one step of `dt` seconds, from the feedback and the law's state.
    /// For finite inputs the reel-in speed is finite, within `max_speed`, and within
    /// `max_acceleration * dt` of the previous command (when that was within `max_speed`).
    #[must_use]
    #[inline]
    pub fn command(
        &self,
        feedback: &WinchFeedback,
        state: &FeedforwardTensionState,
        dt: f64,
    ) -> WinchCommand {
        let c = &self.config;
        let tension_target = self.tension_target(feedback);
        let error = self.filtered_tension(state, feedback, dt) - tension_target;
        let slack = feedback.tension < c.slack_threshold;
        let slack_length = if slack && c.tension_model == TensionModel::Stiff {
            (feedback.deployed_length - feedback.distance.max(c.min_length)).max(0.0)
        } else {
            0.0
        };
        let lead = match state.previous_distance_rate {
            Some(previous) if c.limits.time_constant > 0.0 && dt > 0.0 => {
                c.limits.time_constant * (feedback.distance_rate - previous) / dt
            }
            _ => 0.0,
        };
        let (length_correction, proportional_gain) = match c.tension_model {
            TensionModel::Stiff => (0.0, c.proportional_gain),
            TensionModel::Hanging {
                tether,
                length_gain,
                tension_bandwidth,
                max_feedback_gain,
                ..
            } => {
                let span = (feedback.distance * feedback.distance - feedback.rise * feedback.rise)
                    .max(0.0)
                    .sqrt();
                let length = |tension: f64| tether.deployed_length(span, feedback.rise, tension);
                let reference = length(tension_target);
                // A central difference 1 % either side of the target (the model is smooth
                // there; the grounded and free shapes join with a continuous slope).
                let step = 0.01 * tension_target.max(1.0);
                let compliance = (length(tension_target - step).max(0.0)
                    - length(tension_target + step))
                    / (2.0 * step);
                (
                    length_gain * (reference - feedback.deployed_length),
                    c.proportional_gain
                        .min(tension_bandwidth * compliance.max(0.0))
                        .min(max_feedback_gain),
                )
            }
        };
        let mut reel_out = feedback.distance_rate
            + lead
            + length_correction
            + proportional_gain * error
            + c.integral_gain * state.tension_error_integral
            - c.slack_gain * slack_length;
        if feedback.deployed_length <= c.min_length {
            reel_out = reel_out.max(0.0);
        }
        if reel_out.is_nan() {
            reel_out = state.previous_reel_out_speed;
        }
        let max_change = c.limits.max_acceleration * dt;
        let previous = state.previous_reel_out_speed;
        let low = (previous - max_change).max(-c.limits.max_speed);
        let high = (previous + max_change).min(c.limits.max_speed);
        // `low <= high` while the previous command was within the speed limit; clamp would
        // panic otherwise, so order them (the result then sits at the speed limit).
        let limited_reel_out = reel_out.max(low.min(high)).min(high.max(low));
        WinchCommand {
            reel_in_speed: -limited_reel_out,
            tension_target,
            limited: limited_reel_out != reel_out,
            slack,
            unlimited_reel_out_speed: reel_out,
        }
    }

    /// The tension the feedback acts on this step: the measurement through a first-order
    /// low-pass filter of the hanging model's `filter_time_constant` (exact for a measurement
    /// held over the step), or the raw measurement (no filter, or the first step).
    #[must_use]
    #[inline]
    pub fn filtered_tension(
        &self,
        state: &FeedforwardTensionState,
        feedback: &WinchFeedback,
        dt: f64,
    ) -> f64 {
        match (self.config.tension_model, state.filtered_tension) {
            (TensionModel::Hanging { filter_time_constant, .. }, Some(previous))
                if filter_time_constant > 0.0 =>
            {
                previous
                    + (1.0 - (-dt / filter_time_constant).exp()) * (feedback.tension - previous)
            }
            _ => feedback.tension,
        }
    }

    /// The state after a step of `dt` seconds that applied `command` (computed by
    /// [`Self::command`] from `feedback`). The integral runs only while the tether is taut,
    /// and while the command is limited only in the direction that relieves the limit; while
    /// the tether is slack it keeps no pay-out (it is cut to at most zero).
    #[must_use]
    #[inline]
    pub fn state_after(
        &self,
        state: &FeedforwardTensionState,
        feedback: &WinchFeedback,
        command: &WinchCommand,
        dt: f64,
    ) -> FeedforwardTensionState {
        let mut integral = state.tension_error_integral;
        if command.slack {
            // A slack tether carries nothing for the integral to relieve: what it holds to pay
            // out (wound up by a snap) would otherwise cancel the slack take-up and leave the
            // tether slack for good; what it holds to reel in only helps take it up.
            integral = integral.min(0.0);
        } else if self.config.integral_gain > 0.0 {
            let error = self.filtered_tension(state, feedback, dt) - command.tension_target;
            let limited_out = -command.reel_in_speed;
            // The integral adds ki * error * dt to the reel-out speed: only allowed towards
            // the feasible range when the command was cut.
            let relieves = if command.unlimited_reel_out_speed > limited_out {
                error < 0.0
            } else {
                error > 0.0
            };
            if !command.limited || relieves {
                integral += error * dt;
            }
        }
        FeedforwardTensionState {
            tension_error_integral: integral,
            previous_reel_out_speed: -command.reel_in_speed,
            previous_distance_rate: Some(feedback.distance_rate),
            filtered_tension: Some(self.filtered_tension(state, feedback, dt)),
        }
    }
}
