//! Numbers in messages (and the Python package's reprs) as people read them. Rust's `{}` writes 1e300 as a 1 and 300
//! zeros (and 1e-300 with 300 zeros after the point); [`Readable`] writes a number that
//! large or small in exponent form (`1e300`, `5.0e-301`), as Python's `repr` does from 1e16
//! and below 1e-4, and every other number exactly as `{}` does, so messages stay as they were.

use std::fmt;

/// A float as a message shows it: in exponent form (`1e300`, `5.0e-301`) from 1e16 up and below
/// 1e-4 in magnitude, as Python's `repr` does, and otherwise exactly as `{}` writes it.
pub struct Readable(pub f64);

impl fmt::Display for Readable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x == 0.0 || !x.is_finite() || (1e-4..1e16).contains(&x.abs()) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Readable;

    /// Exponent form exactly where Python's `repr` switches to it; `{}`'s text elsewhere.
    #[test]
    fn huge_and_tiny_numbers_are_written_with_an_exponent_and_others_as_before() {
        let shown = |x: f64| Readable(x).to_string();
        assert_eq!(shown(1e300), "1e300");
        assert_eq!(shown(-1.5e300), "-1.5e300");
        assert_eq!(shown(5.017322831559519e-301), "5.017322831559519e-301");
        assert_eq!(shown(1e16), "1e16");
        assert_eq!(shown(9.999e15), "9999000000000000");
        assert_eq!(shown(1e-4), "0.0001");
        assert_eq!(shown(9e-5), "9e-5");
        assert_eq!(shown(194e6), "194000000");
        assert_eq!(shown(0.01), "0.01");
        assert_eq!(shown(0.0), "0");
        assert_eq!(shown(-0.0), "-0");
        assert_eq!(shown(f64::NAN), "NaN");
        assert_eq!(shown(f64::NEG_INFINITY), "-inf");
    }
}
