//! The base's state, computed once per time: a ship's state sums every wave component of six
//! motions (240 sines for the fixtures' 40-component sea), and a step asks for it at the same
//! few times again and again (RK4's two midpoint stages share theirs, its last stage's is the
//! next observation's, and the lumped tether's and the records' are those too).

use std::cell::Cell;

use glam::DVec3;
use tmav_base::{BaseMotion, BaseState, PointMotion};

/// The last base state computed, with its time. The values are those `BaseMotion` gives, bit
/// for bit: the cache only skips recomputing them.
#[derive(Clone, Debug)]
pub(crate) struct BaseClock {
    last: Cell<(f64, BaseState)>,
}

impl BaseClock {
    /// A clock that has computed nothing yet.
    pub(crate) fn new() -> Self {
        Self { last: Cell::new((f64::NAN, BaseState::INERTIAL)) }
    }

    /// `base.state_at(t)`.
    #[inline]
    pub(crate) fn state_at(&self, base: &BaseMotion, t: f64) -> BaseState {
        let (time, state) = self.last.get();
        if time == t {
            return state;
        }
        let state = base.state_at(t);
        self.last.set((t, state));
        state
    }

    /// `base.point_at(t, offset)`.
    #[inline(always)]
    pub(crate) fn point_at(&self, base: &BaseMotion, t: f64, offset: DVec3) -> PointMotion {
        if base.is_fixed() {
            PointMotion::at_rest(offset)
        } else {
            self.state_at(base, t).point(offset)
        }
    }
}
