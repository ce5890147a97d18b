//! A sweep file is refused, with the field path and the rule, before anything runs.

use serde_json::json;
use tmav_sweep::MAX_RUNS;

use crate::support::{short_free, short_tethered, sweep_text, try_plan};

/// The refusals of a sweep file's text, as `path: rule` lines.
fn refusals(text: &str, base: serde_json::Value) -> Vec<String> {
    match try_plan(text, base) {
        Ok(plan) => panic!("accepted a sweep of {} runs that should be refused", plan.run_count()),
        Err(errors) => errors.iter().map(ToString::to_string).collect(),
    }
}

/// Asserts that one refusal starts with `path` and contains `rule`.
fn assert_refused(errors: &[String], path: &str, rule: &str) {
    assert!(
        errors.iter().any(|e| e.starts_with(path) && e.contains(rule)),
        "no refusal at {path:?} containing {rule:?} among {errors:#?}"
    );
}

fn axis(axis: serde_json::Value) -> String {
    sweep_text(json!([axis]), 1)
}

#[test]
fn unknown_and_missing_fields_are_refused() {
    let mut value: serde_json::Value =
        serde_json::from_str(&sweep_text(json!([]), 1)).unwrap_or_default();
    value["sed"] = json!(1);
    assert_refused(&refusals(&value.to_string(), short_tethered()), "", "unknown field `sed`");
    let mut value: serde_json::Value =
        serde_json::from_str(&sweep_text(json!([]), 1)).unwrap_or_default();
    value.as_object_mut().map(|o| o.remove("seed"));
    assert_refused(&refusals(&value.to_string(), short_tethered()), "", "missing field `seed`");
    let text = axis(json!({"kind": "grid", "path": "vehicle.mass", "values": [1.0]}));
    assert_refused(&refusals(&text, short_tethered()), "axes[0]", "unknown variant `grid`");
    let text = axis(json!({"kind": "list", "path": "vehicle.mass", "values": [1.0], "step": 2}));
    assert_refused(&refusals(&text, short_tethered()), "axes[0]", "unknown field `step`");
}

/// serde reads a kind-tagged axis from a buffer, which loses the path inside it; the error is
/// still placed at the field.
#[test]
fn a_wrong_type_inside_an_axis_names_the_field() {
    let text = axis(
        json!({"kind": "range", "path": "vehicle.mass", "start": 1.0, "end": 2.0, "count": 2.5}),
    );
    assert_refused(
        &refusals(&text, short_tethered()),
        "axes[0].count",
        "invalid type: floating point `2.5`",
    );
    let text = axis(json!({"kind": "list", "path": "vehicle.mass", "values": [1.0, "2"]}));
    assert_refused(&refusals(&text, short_tethered()), "axes[0].values[1]", "invalid type: string");
    let text = axis(json!({"kind": "normal", "path": "vehicle.mass", "mean": 2.0}));
    assert_refused(&refusals(&text, short_tethered()), "axes[0]", "missing field `std_dev`");
}

#[test]
fn unknown_scenario_paths_are_refused_naming_what_exists() {
    let errors = refusals(
        &axis(json!({"kind": "list", "path": "vehicle.weight", "values": [1.0]})),
        short_tethered(),
    );
    assert_refused(&errors, "axes[0].path", "`vehicle` has no field `weight`; its fields are:");
    // A tether field on a free-flight base: the tether there is of kind "none".
    let text =
        axis(json!({"kind": "list", "path": "tether.tension_control.setpoint", "values": [5.0]}));
    assert_refused(&refusals(&text, short_free()), "axes[0].path", "(it is of kind \"none\")");
    let text =
        axis(json!({"kind": "list", "path": "reference.waypoints[9].time", "values": [1.0]}));
    assert_refused(&refusals(&text, short_tethered()), "axes[0].path", "has 5 elements");
    let text = axis(json!({"kind": "list", "path": "tether.kind", "values": [1.0]}));
    assert_refused(&refusals(&text, short_tethered()), "axes[0].path", "not a number");
    let text = axis(json!({"kind": "list", "path": "vehicle..mass", "values": [1.0]}));
    assert_refused(&refusals(&text, short_tethered()), "axes[0].path", "is not a field path");
}

