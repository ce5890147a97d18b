//! The root finder's cost: Newton's evaluations of Glauert's equation, counted.

use std::cell::Cell;

use super::{Glauert, increasing_root};

/// Residual evaluations `increasing_root` takes for Glauert's equation at `(a, e)` (in units
/// of `v_h`), and the root.
fn evaluations(a: f64, e: f64) -> (usize, f64) {
    let glauert = Glauert { a, e };
    let count = Cell::new(0);
    let (low, high) = glauert.bracket();
    let counted = |x: f64| {
        count.set(count.get() + 1);
        glauert.residual(x)
    };
    let root = increasing_root(counted, low, high, |x| glauert.slope(x));
    (count.get(), root)
}

/// A vehicle holding a point sees inflows of a few percent of `v_h`; the bracket's top is then
/// within a few percent of the root, so Newton's quadratic convergence needs about four
/// steps (1e-2, 1e-4, 1e-8, 1e-16) and the last one confirms: at most 6 evaluations. The
/// case below, a slow descent, once took 53, as a converged step landed on the bracket's end
/// and was sent to bisection.
#[test]
fn a_near_hover_inflow_converges_in_a_few_newton_steps() {
    let (count, root) = evaluations(-0.028340060286938664 / 7.2, 0.008442331511654346 / 7.2);
    assert!(count <= 6, "{count} evaluations");
    assert!(
        Glauert { a: -0.028340060286938664 / 7.2, e: 0.008442331511654346 / 7.2 }
            .residual(root)
            .abs()
            <= 4.0 * f64::EPSILON
    );
    for i in 0..=20 {
        for k in 0..=10 {
            let (a, e) = (-0.05 + 0.005 * i as f64, 0.005 * k as f64);
            let (count, _) = evaluations(a, e);
            assert!(count <= 6, "a {a}, e {e}: {count} evaluations");
        }
    }
}

/// Over every inflow of the property test (`|a|, e <= 6`): in climb and edgewise flow
/// (`a >= 0`) the residual is convex above the root, so Newton from the bracket's top never
/// leaves it, within 10 evaluations (at most 9 on this grid); in descent, whose bracket may be
/// wide and whose first steps may bisect, within 16 (at most 13). Without the converged-step
/// test, some took 58.
#[test]
fn every_inflow_converges_without_a_bisection_detour() {
    for i in 0..=120 {
        for k in 0..=60 {
            let (a, e) = (-6.0 + 0.1 * i as f64, 0.1 * k as f64);
            let (count, _) = evaluations(a, e);
            let bound = if a >= 0.0 { 10 } else { 16 };
            assert!(count <= bound, "a {a}, e {e}: {count} evaluations (at most {bound})");
        }
    }
}
