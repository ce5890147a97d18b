//! Field path parsing and lookup.

use serde_json::json;

use super::{FieldPath, NumberKind};

fn document() -> serde_json::Value {
    json!({
        "vehicle": {"mass": 2.0, "inertia": [0.03, 0.03, 0.05]},
        "tether": {"kind": "none"},
        "reference": {"waypoints": [{"time": 0.0, "position": [1.0, 2.0, 3.0]}]},
        "count": 4,
        "name": "x"
    })
}

#[test]
fn paths_with_fields_and_indices_parse() {
    for text in
        ["vehicle.mass", "vehicle.inertia[2]", "reference.waypoints[0].position[1]", "count"]
    {
        assert_eq!(FieldPath::parse(text).map(|p| p.as_str().to_owned()), Ok(text.to_owned()));
    }
}

#[test]
fn malformed_paths_are_refused() {
    for text in [
        "",
        ".",
        "vehicle.",
        ".mass",
        "vehicle..mass",
        "vehicle[",
        "vehicle[]",
        "vehicle[x]",
        "vehicle mass",
        "a[0]b",
        "a/b",
    ] {
        assert!(FieldPath::parse(text).is_err(), "{text:?} should be refused");
    }
}

#[test]
fn lookups_tell_reals_from_integers() {
    let doc = document();
    let kind = |text: &str| FieldPath::parse(text).and_then(|p| p.number_kind(&doc));
    assert_eq!(kind("vehicle.mass"), Ok(NumberKind::Real));
    assert_eq!(kind("reference.waypoints[0].position[2]"), Ok(NumberKind::Real));
    assert_eq!(kind("count"), Ok(NumberKind::Integer));
    let integer = |text: &str| FieldPath::parse(text).and_then(|p| p.holds_integer(&doc));
    assert_eq!((integer("count"), integer("vehicle.mass")), (Ok(true), Ok(false)));
    assert!(integer("name").is_err());
}

#[test]
fn lookup_errors_say_what_is_there() {
    let doc = document();
    let error = |text: &str| FieldPath::parse(text).and_then(|p| p.number_kind(&doc)).unwrap_err();
    assert!(
        error("vehicle.weight")
            .contains("`vehicle` has no field `weight`; its fields are: inertia, mass")
    );
    assert!(error("tether.setpoint").contains("(it is of kind \"none\")"));
    assert!(error("vehicle.inertia[3]").contains("has 3 elements"));
    assert!(error("vehicle").contains("is an object, not a number"));
    assert!(error("name").contains("the string \"x\", not a number"));
    assert!(error("vehicle.mass.x").contains("is the number 2.0, not an object"));
}

#[test]
fn set_replaces_the_number_and_writes_whole_values_of_integers_as_integers() {
    let mut doc = document();
    let mass =
        FieldPath::parse("reference.waypoints[0].position[1]").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(mass.set(&mut doc, -7.25, NumberKind::Real), Ok(()));
    assert_eq!(doc["reference"]["waypoints"][0]["position"][1], json!(-7.25));
    let count = FieldPath::parse("count").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(count.set(&mut doc, 9.0, NumberKind::Integer), Ok(()));
    assert_eq!(doc["count"], json!(9));
    assert_eq!(count.set(&mut doc, 9.5, NumberKind::Integer), Ok(()));
    assert_eq!(doc["count"], json!(9.5));
    assert!(mass.set(&mut doc, f64::NAN, NumberKind::Real).is_err());
}

#[test]
fn set_value_replaces_any_value_and_refuses_a_missing_field() {
    let mut doc = document();
    let tether = FieldPath::parse("tether").unwrap_or_else(|e| panic!("{e}"));
    let lumped = json!({"kind": "lumped", "nodes": 10});
    assert_eq!(tether.set_value(&mut doc, lumped.clone()), Ok(()));
    assert_eq!(doc["tether"], lumped);
    let name = FieldPath::parse("name").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(name.set_value(&mut doc, json!("renamed")), Ok(()));
    assert_eq!(doc["name"], json!("renamed"));
    let before = doc.clone();
    let missing = FieldPath::parse("vehicle.inertia[5]").unwrap_or_else(|e| panic!("{e}"));
    let error = missing.set_value(&mut doc, json!(1.0)).unwrap_err();
    assert!(error.contains("has 3 elements, so there is no element [5]"), "{error}");
    assert_eq!(doc, before, "a refused path changes nothing");
}
