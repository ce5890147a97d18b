//! Bad scenario files are refused with an error that names the field path and the rule, one
//! test per rule. Each file-level case is written twice: with `"kind"` first in every tagged
//! object (as the fixtures are) and with all keys sorted (as `serde_json::Value` writes them,
//! which puts `"kind"` after most fields), and both must name the same path.

use serde_json::{Value, json};
use tmav_scenario::{Scenario, ScenarioError, ScenarioSpec};

use crate::{fixture_spec, fixture_text};

/// paper-tethered as a JSON tree: it has every tagged object in a non-trivial variant
/// (plane ground, explicit gains, viscoelastic tether, sinusoidal disturbance).
fn document() -> Value {
    serde_json::from_str(&fixture_text("paper-tethered")).expect("fixture is JSON")
}

/// Compact JSON with `"kind"` first in every object, other keys sorted.
pub(crate) fn kind_first(value: &Value) -> String {
    match value {
        Value::Object(map) => {
            let mut keys: Vec<&String> = map.keys().collect();
            keys.sort_by_key(|key| (key.as_str() != "kind", key.as_str()));
            let entries: Vec<String> = keys
                .into_iter()
                .map(|key| format!("{}:{}", Value::String(key.clone()), kind_first(&map[key])))
                .collect();
            format!("{{{}}}", entries.join(","))
        }
        Value::Array(items) => {
            format!("[{}]", items.iter().map(kind_first).collect::<Vec<_>>().join(","))
        }
        scalar => scalar.to_string(),
    }
}

/// The errors for `text`, which must be refused.
pub(crate) fn errors_of(text: &str) -> Vec<ScenarioError> {
    match Scenario::from_json(text) {
        Ok(scenario) => panic!("accepted {:?}", scenario.name()),
        Err(errors) => errors,
    }
}

/// Exactly one error, at `path`, whose rule holds every one of `words`, and whose message is
/// `path: rule`.
pub(crate) fn assert_single(errors: &[ScenarioError], path: &str, words: &[&str]) {
    assert_eq!(errors.len(), 1, "expected one error at {path:?}, got {errors:#?}");
    let error = &errors[0];
    assert_eq!(error.path, path, "{error:?}");
    for word in words {
        assert!(error.rule.contains(word), "rule {:?} lacks {word:?}", error.rule);
    }
    let message = error.to_string();
    let expected =
        if path.is_empty() { error.rule.clone() } else { format!("{path}: {}", error.rule) };
    assert_eq!(message, expected);
}

/// `value` refused in both key orders with one error at `path` whose rule holds `words`.
pub(crate) fn refused_in_both_orders(value: &Value, path: &str, words: &[&str]) {
    for text in [kind_first(value), value.to_string()] {
        assert_single(&errors_of(&text), path, words);
    }
}

/// Edits the document, then checks both key orders.
fn refused(edit: impl Fn(&mut Value), path: &str, words: &[&str]) {
    let mut value = document();
    edit(&mut value);
    for (order, text) in [("kind first", kind_first(&value)), ("sorted", value.to_string())] {
        let errors = errors_of(&text);
        assert!(errors.len() == 1 && errors[0].path == path, "{order}: {errors:#?}");
        assert_single(&errors, path, words);
    }
}

/// Puts `literal` (text JSON cannot hold as a value, like `NaN`) at the place `edit` marks
/// with the string "@@".
fn refused_literal(edit: impl Fn(&mut Value), literal: &str, path: &str, words: &[&str]) {
    let mut value = document();
    edit(&mut value);
    for text in [kind_first(&value), serde_json::to_string_pretty(&value).expect("JSON")] {
        assert!(text.contains("\"@@\""), "the edit must mark a value");
        assert_single(&errors_of(&text.replace("\"@@\"", literal)), path, words);
    }
}

/// Validation of a spec built in code (for values JSON cannot carry, such as NaN).
fn refused_spec(edit: impl FnOnce(&mut ScenarioSpec), path: &str, words: &[&str]) {
    let mut spec = fixture_spec("paper-tethered");
    edit(&mut spec);
    match Scenario::from_spec(spec) {
        Ok(_) => panic!("accepted"),
        Err(errors) => assert_single(&errors, path, words),
    }
}