#[test]
fn one_field_is_swept_by_one_axis() {
    let text = sweep_text(
        json!([
            {"kind": "list", "path": "vehicle.mass", "values": [2.0]},
            {"kind": "uniform", "path": "vehicle.mass", "low": 2.0, "high": 2.2}
        ]),
        1,
    );
    assert_refused(&refusals(&text, short_tethered()), "axes[1].path", "already swept by axes[0]");
}

#[test]
fn bad_ranges_and_distributions_are_refused() {
    let base = short_tethered;
    let range = |start: f64, end: f64, count: usize| {
        axis(
            json!({"kind": "range", "path": "vehicle.mass", "start": start, "end": end, "count": count}),
        )
    };
    assert_refused(&refusals(&range(2.0, 3.0, 1), base()), "axes[0].count", "at least 2");
    assert_refused(&refusals(&range(2.0, 2.0, 3), base()), "axes[0].end", "must differ from start");
    let uniform = axis(json!({"kind": "uniform", "path": "vehicle.mass", "low": 2.0, "high": 2.0}));
    assert_refused(&refusals(&uniform, base()), "axes[0].high", "must be above low");
    let normal =
        axis(json!({"kind": "normal", "path": "vehicle.mass", "mean": 2.0, "std_dev": 0.0}));
    assert_refused(&refusals(&normal, base()), "axes[0].std_dev", "must be positive");
    let negative_count = axis(
        json!({"kind": "range", "path": "vehicle.mass", "start": 1.0, "end": 2.0, "count": -1}),
    );
    assert_refused(&refusals(&negative_count, base()), "axes[0]", "invalid value");
}

#[test]
fn an_empty_product_is_refused() {
    let empty_list = axis(json!({"kind": "list", "path": "vehicle.mass", "values": []}));
    assert_refused(&refusals(&empty_list, short_tethered()), "axes[0].values", "holds no run");
    let zero_range = axis(
        json!({"kind": "range", "path": "vehicle.mass", "start": 1.0, "end": 2.0, "count": 0}),
    );
    assert_refused(&refusals(&zero_range, short_tethered()), "axes[0].count", "holds no run");
    let no_repeats = sweep_text(json!([]), 0);
    assert_refused(&refusals(&no_repeats, short_tethered()), "repeats", "holds no run");
}

#[test]
fn too_many_runs_are_refused() {
    let big = (0..1000).map(f64::from).collect::<Vec<_>>();
    let text = sweep_text(
        json!([
            {"kind": "list", "path": "vehicle.initial_position[0]", "values": big},
            {"kind": "list", "path": "vehicle.initial_position[1]", "values": big},
            {"kind": "list", "path": "vehicle.initial_position[2]", "values": big}
        ]),
        1,
    );
    assert!(1000usize.pow(3) > MAX_RUNS);
    let errors = refusals(&text, short_tethered());
    assert_refused(
        &errors,
        "axes[2].values",
        "1000: the product of the axes times the repeats is then more than 100000000 runs",
    );
}

/// A range's count is a number in the file, not a list: 1e15 and 2e18 values (once an abort
/// on allocating them, then a "capacity overflow" panic) are refused by the run-count limit,
/// naming the count, with nothing allocated for them; so is a product past `usize`.
#[test]
fn huge_counts_are_refused_before_anything_is_built() {
    for count in [1_000_000_000_000_000u64, 2_000_000_000_000_000_000, u64::MAX] {
        let text = axis(
            json!({"kind": "range", "path": "vehicle.mass", "start": 1.0, "end": 2.0, "count": count}),
        );
        let errors = refusals(&text, short_tethered());
        assert_refused(&errors, "axes[0].count", &format!("{count}: the product of the axes"));
    }
    let text = sweep_text(
        json!([
            {"kind": "range", "path": "vehicle.mass", "start": 1.0, "end": 2.0, "count": 1u64 << 40},
            {"kind": "range", "path": "vehicle.drag_area", "start": 0.0, "end": 1.0, "count": 1u64 << 40}
        ]),
        1,
    );
    assert_refused(&refusals(&text, short_tethered()), "axes[0].count", "more than 100000000 runs");
    let huge_repeats = sweep_text(json!([]), usize::MAX);
    assert_refused(&refusals(&huge_repeats, short_tethered()), "repeats", "more than 100000000");
}

