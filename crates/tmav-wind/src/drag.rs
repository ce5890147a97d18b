//! Aerodynamic drag from a relative air velocity.

use glam::DVec3;

/// Quadratic drag `F = 1/2 rho CdA |v| v` (N) of a bluff body in air of density `air_density`
/// (kg/m^3) moving through air with relative velocity `air_relative` = air velocity minus
/// body velocity (m/s); `drag_area` is the drag coefficient times the reference area (m^2). The
/// force points along the relative air velocity: wind pushes, and motion through still air brakes.
///
/// ```
/// use tmav_wind::glam::DVec3;
/// let force = tmav_wind::quadratic_drag(1.225, 0.1, DVec3::new(10.0, 0.0, 0.0));
/// assert!((force.x - 0.5 * 1.225 * 0.1 * 100.0).abs() < 1e-12);
/// ```
#[must_use]
#[inline]
pub fn quadratic_drag(air_density: f64, drag_area: f64, air_relative: DVec3) -> DVec3 {
    air_relative * (0.5 * air_density * drag_area * air_relative.length())
}