fn remove(value: &mut Value, pointer: &str, key: &str) {
    let object = value.pointer_mut(pointer).and_then(Value::as_object_mut).expect("an object");
    assert!(object.remove(key).is_some(), "{pointer}/{key} exists");
}

fn set(value: &mut Value, pointer: &str, new: Value) {
    *value.pointer_mut(pointer).unwrap_or_else(|| panic!("{pointer} exists")) = new;
}

fn insert(value: &mut Value, pointer: &str, key: &str, new: Value) {
    let object = value.pointer_mut(pointer).and_then(Value::as_object_mut).expect("an object");
    object.insert(key.to_owned(), new);
}

#[test]
fn the_fixture_used_here_is_valid_in_both_key_orders() {
    let value = document();
    for text in [kind_first(&value), value.to_string()] {
        assert!(Scenario::from_json(&text).is_ok());
    }
}

#[test]
fn missing_top_level_field() {
    refused(|v| remove(v, "", "vehicle"), "", &["missing field `vehicle`"]);
}

#[test]
fn missing_nested_field() {
    refused(|v| remove(v, "/vehicle", "mass"), "vehicle", &["missing field `mass`"]);
}

#[test]
fn missing_field_inside_a_tagged_object() {
    refused(|v| remove(v, "/tether", "diameter"), "tether", &["missing field `diameter`"]);
}

#[test]
fn missing_kind() {
    refused(|v| remove(v, "/disturbance", "kind"), "disturbance", &["missing field `kind`"]);
}

#[test]
fn unknown_kind() {
    refused(
        |v| set(v, "/tether/kind", json!("rope")),
        "tether.kind",
        &["unknown variant `rope`", "viscoelastic"],
    );
}

#[test]
fn unknown_top_level_field() {
    refused(|v| insert(v, "", "colour", json!("red")), "colour", &["unknown field `colour`"]);
}

#[test]
fn unknown_nested_field() {
    refused(
        |v| insert(v, "/simulation", "threads", json!(4)),
        "simulation.threads",
        &["unknown field `threads`"],
    );
}

#[test]
fn unknown_field_inside_a_tagged_object() {
    refused(
        |v| insert(v, "/tether", "colour", json!("red")),
        "tether.colour",
        &["unknown field `colour`"],
    );
}

#[test]
fn unknown_field_inside_a_nested_tagged_object() {
    refused(
        |v| insert(v, "/tether/winch", "max_speed", json!(1.0)),
        "tether.winch.max_speed",
        &["unknown field `max_speed`"],
    );
}

#[test]
fn unknown_field_inside_a_tagged_variant_with_fields() {
    refused(
        |v| insert(v, "/environment/ground", "slope", json!(0.1)),
        "environment.ground.slope",
        &["unknown field `slope`", "height"],
    );
}

#[test]
fn wrong_type() {
    refused(|v| set(v, "/vehicle/mass", json!("heavy")), "vehicle.mass", &["invalid type", "f64"]);
}

#[test]
fn wrong_type_in_an_array() {
    refused(
        |v| set(v, "/vehicle/inertia/1", json!(true)),
        "vehicle.inertia[1]",
        &["invalid type: boolean", "f64"],
    );
}

#[test]
fn wrong_type_of_an_enum_name() {
    refused(
        |v| set(v, "/simulation/integrator", json!("leapfrog")),
        "simulation.integrator",
        &["unknown variant `leapfrog`", "rk4"],
    );
}

#[test]
fn wrong_type_inside_a_tagged_object() {
    refused(
        |v| set(v, "/tether/tension_control/gain", json!("high")),
        "tether.tension_control.gain",
        &["invalid type", "f64"],
    );
    refused(
        |v| set(v, "/position_control/gains/k3", json!([1.0])),
        "position_control.gains.k3",
        &["invalid type: sequence", "f64"],
    );
    refused(
        |v| set(v, "/disturbance/amplitude/2", json!(null)),
        "disturbance.amplitude[2]",
        &["invalid type: null", "f64"],
    );
}

#[test]
fn wrong_type_inside_a_nested_tagged_object() {
    refused(
        |v| set(v, "/tether/winch", json!({"kind": "speed_limited", "max_speed": "fast"})),
        "tether.winch.max_speed",
        &["invalid type", "f64"],
    );
}