#[test]
fn summary_and_trajectory_settings_are_checked() {
    let mut value: serde_json::Value = serde_json::from_str(&sweep_text(
        json!([
            {"kind": "list", "path": "vehicle.mass", "values": [2.0, 2.2]},
            {"kind": "normal", "path": "disturbance.phase_deg", "mean": 0.0, "std_dev": 30.0}
        ]),
        1,
    ))
    .unwrap_or_default();
    value["save_trajectories"] = json!([1, 2, 1]);
    value["summary"] = json!({"percentiles": [50, 101, 20], "group_by": ["vehicle.inertia[0]", "disturbance.phase_deg"]});
    let errors = refusals(&value.to_string(), short_tethered());
    assert_refused(&errors, "save_trajectories[1]", "run 2 does not exist: the sweep has 2 runs");
    assert_refused(&errors, "save_trajectories[2]", "listed twice");
    assert_refused(&errors, "summary.percentiles[1]", "must lie in [0, 100]");
    assert_refused(&errors, "summary.percentiles[2]", "must increase strictly");
    assert_refused(&errors, "summary.group_by[0]", "not the path of any axis");
    assert_refused(&errors, "summary.group_by[1]", "drawn at random");
    // Every rule is reported in one pass.
    assert_eq!(errors.len(), 6, "{errors:#?}");
}

#[test]
fn a_run_whose_scenario_is_invalid_refuses_the_whole_sweep() {
    let text = axis(
        json!({"kind": "list", "path": "tether.tension_control.setpoint", "values": [5.0, -1.0]}),
    );
    let errors = refusals(&text, short_tethered());
    assert_refused(
        &errors,
        "run 1",
        "(tether.tension_control.setpoint = -1): tether.tension_control.setpoint: must be finite and not negative, got -1",
    );
    assert_eq!(errors.len(), 1, "run 0 is valid: {errors:#?}");
    // A normal draw can leave the admissible range: found before anything runs.
    let text = sweep_text(
        json!([{"kind": "normal", "path": "vehicle.mass", "mean": 0.2, "std_dev": 1.0}]),
        50,
    );
    assert_refused(&refusals(&text, short_tethered()), "run ", "vehicle.mass: must be positive");
    // A value that breaks a rule between fields (thrust_min below thrust_max).
    let text = axis(
        json!({"kind": "range", "path": "vehicle.thrust_min", "start": 1.0, "end": 50.0, "count": 3}),
    );
    assert_refused(&refusals(&text, short_tethered()), "run 2", "must be below vehicle.thrust_max");
}

#[test]
fn an_invalid_base_scenario_is_refused() {
    let mut base = short_tethered();
    base["vehicle"]["mass"] = json!(-2.0);
    assert_refused(
        &refusals(&sweep_text(json!([]), 1), base),
        "base_scenario (short.json)",
        "vehicle.mass: must be positive",
    );
    let mut base = short_tethered();
    base["vehicle"]["colour"] = json!("red");
    assert_refused(
        &refusals(&sweep_text(json!([]), 1), base),
        "base_scenario (short.json)",
        "unknown field `colour`",
    );
}

#[test]
fn sweep_names_must_be_folder_names() {
    let mut value: serde_json::Value =
        serde_json::from_str(&sweep_text(json!([]), 1)).unwrap_or_default();
    value["name"] = json!("../escape");
    assert_refused(&refusals(&value.to_string(), short_tethered()), "name", "folder name");
}

#[test]
fn a_number_written_as_an_integer_in_the_base_takes_fractions() {
    let mut base = short_tethered();
    base["vehicle"]["mass"] = json!(2);
    let text = axis(json!({"kind": "list", "path": "vehicle.mass", "values": [2.0, 2.25]}));
    let plan = crate::support::plan(&text, base);
    let masses: Vec<f64> =
        (0..2).map(|i| plan.scenario(i).map_or(f64::NAN, |s| s.spec.vehicle.mass)).collect();
    assert_eq!(masses, [2.0, 2.25]);
}

