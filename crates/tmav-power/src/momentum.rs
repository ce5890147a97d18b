//! Momentum theory of one rotor: the induced velocity from Glauert's equation and the shaft
//! power, with a figure of merit for the losses (Leishman, *Principles of Helicopter
//! Aerodynamics*, 2nd ed., 2006, ch. 2).
//!
//! With `v_h = sqrt(T / (2 rho A))` the hover induced velocity, `V_a` the air's speed through
//! the disc against the thrust (positive in climb) and `V_e` its speed in the disc plane,
//! Glauert's equation `v_i = v_h^2 / sqrt(V_e^2 + (V_a + v_i)^2)` gives the induced velocity;
//! in axial flight (`V_e = 0`, `V_a = V_c >= 0`) it is the climb solution
//! `v_i = -V_c/2 + sqrt((V_c/2)^2 + v_h^2)`, in fast edgewise flow `v_i -> v_h^2 / V_e`.
//! The shaft power is `P = T (v_i / FM + V_a)`: the ideal induced power divided by the figure
//! of merit (the hover losses, taken proportional to the induced power in every flight state)
//! plus the ideal work `T V_a` done against the through-flow (climb, or the propulsive part in
//! wind); never negative (no regeneration). In hover it is D20's `T^{3/2} / (FM sqrt(2 rho A))`.

use glam::DVec3;

use crate::error::{PowerError, fraction, positive};

/// The air's velocity relative to a rotor disc, split along and across its thrust axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiscInflow {
    /// Speed of the air through the disc against the thrust direction, m/s: positive in climb
    /// and when a disc tilted into the wind meets it from the thrust side; negative in descent.
    pub axial: f64,
    /// Speed of the air in the disc plane, m/s (non-negative).
    pub edgewise: f64,
}

impl DiscInflow {
    /// Still air around a hovering rotor.
    pub const HOVER: Self = Self { axial: 0.0, edgewise: 0.0 };

    /// From the air velocity relative to the rotor (wind minus the rotor's velocity, m/s) and
    /// the unit thrust axis, both in the same frame.
    ///
    /// ```
    /// use tmav_power::glam::DVec3;
    /// use tmav_power::DiscInflow;
    /// // Climbing at 2 m/s in still air: the air comes down through the disc at 2 m/s.
    /// let inflow = DiscInflow::from_air_velocity(DVec3::new(0.0, 0.0, -2.0), DVec3::Z);
    /// assert!((inflow.axial - 2.0).abs() < 1e-12 && inflow.edgewise.abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn from_air_velocity(air_relative: DVec3, thrust_axis: DVec3) -> Self {
        let along = air_relative.dot(thrust_axis);
        let edgewise = (air_relative - along * thrust_axis).length();
        Self { axial: -along, edgewise }
    }
}

/// One rotor's disc for momentum theory: its area and figure of merit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotorDisc {
    disc_area: f64,
    figure_of_merit: f64,
}

impl RotorDisc {
    /// A disc of `disc_area` (m^2, positive) and figure of merit in `(0, 1]` (0.6-0.8 for
    /// small propellers: ideal over actual shaft power in hover).
    pub fn new(disc_area: f64, figure_of_merit: f64) -> Result<Self, PowerError> {
        positive("disc_area", disc_area)?;
        fraction("figure_of_merit", figure_of_merit)?;
        Ok(Self { disc_area, figure_of_merit })
    }

    /// A disc of diameter `diameter` (m): area `pi d^2 / 4`.
    pub fn from_diameter(diameter: f64, figure_of_merit: f64) -> Result<Self, PowerError> {
        positive("diameter", diameter)?;
        Self::new(std::f64::consts::FRAC_PI_4 * diameter * diameter, figure_of_merit)
    }

    /// Disc area `A`, m^2.
    #[must_use]
    pub fn disc_area(&self) -> f64 {
        self.disc_area
    }

    /// Figure of merit `FM`.
    #[must_use]
    pub fn figure_of_merit(&self) -> f64 {
        self.figure_of_merit
    }

    /// Hover induced velocity `v_h = sqrt(T / (2 rho A))`, m/s, at thrust `thrust` (N, >= 0)
    /// in air of density `air_density` (kg/m^3, > 0).
    #[must_use]
    #[inline]
    pub fn hover_induced_velocity(&self, thrust: f64, air_density: f64) -> f64 {
        debug_assert!(thrust >= 0.0 && air_density > 0.0);
        (thrust.max(0.0) / (2.0 * air_density * self.disc_area)).sqrt()
    }

    /// Induced velocity `v_i`, m/s: Glauert's equation (see [`induced_velocity`]).
    #[must_use]
    pub fn induced_velocity(&self, thrust: f64, air_density: f64, inflow: DiscInflow) -> f64 {
        induced_velocity(self.hover_induced_velocity(thrust, air_density), inflow)
    }