#[test]
fn nan_literal() {
    refused_literal(|v| set(v, "/vehicle/mass", json!("@@")), "NaN", "vehicle.mass", &["NaN"]);
    refused_literal(
        |v| set(v, "/tether/viscosity", json!("@@")),
        "-Infinity",
        "tether.viscosity",
        &["finite"],
    );
}

#[test]
fn number_overflowing_to_infinity() {
    refused_literal(
        |v| set(v, "/simulation/dt", json!("@@")),
        "1e999",
        "simulation.dt",
        &["number out of range", "finite"],
    );
    refused_literal(
        |v| set(v, "/tether/anchor/0", json!("@@")),
        "-1e400",
        "tether.anchor[0]",
        &["number out of range"],
    );
}

#[test]
fn not_a_number_built_in_code() {
    refused_spec(|s| s.vehicle.mass = f64::NAN, "vehicle.mass", &["positive and finite", "NaN"]);
    refused_spec(
        |s| s.vehicle.initial_position[2] = f64::NAN,
        "vehicle.initial_position[2]",
        &["finite", "NaN"],
    );
    refused_spec(
        |s| {
            let tmav_scenario::spec::TetherSpec::Viscoelastic(t) = &mut s.tether else {
                panic!("tethered")
            };
            t.initial_length = f64::INFINITY;
        },
        "tether.initial_length",
        &["positive and finite", "inf"],
    );
    refused_spec(
        |s| s.reference.waypoints[3].position[0] = f64::NEG_INFINITY,
        "reference.waypoints[3].position[0]",
        &["finite"],
    );
}

#[test]
fn non_positive_mass() {
    for mass in [0.0, -2.0] {
        refused(|v| set(v, "/vehicle/mass", json!(mass)), "vehicle.mass", &["must be positive"]);
    }
}

#[test]
fn non_positive_inertia() {
    refused(
        |v| set(v, "/vehicle/inertia/2", json!(0.0)),
        "vehicle.inertia[2]",
        &["must be positive"],
    );
    refused(
        |v| set(v, "/vehicle/inertia", json!([0.01, 0.01, 0.05])),
        "vehicle.inertia",
        &["triangle inequality"],
    );
}

#[test]
fn non_positive_step() {
    for dt in [0.0, -0.002] {
        refused(|v| set(v, "/simulation/dt", json!(dt)), "simulation.dt", &["must be positive"]);
    }
}

#[test]
fn non_positive_duration() {
    for duration in [0.0, -70.0] {
        refused(
            |v| set(v, "/simulation/duration", json!(duration)),
            "simulation.duration",
            &["must be positive"],
        );
    }
}

#[test]
fn duration_not_a_whole_number_of_steps() {
    refused(
        |v| set(v, "/simulation/duration", json!(70.001)),
        "simulation.duration",
        &["whole number of steps"],
    );
}

#[test]
fn thrust_min_not_below_thrust_max() {
    for (min, max) in [(40.0, 40.0), (30.0, 20.0)] {
        refused(
            |v| {
                set(v, "/vehicle/thrust_min", json!(min));
                set(v, "/vehicle/thrust_max", json!(max));
            },
            "vehicle.thrust_min",
            &["below vehicle.thrust_max"],
        );
    }
}

#[test]
fn tilt_max_outside_zero_to_ninety_degrees() {
    for tilt in [0.0, 90.0, -10.0, 135.0] {
        refused(
            |v| set(v, "/position_control/tilt_max_deg", json!(tilt)),
            "position_control.tilt_max_deg",
            &["strictly between 0 and 90"],
        );
    }
}

#[test]
fn non_positive_tether_length() {
    for length in [-10.0, 0.0] {
        refused(
            |v| set(v, "/tether/initial_length", json!(length)),
            "tether.initial_length",
            &["must be positive"],
        );
    }
}

#[test]
fn negative_tether_modulus() {
    for field in ["parallel_modulus", "series_modulus", "viscosity", "diameter"] {
        refused(
            |v| set(v, &format!("/tether/{field}"), json!(-1.0)),
            &format!("tether.{field}"),
            &["must be positive"],
        );
    }
}