/// A base whose rotor fails at 20 s of a 40-s run: the metric names were once listed from the
/// base cut to one step, which refused the failure's time as outside the run, so no sweep of a
/// rotor-failure scenario could start. The base is now planned as written, with the rotor
/// metrics among the columns.
#[test]
fn a_base_with_a_timed_rotor_failure_is_planned() {
    let base: serde_json::Value = serde_json::from_str(include_str!(
        "../../../../fixtures/hover-tethered-octocopter-rotor-fail.json"
    ))
    .unwrap_or_else(|e| panic!("fixture is JSON: {e}"));
    let text = axis(json!({
        "kind": "list",
        "path": "vehicle.rotors.failures[0].fault.factor",
        "values": [0.0, 0.5]
    }));
    let plan = crate::support::plan(&text, base);
    assert_eq!(plan.run_count(), 2);
    let names = plan.metric_names();
    assert!(names.iter().any(|n| n == "min_rotor_thrust"), "{names:?}");
    assert!(names.iter().any(|n| n == "rms_error_after_disturbance"), "{names:?}");
}

/// Every run's scenario is checked in parallel: the refusals reported are the same, the first
/// ones in index order with the count of the rest, on one thread or two.
#[test]
fn refused_runs_are_reported_alike_at_any_thread_count() {
    let text = sweep_text(
        json!([{"kind": "normal", "path": "vehicle.mass", "mean": 0.2, "std_dev": 1.0}]),
        300,
    );
    let on = |threads: usize| -> Vec<String> {
        let spec = tmav_sweep::parse_sweep(&text).unwrap_or_else(|e| panic!("{e}"));
        match tmav_sweep::Plan::on_threads(spec, short_tethered(), threads) {
            Ok(_) => panic!("a mass of mean 0.2 kg and sd 1 kg is accepted"),
            Err(errors) => errors.iter().map(ToString::to_string).collect(),
        }
    };
    let one = on(1);
    assert_eq!(one, on(2));
    // 20 runs named, then the count of the others (about 42 % of the draws are not positive).
    assert_eq!(one.len(), 21, "{one:#?}");
    let indices: Vec<usize> = one[..20]
        .iter()
        .filter_map(|e| e.strip_prefix("run ")?.split(':').next()?.parse().ok())
        .collect();
    assert_eq!(indices.len(), 20);
    assert!(indices.windows(2).all(|w| w[0] < w[1]), "{indices:?}");
    assert!(
        one[20].contains("more runs refused") && one[20].contains("of 300 in all"),
        "{}",
        one[20]
    );
}

/// A seed out of `u64` is refused with the rule: 2^64 once read "invalid type: floating point",
/// as if a fraction had been written. A file that is not JSON says so, without the `?` path
/// serde_path_to_error gives a document that stops before its first field.
#[test]
fn seeds_out_of_range_and_text_that_is_not_json_are_refused_with_the_rule() {
    let with_seed = |seed: &str| {
        sweep_text(json!([]), 1).replacen("\"seed\":42", &format!("\"seed\":{seed}"), 1)
    };
    let rule = "must be a whole number in 0..=18446744073709551615 (an unsigned 64-bit integer)";
    for (seed, got) in [
        ("18446744073709551616", "got 1.8446744073709552e19"),
        ("-1", "got -1"),
        ("1.5", "got 1.5e0"),
    ] {
        let errors = refusals(&with_seed(seed), short_tethered());
        assert_refused(&errors, "seed", rule);
        assert_refused(&errors, "seed", got);
    }
    let top = crate::support::plan(&with_seed("18446744073709551615"), short_tethered());
    assert_eq!(top.spec().seed, u64::MAX);
    let errors = refusals("{\"name\": \"x\", ", short_tethered());
    assert_refused(&errors, "is not JSON: ", "EOF while parsing");
}

/// A refused run names its values: 1e308 was once written out in 309 digits.
#[test]
fn a_refused_runs_values_are_written_readably() {
    let text = axis(json!({"kind": "list", "path": "simulation.duration", "values": [1e308]}));
    assert_refused(&refusals(&text, short_tethered()), "run 0", "(simulation.duration = 1e308): ");
    let text = axis(json!({"kind": "list", "path": "vehicle.mass", "values": [-1e-300]}));
    assert_refused(&refusals(&text, short_tethered()), "run 0", "(vehicle.mass = -1e-300): ");
}
