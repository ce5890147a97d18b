//! The hover task of the Gymnasium environment, in Rust: the action's scaling, the time per
//! action, the termination and its reward, the task's checks, and a batch on a thread pool
//! against single environments.

use std::sync::Arc;

use serde_json::Value;
use tmav_py::hover::{
    HoverBatch, HoverEnv, HoverTask, OBSERVATION_SIZE, Rows, StepOutcome, Termination, Variation,
};

const HOVER: &str = include_str!("../../python/tmav/data/tethered-hover.json");

fn task() -> HoverTask {
    HoverTask {
        document: serde_json::from_str(HOVER).expect("the packaged scenario is JSON"),
        variations: vec![
            Variation::Uniform { path: "vehicle.initial_velocity[0]".into(), low: -0.1, high: 0.1 },
            Variation::Uniform { path: "disturbance.phase_deg".into(), low: 0.0, high: 360.0 },
            Variation::Seed { path: "environment.wind.turbulence.seed".into() },
        ],
        frame_skip: 10,
        max_episode_steps: 50,
        tilt_max: 30f64.to_radians(),
        max_reel_speed: None,
        max_distance: 5.0,
        crash_height: 0.5,
        tension_limit: 40.0,
        slack_penalty: 0.5,
        termination_penalty: 10.0,
    }
}

fn env(task: HoverTask, seed: u64) -> HoverEnv {
    task.validate().expect("a valid task");
    let mut env = HoverEnv::new(Arc::new(task));
    env.reset(Some(seed)).expect("resets");
    env
}

/// The action maps linearly onto the thrust range and `sin(tilt_max)` of horizontal normal,
/// as documented: checked on what the plant applied.
#[test]
fn the_action_scales_to_the_thrust_range_and_the_tilt_limit() {
    let mut hover = env(task(), 1);
    hover.step(&[-1.0, 0.0, 1.0]).expect("steps");
    let applied = *hover.plant().expect("an episode").applied();
    assert_eq!(applied.thrust, 2.0);
    let half = 0.5f64; // sin 30 deg
    assert!((applied.normal.y - half).abs() < 1e-15 && applied.normal.x == 0.0);
    assert!((applied.normal.z - (1.0 - half * half).sqrt()).abs() < 1e-15);
    // Past the limits the action is clipped; a diagonal is shortened to the tilt limit.
    hover.step(&[3.0, 1.0, 1.0]).expect("steps");
    let applied = *hover.plant().expect("an episode").applied();
    assert_eq!(applied.thrust, 40.0);
    let horizontal = applied.normal.truncate().length();
    assert!((horizontal - half).abs() < 1e-15, "{horizontal}");
    assert!(hover.step(&[f64::NAN, 0.0, 0.0]).is_err());
    assert!(hover.step(&[0.0, 0.0]).is_err());
}

/// Each action lasts `frame_skip` plant steps of the scenario's 2 ms.
#[test]
fn an_action_lasts_frame_skip_plant_steps() {
    let mut hover = env(task(), 2);
    for k in 1..=5 {
        hover.step(&[0.0, 0.0, 0.0]).expect("steps");
        assert_eq!(hover.plant().expect("an episode").steps_done(), 10 * k);
    }
}

/// Full thrust pulls the vehicle away until it passes the distance limit: a termination with
/// the termination penalty as its reward, after which the environment must be reset.
#[test]
fn flying_off_terminates_with_the_penalty() {
    let mut settings = task();
    settings.max_distance = 1.0;
    let mut hover = env(settings, 3);
    let mut last = StepOutcome::RESET;
    for _ in 0..50 {
        last = hover.step(&[1.0, 1.0, 0.0]).expect("steps");
        if last.terminated {
            break;
        }
        assert!(last.reward > 0.0 && last.reward <= 1.0);
    }
    assert!(last.terminated && !last.truncated);
    assert_eq!(last.reason, Termination::Diverged);
    assert_eq!(last.reward, -10.0);
    assert!(hover.needs_reset());
    assert!(hover.step(&[0.0, 0.0, 0.0]).is_err());
}

/// The time limit truncates.
#[test]
fn the_time_limit_truncates() {
    let mut settings = task();
    settings.max_episode_steps = 3;
    let mut hover = env(settings, 4);
    let outcomes: Vec<StepOutcome> =
        (0..3).map(|_| hover.step(&[-0.1, 0.0, 0.0]).expect("steps")).collect();
    assert!(outcomes[..2].iter().all(|o| !o.truncated && !o.terminated));
    assert!(outcomes[2].truncated && !outcomes[2].terminated);
}