#[test]
fn waypoint_times_out_of_order() {
    refused(
        |v| set(v, "/reference/waypoints/2/time", json!(10.0)),
        "reference.waypoints[2].time",
        &["increase strictly", "10 after 14"],
    );
    refused(
        |v| set(v, "/reference/waypoints/2/time", json!(14.0)),
        "reference.waypoints[2].time",
        &["increase strictly"],
    );
}

#[test]
fn first_waypoint_not_at_zero() {
    refused(
        |v| set(v, "/reference/waypoints/0/time", json!(0.5)),
        "reference.waypoints[0].time",
        &["first waypoint must start at time 0"],
    );
}

#[test]
fn no_waypoints() {
    refused(
        |v| set(v, "/reference/waypoints", json!([])),
        "reference.waypoints",
        &["at least one waypoint"],
    );
}

#[test]
fn sample_interval_not_a_multiple_of_the_step() {
    for interval in [0.003, 0.001, 0.0101] {
        refused(
            |v| set(v, "/output/sample_interval", json!(interval)),
            "output.sample_interval",
            &["whole multiple of simulation.dt"],
        );
    }
}

#[test]
fn bad_name() {
    for name in ["", "../escape", "a/b", ".hidden", "with space", "tab\tname", "ünïcode"] {
        refused(|v| set(v, "/name", json!(name)), "name", &["folder name"]);
    }
}

#[test]
fn overdamped_attitude_loop_too_fast_for_the_step() {
    refused(
        |v| {
            set(
                v,
                "/attitude_control",
                json!({"kind": "inner_loop", "natural_frequency": 200.0, "damping_ratio": 10.0}),
            )
        },
        "attitude_control.damping_ratio",
        &["fast pole", "> 0.5"],
    );
    refused(
        |v| {
            set(
                v,
                "/attitude_control",
                json!({"kind": "inner_loop", "natural_frequency": 300.0, "damping_ratio": 0.7}),
            )
        },
        "attitude_control.natural_frequency",
        &["natural_frequency * dt"],
    );
}

#[test]
fn every_broken_rule_is_reported_at_once() {
    let mut value = document();
    set(&mut value, "/vehicle/mass", json!(-1.0));
    set(&mut value, "/simulation/dt", json!(0.0));
    set(&mut value, "/position_control/tilt_max_deg", json!(95.0));
    let paths: Vec<String> = errors_of(&value.to_string()).into_iter().map(|e| e.path).collect();
    for path in ["vehicle.mass", "simulation.dt", "position_control.tilt_max_deg"] {
        assert!(paths.iter().any(|p| p == path), "{path} missing from {paths:?}");
    }
}

#[test]
fn text_that_is_not_json() {
    let errors = errors_of("{\"name\": \"x\",");
    assert_eq!(errors.len(), 1);
    assert!(errors[0].rule.contains("EOF") && errors[0].rule.contains("line 1"), "{:?}", errors[0]);
}

/// A truck on a straight 200-m road from rest to 5 m/s, its winch 1 m up.
fn truck() -> Value {
    json!({
        "kind": "ground_vehicle", "height": 1.0, "start_time": 0.0, "turn_radius": 20.0,
        "transition_length": 10.0, "max_acceleration": 1.0,
        "points": [{"position": [0.0, 0.0], "speed": 0.0}, {"position": [200.0, 0.0], "speed": 5.0}]
    })
}

#[test]
fn a_valid_moving_base_is_accepted() {
    let mut value = document();
    insert(&mut value, "", "base", truck());
    for text in [kind_first(&value), value.to_string()] {
        assert!(Scenario::from_json(&text).is_ok(), "{:?}", Scenario::from_json(&text).err());
    }
}

#[test]
fn base_path_with_fewer_than_two_points() {
    let mut base = truck();
    base["points"].as_array_mut().expect("points").truncate(1);
    refused(|v| insert(v, "", "base", base.clone()), "base.points", &["at least two points"]);
}

#[test]
fn base_speed_negative() {
    let mut base = truck();
    base["points"][1]["speed"] = json!(-2.0);
    refused(|v| insert(v, "", "base", base.clone()), "base.points[1].speed", &["non-negative"]);
}

#[test]
fn base_speed_not_finite() {
    let mut base = truck();
    base["points"][1]["speed"] = json!("@@");
    refused_literal(
        |v| insert(v, "", "base", base.clone()),
        "NaN",
        "base.points[1].speed",
        &["NaN"],
    );
}

