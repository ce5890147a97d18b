//! A controller's static model of a heavy tether: the elastic catenary from the winch to the
//! vehicle, with the part that lies on the ground when the winch-end tension is too low to lift
//! it.
//!
//! A tether of weight `w` per metre hanging from an anchor to a point `a` away horizontally
//! and `b` above is a catenary of parameter `c = H / w` (`H` its horizontal tension):
//! `L^2 = b^2 + (2 c sinh(a / 2c))^2`. Along it the tension rises with height,
//! `T = T_winch + w z`, so the vehicle carries `T_winch + w b`; with `u1` the slope parameter
//! at the anchor (`tan` of the tether's angle there is `sinh u1`,
//! `u1 = atanh(b / L) - a / 2c`), `T_winch = H cosh u1`. When `u1 < 0` the catenary would dip
//! below the anchor; the model takes the ground to be at the anchor's level (a winch on the
//! ground), so the tether lies on it instead: a straight stretch
//! carrying `H` (frictionless), then a catenary from its vertex on the ground to the vehicle,
//! `b = c (cosh u - 1)`, `L = (a - c u) + c sinh u`. The two shapes meet at `u1 = 0`.
//!
//! [`HangingTether::deployed_length`] inverts this: the unstretched length at which the
//! static tether carries a given winch-end tension. A winch law that reels towards that length
//! regulates the tension through the tether's geometry (its sag), which for a sagging tether
//! is a spring some hundred times softer than its elasticity: a tension feedback gain tuned
//! on the elastic stiffness would take a minute to act.

use crate::error::{ControlError, positive};

/// What a controller knows of a heavy tether.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HangingTether {
    /// Weight per unit length, `mu g`, N/m.
    pub weight_per_length: f64,
    /// Axial stiffness `EA` at rest (the static modulus times the section), N.
    pub axial_stiffness: f64,
}

impl HangingTether {
    /// Validates: positive weight and stiffness.
    pub fn new(weight_per_length: f64, axial_stiffness: f64) -> Result<Self, ControlError> {
        positive("weight_per_length", weight_per_length)?;
        positive("axial_stiffness", axial_stiffness)?;
        Ok(Self { weight_per_length, axial_stiffness })
    }

    /// The tension at the vehicle end, N, when the winch end carries `winch_tension` and the
    /// vehicle is `rise` metres above the anchor: the static tension rises by `w` per metre.
    #[must_use]
    #[inline]
    pub fn vehicle_tension(&self, winch_tension: f64, rise: f64) -> f64 {
        winch_tension + self.weight_per_length * rise
    }

    /// The tether's axial wave impedance `sqrt(EA mu)`, N s/m, with `mu = w / gravity`: the
    /// tension a sudden change of the reel speed by 1 m/s makes at the winch before the wave
    /// it sends up the tether comes back.
    #[must_use]
    #[inline]
    pub fn wave_impedance(&self, gravity: f64) -> f64 {
        (self.axial_stiffness * self.weight_per_length / gravity).sqrt()
    }

    /// The static shape carrying the horizontal tension `horizontal` (N, positive) from the
    /// anchor to a point `span` away horizontally and `rise` above: its stretched length and
    /// its winch-end tension.
    #[must_use]
    fn shape(&self, span: f64, rise: f64, horizontal: f64) -> (f64, f64) {
        let c = horizontal / self.weight_per_length;
        let half = span / (2.0 * c);
        let chord_factor = 2.0 * c * half.sinh();
        let length = rise.hypot(chord_factor);
        let mid = (rise / length).atanh();
        let u1 = mid - half;
        if u1 >= 0.0 || rise <= 0.0 {
            (length, horizontal * u1.cosh())
        } else {
            // Vertex on the ground: the rest of the span lies there.
            let u = (1.0 + rise / c).acosh();
            let lying = (span - c * u).max(0.0);
            (lying + c * u.sinh(), horizontal)
        }
    }

