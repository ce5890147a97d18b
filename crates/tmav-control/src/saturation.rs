//! Norm saturation that stays finite for any finite input.

use glam::DVec2;

/// `v` if `|v| <= limit`, else `limit * v/|v|` (eq. 21). Finite for every finite `v`, also
/// when `|v|` overflows, because the direction is taken from a rescaled copy.
///
/// ```
/// use tmav_control::glam::DVec2;
/// let v = tmav_control::clamp_norm(DVec2::new(3.0, 4.0), 0.5);
/// assert!((v - DVec2::new(0.3, 0.4)).length() < 1e-12);
/// ```
#[must_use]
#[inline]
pub fn clamp_norm(v: DVec2, limit: f64) -> DVec2 {
    let norm = v.length();
    if norm <= limit {
        return v;
    }
    if norm.is_finite() {
        return v * (limit / norm);
    }
    let scale = v.abs().max_element();
    if !scale.is_finite() || scale == 0.0 {
        return DVec2::ZERO;
    }
    let unit = (v / scale).normalize_or_zero();
    unit * limit
}