/// A task that does not fit its scenario is refused with the field that makes it unfit.
#[test]
fn unfit_tasks_are_refused_with_the_field() {
    let mut built_in = task();
    let paper: Value =
        serde_json::from_str(include_str!("../../../../fixtures/paper-tethered.json"))
            .expect("json");
    built_in.document = paper;
    built_in.variations.clear();
    assert_eq!(built_in.validate().expect_err("refused").path, "position_control");

    let mut winch = task();
    winch.max_reel_speed = Some(1.0);
    assert_eq!(winch.validate().expect_err("refused").path, "tether.tension_control");

    let mut path = task();
    path.variations.push(Variation::Uniform { path: "vehicle.wings".into(), low: 0.0, high: 1.0 });
    let error = path.validate().expect_err("refused");
    assert_eq!(error.path, "vehicle.wings");
    assert!(error.rule.contains("no field `wings`"), "{}", error.rule);

    let mut range = task();
    range.variations.push(Variation::Uniform {
        path: "vehicle.mass".into(),
        low: -2.0,
        high: -1.0,
    });
    assert_eq!(range.validate().expect_err("refused").path, "vehicle.mass");

    let mut skip = task();
    skip.frame_skip = 0;
    assert_eq!(skip.validate().expect_err("refused").path, "frame_skip");
}

/// A batch is its vehicles stepped one by one, with next-step autoreset, whatever the
/// thread count: bit-identical observations and outcomes.
#[test]
fn a_batch_equals_single_environments_at_any_thread_count() {
    let count = 40;
    let mut settings = task();
    settings.max_episode_steps = 7;
    settings.max_distance = 0.3;
    settings.validate().expect("valid");
    let settings = Arc::new(settings);
    let action = |k: usize, i: usize| {
        let phase = (k * 7 + i * 13) as f64;
        [phase.sin(), (0.3 * phase).cos(), (0.7 * phase).sin()]
    };
    let mut singles: Vec<HoverEnv> =
        (0..count).map(|_| HoverEnv::new(Arc::clone(&settings))).collect();
    let mut expected = Vec::new();
    for (i, single) in singles.iter_mut().enumerate() {
        single.reset(Some(100 + i as u64)).expect("resets");
    }
    for k in 0..20 {
        let mut step = Vec::new();
        for (i, single) in singles.iter_mut().enumerate() {
            let outcome = if single.needs_reset() {
                single.reset(None).expect("resets");
                StepOutcome::RESET
            } else {
                single.step(&action(k, i)).expect("steps")
            };
            let mut observation = [0.0; OBSERVATION_SIZE];
            single.observe(&mut observation);
            step.push((observation, outcome));
        }
        expected.push(step);
    }
    let ended = expected.iter().flatten().filter(|(_, o)| o.terminated || o.truncated).count();
    assert!(ended > 0, "some episodes end and restart");
    for threads in [1, 2, 3] {
        let mut batch =
            HoverBatch::new(Arc::clone(&settings), count, Some(threads)).expect("builds");
        let seeds: Vec<Option<u64>> = (0..count).map(|i| Some(100 + i as u64)).collect();
        let mut rows = OwnedRows::new(count);
        batch.reset(&seeds, None, rows.rows()).expect("resets");
        for (k, step) in expected.iter().enumerate() {
            let actions: Vec<f64> = (0..count).flat_map(|i| action(k, i)).collect();
            batch.step(&actions, rows.rows()).expect("steps");
            for (i, (observation, outcome)) in step.iter().enumerate() {
                let row = &rows.observations[i * OBSERVATION_SIZE..(i + 1) * OBSERVATION_SIZE];
                let bits = |o: &[f64]| o.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(row), bits(observation), "vehicle {i}, step {k}");
                assert_eq!(rows.rewards[i].to_bits(), outcome.reward.to_bits());
                assert_eq!(rows.terminated[i], outcome.terminated);
                assert_eq!(rows.truncated[i], outcome.truncated);
            }
        }
    }
}

/// A batch's result arrays, owned (Python's NumPy arrays in the package).
struct OwnedRows {
    observations: Vec<f64>,
    rewards: Vec<f64>,
    terminated: Vec<bool>,
    truncated: Vec<bool>,
}

impl OwnedRows {
    fn new(count: usize) -> Self {
        Self {
            observations: vec![f64::NAN; count * OBSERVATION_SIZE],
            rewards: vec![f64::NAN; count],
            terminated: vec![false; count],
            truncated: vec![false; count],
        }
    }

    fn rows(&mut self) -> Rows<'_> {
        Rows {
            observations: &mut self.observations,
            rewards: &mut self.rewards,
            terminated: &mut self.terminated,
            truncated: &mut self.truncated,
        }
    }
}

/// Result arrays of the wrong length are refused with the array's name, not a panic.
#[test]
fn a_batch_refuses_rows_of_the_wrong_length() {
    let settings = Arc::new(task());
    let mut batch = HoverBatch::new(settings, 3, Some(1)).expect("builds");
    let mut rows = OwnedRows::new(2);
    let error = batch.reset(&[Some(1), Some(2), Some(3)], None, rows.rows()).expect_err("refused");
    assert_eq!(error.path, "observations");
    assert!(error.rule.contains("needs 33 entries for 3 environments, got 22"), "{error}");
}
