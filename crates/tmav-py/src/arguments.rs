//! Whole-number arguments checked at the boundary. PyO3's own conversion takes `True` as 1
//! and answers a float with "'float' object cannot be interpreted as an integer", naming
//! neither the argument nor the rule; these name both.

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyBool;

/// `value` as a whole number in `range`: a Python int or anything with `__index__` (NumPy's
/// integers). A bool, a float or any other type is a `TypeError`, a whole number outside the
/// range a `ValueError`; both read `{name} must be {rule}, got {value!r}`.
pub(crate) fn whole_number(
    value: &Bound<'_, PyAny>,
    name: &str,
    range: std::ops::RangeInclusive<usize>,
    rule: &str,
) -> PyResult<usize> {
    let refusal = || {
        let got = value.repr().map_or_else(|_| "?".to_owned(), |r| r.to_string());
        format!("{name} must be {rule}, got {got}")
    };
    // A bool is an int to Python, but `threads=True` is a slip, not the number 1.
    if value.is_instance_of::<PyBool>() {
        return Err(PyTypeError::new_err(refusal()));
    }
    let Ok(index) = value.call_method0("__index__") else {
        return Err(PyTypeError::new_err(refusal()));
    };
    // An int too large for i128 is out of any range here as surely as -1 is.
    index
        .extract::<i128>()
        .ok()
        .and_then(|n| usize::try_from(n).ok())
        .filter(|n| range.contains(n))
        .ok_or_else(|| PyValueError::new_err(refusal()))
}