    /// Shaft power `T (v_i / FM + V_a)`, W, never negative.
    ///
    /// ```
    /// use tmav_power::{DiscInflow, RotorDisc};
    /// let disc = RotorDisc::new(0.05, 0.7)?;
    /// // D20 in hover: T^{3/2} / (FM sqrt(2 rho A)).
    /// let p = disc.shaft_power(5.0, 1.225, DiscInflow::HOVER);
    /// let d20 = 5.0_f64.powf(1.5) / (0.7 * (2.0 * 1.225 * 0.05_f64).sqrt());
    /// assert!((p - d20).abs() < 1e-12 * d20);
    /// # Ok::<(), tmav_power::PowerError>(())
    /// ```
    #[must_use]
    pub fn shaft_power(&self, thrust: f64, air_density: f64, inflow: DiscInflow) -> f64 {
        let v_i = self.induced_velocity(thrust, air_density, inflow);
        (thrust * (v_i / self.figure_of_merit + inflow.axial)).max(0.0)
    }
}

/// The induced velocity `v_i` (m/s) of a disc whose hover induced velocity is
/// `hover_induced_velocity` (m/s), in the inflow `inflow`: the largest root of Glauert's
/// equation `v_i^2 (V_e^2 + (V_a + v_i)^2) = v_h^4`.
///
/// The root is unique when `V_a >= 0` or `8 V_e^2 >= V_a^2` (then the left side grows with
/// `v_i`): climb, hover, edgewise flow, and any disc tilted less than 70 degrees from the
/// horizontal wind. Otherwise (steep descent) the equation can have three roots and the
/// largest is the one continuous with hover; there, between hover and a descent of `2 v_h`,
/// momentum theory does not describe the flow (the vortex-ring state) and the value is only an
/// approximation (docs/power.md).
///
/// ```
/// use tmav_power::{DiscInflow, induced_velocity};
/// let climb = DiscInflow { axial: 3.0, edgewise: 0.0 };
/// let exact = -1.5 + (1.5_f64 * 1.5 + 4.0 * 4.0).sqrt();
/// assert!((induced_velocity(4.0, climb) - exact).abs() < 1e-12);
/// ```
#[must_use]
pub fn induced_velocity(hover_induced_velocity: f64, inflow: DiscInflow) -> f64 {
    let v_h = hover_induced_velocity;
    if v_h <= 0.0 {
        return 0.0;
    }
    let glauert = Glauert { a: inflow.axial / v_h, e: inflow.edgewise / v_h };
    let (low, high) = glauert.bracket();
    v_h * increasing_root(|x| glauert.residual(x), low, high, |x| glauert.slope(x))
}

/// Glauert's equation in units of `v_h`: `f(x) = x^2 (e^2 + (a + x)^2) - 1` with `a = V_a / v_h`,
/// `e = V_e / v_h`.
struct Glauert {
    a: f64,
    e: f64,
}

impl Glauert {
    #[inline]
    fn residual(&self, x: f64) -> f64 {
        let (a, e) = (self.a, self.e);
        x * x * (e * e + (a + x) * (a + x)) - 1.0
    }

    #[inline]
    fn slope(&self, x: f64) -> f64 {
        let (a, e) = (self.a, self.e);
        2.0 * x * (e * e + (a + x) * (a + x)) + 2.0 * x * x * (a + x)
    }

    /// `(low, high)` with `f(low) <= 0 <= f(high)` and `f` increasing between them, around the
    /// largest root (see [`induced_velocity`]).
    fn bracket(&self) -> (f64, f64) {
        let (a, e) = (self.a, self.e);
        let high = 1.0 + (-a).max(0.0);
        if a >= 0.0 || 8.0 * e * e >= a * a {
            return (0.0, high);
        }
        // f' = 0 where 2x^2 + 3ax + a^2 + e^2 = 0: a local maximum at x_max, minimum at x_min.
        let root = (a * a - 8.0 * e * e).sqrt();
        let x_min = (-3.0 * a + root) / 4.0;
        let x_max = (-3.0 * a - root) / 4.0;
        if self.residual(x_min) <= 0.0 { (x_min, high) } else { (0.0, x_max) }
    }
}

/// The root of `f`, increasing on `[low, high]` with `f(low) <= 0 <= f(high)`, by Newton's
/// method from `high` kept inside the bracket (bisection when a step leaves it).
fn increasing_root(
    f: impl Fn(f64) -> f64,
    mut low: f64,
    mut high: f64,
    derivative: impl Fn(f64) -> f64,
) -> f64 {
    let mut x = high;
    for _ in 0..200 {
        let value = f(x);
        if value == 0.0 {
            return x;
        }
        if value > 0.0 {
            high = x;
        } else {
            low = x;
        }
        let slope = derivative(x);
        let newton = x - value / slope;
        // Converged: a step within rounding of `x`. Tested before the bracket, since such a
        // step lands on `high` itself (just set to `x`), which the bracket test refuses, and
        // bisection would then walk back to the same root from `low` in some fifty halvings.
        if slope > 0.0 && (newton - x).abs() <= 4.0 * f64::EPSILON * x.abs() {
            return newton;
        }
        let next =
            if slope > 0.0 && newton > low && newton < high { newton } else { 0.5 * (low + high) };
        if (next - x).abs() <= 4.0 * f64::EPSILON * x.abs() || high - low <= f64::EPSILON * high {
            return next;
        }
        x = next;
    }
    x
}

#[cfg(test)]
mod tests;
