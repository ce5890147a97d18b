//! Field paths into a scenario file (`tether.tension_control.setpoint`,
//! `reference.waypoints[1].position[2]`): parsing, looking up a field, setting a number (the
//! sweep axes) or any value (`cargo xtask run-scenario --set`).

use serde_json::{Number, Value};

/// One step of a path.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Step {
    Field(String),
    Index(usize),
}

/// A parsed path to a field of a scenario file: names joined by `.`, `[N]` for array elements,
/// as in `reference.waypoints[1].position[2]` (the syntax of the field paths in validation
/// errors). Displays as written.
///
/// ```
/// use tmav_sweep::FieldPath;
/// let mut scenario = serde_json::json!({"vehicle": {"mass": 2.0, "inertia": [0.03, 0.03, 0.05]}});
/// FieldPath::parse("vehicle.inertia[2]")?.set_value(&mut scenario, serde_json::json!(0.06))?;
/// assert_eq!(scenario["vehicle"]["inertia"][2], 0.06);
/// let missing = FieldPath::parse("vehicle.mas")?.set_value(&mut scenario, 1.into());
/// assert!(missing.is_err_and(|e| e.contains("has no field `mas`") && e.contains("mass")));
/// # Ok::<(), String>(())
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FieldPath {
    text: String,
    steps: Vec<Step>,
}

/// What a path points at in the base scenario.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum NumberKind {
    /// A JSON number with a fraction or exponent: any finite value may go there.
    Real,
    /// A JSON integer: whole values are written back as integers, so that an integer field
    /// of the schema still parses (a fraction there is refused by the scenario's parser).
    Integer,
}