    /// The unstretched deployed length, m, at which the static tether from the anchor to a
    /// point `span` metres away horizontally and `rise` metres above carries
    /// `winch_tension` (N, positive) at the winch. The horizontal tension `H` is the root of
    /// `T_winch(H) = winch_tension` in `(0, winch_tension]` (`T_winch >= H`, and it grows with
    /// `H`): `H = winch_tension` when that shape already lies on the ground (`T_winch = H`
    /// there), otherwise the Illinois variant of regula falsi on the bracket, to 1e-12
    /// relative (up to seven evaluations where bisection takes forty). The elastic stretch is
    /// taken at the mean of the two end tensions.
    #[must_use]
    pub fn deployed_length(&self, span: f64, rise: f64, winch_tension: f64) -> f64 {
        let winch_tension = winch_tension.max(f64::MIN_POSITIVE);
        let top = self.vehicle_tension(winch_tension, rise);
        let stretch = 1.0 + 0.5 * (winch_tension + top) / self.axial_stiffness;
        if span <= 1e-9 * rise.abs().max(1.0) {
            // Vertical: straight, whatever the tension.
            return rise.abs() / stretch;
        }
        let (length_at_high, tension_at_high) = self.shape(span, rise, winch_tension);
        let excess_at_high = tension_at_high - winch_tension;
        if excess_at_high <= 0.0 {
            return length_at_high / stretch;
        }
        // g(H) = T_winch(H) - T: g(0+) = -T (a slack-enough tether lies on the ground), g(T) > 0.
        let (mut low, mut g_low) = (0.0, -winch_tension);
        let (mut high, mut g_high) = (winch_tension, excess_at_high);
        let mut side = 0i8;
        let mut root = 0.5 * (low + high);
        for _ in 0..100 {
            root = (low * g_high - high * g_low) / (g_high - g_low);
            if !(root > low && root < high) {
                root = 0.5 * (low + high);
            }
            let g = self.shape(span, rise, root).1 - winch_tension;
            if g.abs() <= 1e-13 * winch_tension {
                break;
            }
            if g < 0.0 {
                low = root;
                g_low = g;
                if side == -1 {
                    g_high *= 0.5;
                }
                side = -1;
            } else {
                high = root;
                g_high = g;
                if side == 1 {
                    g_low *= 0.5;
                }
                side = 1;
            }
            if (high - low) <= 1e-12 * high {
                root = 0.5 * (low + high);
                break;
            }
        }
        self.shape(span, rise, root).0 / stretch
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tether() -> HangingTether {
        HangingTether::new(0.08 * 9.796, 15_000.0).unwrap()
    }

    /// The catenary through both ends with the found horizontal tension has the asked
    /// winch-end tension: checked by integrating the shape's arc length numerically from the
    /// closed-form height `z(x) = c cosh((x - x0)/c) + k` (independent of the length formula).
    /// Tolerance 1e-6 m: Simpson's rule with 20 000 panels on a smooth integrand.
    #[test]
    fn length_matches_the_integrated_arc_length() {
        let t = HangingTether { axial_stiffness: f64::INFINITY, ..tether() };
        for (span, rise, tension) in [(6.0, 8.0, 5.0), (9.0, 4.0, 20.0), (3.0, 9.0, 2.0)] {
            let length = t.deployed_length(span, rise, tension);
            // Recover H from the length: bisection on the closed form of the chord factor.
            let w = t.weight_per_length;
            let (mut lo, mut hi) = (1e-6, 1e4);
            for _ in 0..200 {
                let h = 0.5 * (lo + hi);
                let c = h / w;
                let l = rise.hypot(2.0 * c * (span / (2.0 * c)).sinh());
                if l > length { lo = h } else { hi = h }
            }
            let c = 0.5 * (lo + hi) / w;
            let mid = (rise / length).atanh();
            let x0 = span / 2.0 - c * mid;
            let n = 20_000;
            let f = |x: f64| ((x - x0) / c).sinh().hypot(1.0);
            let hstep = span / n as f64;
            let mut s = f(0.0) + f(span);
            for i in 1..n {
                s += if i % 2 == 1 { 4.0 } else { 2.0 } * f(i as f64 * hstep);
            }
            let arc = s * hstep / 3.0;
            assert!((arc - length).abs() < 1e-6, "arc {arc} vs length {length}");
            let z = |x: f64| c * (((x - x0) / c).cosh() - (x0 / c).cosh());
            assert!((z(span) - rise).abs() < 1e-6, "shape misses the top: {}", z(span));
            let winch = 0.5 * (lo + hi) * (x0 / c).cosh();
            assert!((winch - tension).abs() < 1e-6 * tension, "winch tension {winch}");
        }
    }

    /// More tension, less sag: the length falls as the tension rises, towards the chord.
    #[test]
    fn length_falls_with_tension_towards_the_chord() {
        let t = tether();
        let mut previous = f64::INFINITY;
        for tension in [0.5, 1.0, 2.0, 5.0, 10.0, 50.0, 500.0] {
            let length = t.deployed_length(6.0, 8.0, tension);
            assert!(length < previous, "{tension} N: {length} m");
            previous = length;
        }
        // Taut: the chord (10 m) less the stretch at the mean tension (503 N over 15 kN).
        let chord = 10.0 / (1.0 + (500.0 + 0.5 * t.weight_per_length * 8.0) / 15_000.0);
        assert!((previous - chord).abs() < 1e-3, "taut at 500 N: {previous} vs {chord}");
    }

    /// At low winch tension the tether lies on the ground: its length is the lying stretch
    /// plus the catenary from its vertex, which for a vertex at the anchor is the free
    /// catenary (the two shapes join continuously).
    #[test]
    fn the_grounded_shape_joins_the_free_one() {
        let t = HangingTether { axial_stiffness: f64::INFINITY, ..tether() };
        let (span, rise) = (6.0, 8.0);
        // At u1 = 0 the winch tension is H: scan for where the free shape's winch tension
        // meets H.
        let below = t.deployed_length(span, rise, 0.3);
        let above = t.deployed_length(span, rise, 0.31);
        assert!(below > above && below - above < 0.05, "{below} {above}");
        // Grounded: T_winch = H; the suspended part's vertical pull at the top is its weight.
        let h = 0.3;
        let c = h / t.weight_per_length;
        let u = (1.0 + rise / c).acosh();
        assert!(c * u < span);
        let expected = (span - c * u) + c * u.sinh();
        assert!((below - expected).abs() < 1e-9, "{below} vs {expected}");
    }

    /// The elastic stretch: a stiffer tether needs more unstretched length, by the mean
    /// tension over EA.
    #[test]
    fn stretch_shortens_the_unstretched_length() {
        let rigid = HangingTether { axial_stiffness: f64::INFINITY, ..tether() };
        let elastic = tether();
        let (l_rigid, l_elastic) =
            (rigid.deployed_length(6.0, 8.0, 5.0), elastic.deployed_length(6.0, 8.0, 5.0));
        let mean = 5.0 + 0.5 * elastic.weight_per_length * 8.0;
        assert!((l_rigid / l_elastic - (1.0 + mean / 15_000.0)).abs() < 1e-12);
    }
}