#[test]
fn base_speed_beyond_the_divergence_bound() {
    let mut base = truck();
    base["points"][1]["speed"] = json!(2e4);
    refused(|v| insert(v, "", "base", base.clone()), "base.points[1].speed", &["at most 1e4"]);
}

#[test]
fn unknown_base_kind() {
    refused(
        |v| insert(v, "", "base", json!({"kind": "balloon"})),
        "base.kind",
        &["unknown variant `balloon`", "ground_vehicle", "ship"],
    );
}

/// paper-tethered's winch at the origin on a ship heaving by 0.5 m: it would dip below the
/// ground plane at z = 0.
#[test]
fn ship_waves_that_put_the_winch_below_the_ground() {
    let heave = json!([{"amplitude": 0.5, "angular_frequency": 0.8, "phase_deg": 0.0}]);
    let ship = json!({
        "kind": "ship", "position": [0.0, 0.0, 0.0], "heading_deg": 0.0, "speed": 0.0,
        "waves": {"kind": "listed", "surge": [], "sway": [], "heave": heave, "roll": [],
                  "pitch": [], "yaw": []}
    });
    refused(|v| insert(v, "", "base", ship.clone()), "base.waves", &["below", "ground"]);
}

/// A heave of 1e300 m is refused like any other, its lowest height written in scientific form
/// (it printed as a 300-digit number before).
#[test]
fn huge_waves_are_refused_with_a_readable_height() {
    let heave = json!([{"amplitude": 1e300, "angular_frequency": 0.8, "phase_deg": 0.0}]);
    let ship = json!({
        "kind": "ship", "position": [0.0, 0.0, 0.0], "heading_deg": 0.0, "speed": 0.0,
        "waves": {"kind": "listed", "surge": [], "sway": [], "heave": heave, "roll": [],
                  "pitch": [], "yaw": []}
    });
    refused(|v| insert(v, "", "base", ship.clone()), "base.waves", &["z = -1e300 m", "below"]);
}

/// A start time and ship angles of 1e300 ran (the start time) or were refused at
/// `tether.initial_length` (the heading): each is refused at its own field with its bound,
/// printed as 1e300.
#[test]
fn huge_base_times_and_angles_are_refused_at_their_field() {
    let mut late = truck();
    late["start_time"] = json!(1e300);
    refused(
        |v| insert(v, "", "base", late.clone()),
        "base.start_time",
        &["at most 1e9 s (tmav_base::MAX_START_TIME)", "got 1e300 s"],
    );
    let ship = |heading: f64, phase: f64| {
        let roll = json!([{"amplitude_deg": 2.0, "angular_frequency": 0.8, "phase_deg": phase}]);
        json!({
            "kind": "ship", "position": [0.0, 0.0, 0.0], "heading_deg": heading, "speed": 0.0,
            "waves": {"kind": "listed", "surge": [], "sway": [], "heave": [], "roll": roll,
                      "pitch": [], "yaw": []}
        })
    };
    let rule = ["within +-1e6 degrees (tmav_scenario::MAX_ANGLE_DEG)", "got 1e300"];
    refused(|v| insert(v, "", "base", ship(1e300, 0.0)), "base.heading_deg", &rule);
    refused(|v| insert(v, "", "base", ship(-1e300, 0.0)), "base.heading_deg", &["got -1e300"]);
    refused(|v| insert(v, "", "base", ship(0.0, 1e300)), "base.waves.roll[0].phase_deg", &rule);
    // A million degrees is allowed.
    let mut value = document();
    insert(&mut value, "", "base", ship(1e6, -1e6));
    assert!(Scenario::from_json(&value.to_string()).is_ok());
}

#[test]
fn acceleration_feedforward_to_the_paper_law() {
    refused(
        |v| {
            insert(v, "", "base", truck());
            insert(
                v,
                "/reference",
                "frame",
                json!({"kind": "base", "feedforward": "velocity_and_acceleration"}),
            );
        },
        "reference.frame.feedforward",
        &["paper", "velocity"],
    );
}

#[test]
fn unknown_reference_frame() {
    refused(
        |v| insert(v, "/reference", "frame", json!({"kind": "ship"})),
        "reference.frame.kind",
        &["unknown variant `ship`", "inertial", "base"],
    );
}