impl FieldPath {
    /// Parses `name(.name|[index])*`, names being letters, digits and `_`; the error says
    /// how a path is written.
    pub fn parse(text: &str) -> Result<Self, String> {
        let syntax = || {
            format!(
                "{text:?} is not a field path: write names separated by '.', with [N] for array elements, as in \"reference.waypoints[1].position[2]\""
            )
        };
        let mut steps = Vec::new();
        let mut rest = text;
        let mut expect_name = true;
        while !rest.is_empty() {
            if expect_name {
                let end = rest.find(['.', '[']).unwrap_or(rest.len());
                let name = &rest[..end];
                if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
                    return Err(syntax());
                }
                steps.push(Step::Field(name.to_owned()));
                rest = &rest[end..];
                expect_name = false;
            } else if let Some(after) = rest.strip_prefix('.') {
                rest = after;
                expect_name = true;
            } else if let Some(after) = rest.strip_prefix('[') {
                let close = after.find(']').ok_or_else(syntax)?;
                let digits = &after[..close];
                if digits.is_empty() || !digits.chars().all(|c| c.is_ascii_digit()) {
                    return Err(syntax());
                }
                steps.push(Step::Index(digits.parse().map_err(|_| syntax())?));
                rest = &after[close + 1..];
            } else {
                return Err(syntax());
            }
        }
        if expect_name {
            // Empty, or ends with '.'.
            return Err(syntax());
        }
        Ok(Self { text: text.to_owned(), steps })
    }

    /// The path as written.
    #[must_use]
    pub fn as_str(&self) -> &str {
        &self.text
    }

    /// Replaces the value at this path in `document` by `value`, of any type (the scenario's
    /// validation judges it). The field must exist: the error names the first step that does
    /// not, and lists the fields or the number of elements found there.
    pub fn set_value(&self, document: &mut Value, value: Value) -> Result<(), String> {
        self.lookup(document)?;
        *self.walk_mut(document)? = value;
        Ok(())
    }

    /// Checks that the path names a number in `document`, saying what is there instead if not.
    pub(crate) fn number_kind(&self, document: &Value) -> Result<NumberKind, String> {
        match self.lookup(document)? {
            Value::Number(n) if n.is_f64() => Ok(NumberKind::Real),
            Value::Number(_) => Ok(NumberKind::Integer),
            other => Err(format!(
                "`{}` is {}, not a number: only numeric fields can be swept",
                self.text,
                describe(other)
            )),
        }
    }

    /// Whether the path names an integer in `document` (a whole-number field of a document
    /// serialised from a scenario: a seed, a count), or why it names no number.
    pub fn holds_integer(&self, document: &Value) -> Result<bool, String> {
        Ok(self.number_kind(document)? == NumberKind::Integer)
    }

    /// The value at this path, or why there is none.
    fn lookup<'a>(&self, document: &'a Value) -> Result<&'a Value, String> {
        let mut here = document;
        let mut walked = String::new();
        for step in &self.steps {
            let parent =
                if walked.is_empty() { "the scenario".to_owned() } else { format!("`{walked}`") };
            here = match (step, here) {
                (Step::Field(name), Value::Object(map)) => match map.get(name) {
                    Some(child) => child,
                    None => {
                        let fields: Vec<&str> = map.keys().map(String::as_str).collect();
                        let variant = match map.get("kind") {
                            Some(Value::String(kind)) => format!(" (it is of kind {kind:?})"),
                            _ => String::new(),
                        };
                        return Err(format!(
                            "{parent} has no field `{name}`{variant}; its fields are: {}",
                            fields.join(", ")
                        ));
                    }
                },
                (Step::Index(index), Value::Array(items)) => match items.get(*index) {
                    Some(child) => child,
                    None => {
                        return Err(format!(
                            "{parent} has {} elements, so there is no element [{index}]",
                            items.len()
                        ));
                    }
                },
                (Step::Field(name), other) => {
                    return Err(format!(
                        "{parent} is {}, not an object, so it has no field `{name}`",
                        describe(other)
                    ));
                }
                (Step::Index(index), other) => {
                    return Err(format!(
                        "{parent} is {}, not an array, so it has no element [{index}]",
                        describe(other)
                    ));
                }
            };
            match step {
                Step::Field(name) if walked.is_empty() => walked.push_str(name),
                Step::Field(name) => {
                    walked.push('.');
                    walked.push_str(name);
                }
                Step::Index(index) => walked.push_str(&format!("[{index}]")),
            }
        }
        Ok(here)
    }

    /// The value at this path, to change it.
    fn walk_mut<'a>(&self, document: &'a mut Value) -> Result<&'a mut Value, String> {
        let mut here = document;
        for step in &self.steps {
            here = match (step, here) {
                (Step::Field(name), Value::Object(map)) => map.get_mut(name),
                (Step::Index(index), Value::Array(items)) => items.get_mut(*index),
                _ => None,
            }
            .ok_or_else(|| format!("`{}` does not exist in this scenario", self.text))?;
        }
        Ok(here)
    }

    /// Sets the number at this path. The path must have passed [`FieldPath::number_kind`] on
    /// a document of the same shape; `value` must be finite.
    pub(crate) fn set(
        &self,
        document: &mut Value,
        value: f64,
        kind: NumberKind,
    ) -> Result<(), String> {
        let here = self.walk_mut(document)?;
        let number = match kind {
            // Whole values of magnitude below 2^53 are exact in both representations.
            NumberKind::Integer
                if value.fract() == 0.0 && value.abs() < 9.007_199_254_740_992e15 =>
            {
                Number::from(value as i64)
            }
            // Written `2` in the base but an `f64` in the schema, or an integer field: the
            // scenario's parser decides, and refuses a fraction for an integer field.
            NumberKind::Integer | NumberKind::Real => Number::from_f64(value).ok_or_else(|| {
                format!("`{}` cannot hold the non-finite value {value}", self.text)
            })?,
        };
        *here = Value::Number(number);
        Ok(())
    }
}

impl std::fmt::Display for FieldPath {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.text)
    }
}

/// Puts `value` at the numeric field `path` of a scenario document, as a sweep's axis does
/// (for programs that vary a scenario by hand): the path's syntax is checked, the field must
/// exist and hold a number, and an integer field takes a whole value as an integer. The
/// error names what is wrong with the path or the value; the document is then unchanged.
///
/// ```
/// let mut document = serde_json::json!({"tether": {"tension_control": {"setpoint": 5.0}}});
/// tmav_sweep::set_field(&mut document, "tether.tension_control.setpoint", 3.0)?;
/// assert_eq!(document["tether"]["tension_control"]["setpoint"], 3.0);
/// assert!(tmav_sweep::set_field(&mut document, "tether.winch", 1.0).is_err());
/// # Ok::<(), String>(())
/// ```
pub fn set_field(document: &mut Value, path: &str, value: f64) -> Result<(), String> {
    let path = FieldPath::parse(path)?;
    let kind = path.number_kind(document)?;
    if !value.is_finite() {
        return Err(format!("`{path}` must be set to a finite number, got {value}"));
    }
    path.set(document, value, kind)
}

fn describe(value: &Value) -> String {
    match value {
        Value::Null => "null".to_owned(),
        Value::Bool(b) => format!("the boolean {b}"),
        Value::Number(n) => format!("the number {n}"),
        Value::String(s) => format!("the string {s:?}"),
        Value::Array(items) => format!("an array of {} elements", items.len()),
        Value::Object(_) => "an object".to_owned(),
    }
}

#[cfg(test)]
mod tests;
