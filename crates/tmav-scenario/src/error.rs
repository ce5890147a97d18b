//! Why a scenario file was refused: each rule broken, and all of them together.

/// A scenario was refused: the field path (`vehicle.mass`, `reference.waypoints[2].time`)
/// and the rule it broke.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScenarioError {
    /// Path of the offending field in the scenario file; empty for the whole document.
    pub path: String,
    /// The rule, with the value found.
    pub rule: String,
}

impl ScenarioError {
    pub(crate) fn new(path: impl Into<String>, rule: impl Into<String>) -> Self {
        Self { path: path.into(), rule: rule.into() }
    }
}

impl std::fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.path.is_empty() {
            write!(f, "{}", self.rule)
        } else {
            write!(f, "{}: {}", self.path, self.rule)
        }
    }
}

impl std::error::Error for ScenarioError {}

/// All the refusals of one scenario (what [`Scenario::from_json`](crate::Scenario::from_json) and
/// [`Scenario::from_spec`](crate::Scenario::from_spec) return as a `Vec`), as one
/// `std::error::Error`, so `?` carries them into a `Box<dyn Error>`:
/// `Scenario::from_json(text).map_err(ScenarioErrors)?`. Its message has one line per
/// refusal, `path: rule`, in the order found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScenarioErrors(pub Vec<ScenarioError>);

impl From<Vec<ScenarioError>> for ScenarioErrors {
    fn from(errors: Vec<ScenarioError>) -> Self {
        Self(errors)
    }
}

impl std::fmt::Display for ScenarioErrors {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (index, error) in self.0.iter().enumerate() {
            if index > 0 {
                writeln!(f)?;
            }
            write!(f, "{error}")?;
        }
        Ok(())
    }
}

impl std::error::Error for ScenarioErrors {}
