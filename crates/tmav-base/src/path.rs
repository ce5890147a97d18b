//! A ground vehicle driven along a path at a speed profile.
//!
//! The path runs through waypoints in the horizontal plane at a fixed height: straight lines
//! from waypoint to waypoint, each corner rounded by a turn of the path's radius entered and
//! left through transition spirals (`pieces`: the curvature rises on a cosine ramp, so the
//! curvature and its derivative are continuous). A turn is symmetric about its corner's
//! bisector; with the transition's end `(X, Y)` in its own frame and `th_e = L_t / (2 R)` its
//! heading change, the circle is shifted inwards by `p = Y - R (1 - cos th_e)` and the turn
//! starts `T = (R + p) tan(|D| / 2) + X - R sin th_e` before the corner, `D` the corner's
//! deflection (the road designer's construction, valid for any transition shape). A corner
//! too gentle for two full transitions (`|D| < L_t / R`) gets two shorter ones of
//! `R |D| / 2` each and no arc. The speed profile (`speed`) is in closed form, so position,
//! velocity and acceleration are exact at any time: `v = s' t`, `a = s'' t + s'^2 k n`; the
//! heading is the tangent's, its rate `s' k` and its acceleration `s'' k + s'^2 k'`.

mod pieces;
mod speed;

use glam::{DQuat, DVec2, DVec3};

use crate::error::{BaseError, finite, non_negative, positive};
use crate::state::BaseState;
use pieces::{PathPose, Piece, Shape, gauss_legendre, transition_end};
use speed::SpeedProfile;

/// The latest a ground vehicle may start, s: about 32 years, longer than any simulated
/// flight, and a time at which f64 still resolves 1e-7 s, so a run's steps stay distinct.
pub const MAX_START_TIME: f64 = 1e9;

/// A corner whose deflection is below this is straight, rad.
const STRAIGHT: f64 = 1e-12;

/// A waypoint of the path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathPoint {
    /// Horizontal position `[x, y]`, m.
    pub position: DVec2,
    /// The speed the base passes it at, m/s (>= 0).
    pub speed: f64,
}

/// Everything that defines a driven path, as given (validated by [`GroundPath::new`]).
#[derive(Clone, Debug, PartialEq)]
pub struct PathConfig {
    /// Waypoints, at least two; consecutive ones distinct.
    pub points: Vec<PathPoint>,
    /// Height of the base's reference point, m.
    pub height: f64,
    /// Radius of every turn, m (> 0).
    pub turn_radius: f64,
    /// Length of each transition spiral, m (> 0; shortened at gentle corners).
    pub transition_length: f64,
    /// Peak acceleration of the speed changes, m/s^2 (> 0).
    pub max_acceleration: f64,
    /// Until then the base waits at rest at the first waypoint, s (>= 0).
    pub start_time: f64,
}

/// A validated path with its speed profile.
#[derive(Clone, Debug, PartialEq)]
pub struct GroundPath {
    config: PathConfig,
    pieces: Vec<Piece>,
    /// Arc length of each waypoint along the path (an interior one at its turn's middle), m.
    stations: Vec<f64>,
    profile: SpeedProfile,
    /// The Gauss-Legendre rule of the transitions' quadrature (boxed: it is 256 bytes).
    rule: Box<[(f64, f64); 16]>,
}

/// One corner's turn: how far before the corner it starts, and its pieces' lengths.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Turn {
    deflection: f64,
    tangent: f64,
    transition: f64,
    arc: f64,
}

impl Turn {
    const NONE: Self = Self { deflection: 0.0, tangent: 0.0, transition: 0.0, arc: 0.0 };

    fn fit(deflection: f64, radius: f64, transition: f64, rule: &[(f64, f64); 16]) -> Self {
        let size = deflection.abs();
        if size < STRAIGHT {
            return Self::NONE;
        }
        let transition = transition.min(radius * size);
        let end = transition_end(transition, radius, rule);
        let turned = 0.5 * transition / radius;
        let shift = end.y - radius * (1.0 - turned.cos());
        let lead = end.x - radius * turned.sin();
        Self {
            deflection,
            tangent: (radius + shift) * (0.5 * size).tan() + lead,
            transition,
            arc: radius * (size - 2.0 * turned).max(0.0),
        }
    }

    fn length(&self) -> f64 {
        2.0 * self.transition + self.arc
    }
}

impl GroundPath {
    /// Validates and builds the path: at least two waypoints, finite positions, consecutive
    /// ones apart, no corner turning back on itself, turns that fit between their waypoints,
    /// speeds non-negative and finite, never two zeros in a row, speed changes that fit their
    /// legs, a first speed of zero when the start time is positive.
    pub fn new(config: PathConfig) -> Result<Self, BaseError> {
        check_scalars(&config)?;
        let rule = gauss_legendre();
        let points = &config.points;
        let legs: Vec<DVec2> = points.windows(2).map(|w| w[1].position - w[0].position).collect();
        for (i, leg) in legs.iter().enumerate() {
            if leg.length() == 0.0 {
                return Err(BaseError::new(
                    format!("points[{}].position", i + 1),
                    format!(
                        "must differ from points[{i}].position: the path has no direction there"
                    ),
                ));
            }
        }
        let mut turns = vec![Turn::NONE; points.len()];
        for k in 1..points.len() - 1 {
            let deflection = legs[k].to_angle() - legs[k - 1].to_angle();
            let deflection = (deflection + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            if deflection.abs() > std::f64::consts::PI - 1e-6 {
                return Err(BaseError::new(
                    format!("points[{k}].position"),
                    "the path turns back on itself there (180 degrees): a vehicle cannot",
                ));
            }
            turns[k] = Turn::fit(deflection, config.turn_radius, config.transition_length, &rule);
        }
        for (i, leg) in legs.iter().enumerate() {
            let needed = turns[i].tangent + turns[i + 1].tangent;
            if needed > leg.length() * (1.0 + 1e-12) {
                return Err(BaseError::new(
                    format!("points[{}].position", i + 1),
                    format!(
                        "the turns at points[{i}] and points[{}] need {needed} m of the {} m between them: move the points apart or lower turn_radius",
                        i + 1,
                        leg.length()
                    ),
                ));
            }
        }
        let (pieces, stations) = build_pieces(&config, &legs, &turns, &rule);
        let speeds: Vec<f64> = points.iter().map(|p| p.speed).collect();
        let profile =
            SpeedProfile::new(&stations, &speeds, config.max_acceleration, config.start_time)?;
        Ok(Self { config, pieces, stations, profile, rule: Box::new(rule) })
    }

    /// The configuration.
    #[must_use]
    pub fn config(&self) -> &PathConfig {
        &self.config
    }

    /// Length of the path from the first waypoint to the last, m.
    #[must_use]
    pub fn length(&self) -> f64 {
        self.stations.last().copied().unwrap_or(0.0)
    }

    /// Arc length of each waypoint along the path, m (an interior waypoint's is its turn's
    /// middle: the path passes it at its turn radius's distance, not through it).
    #[must_use]
    pub fn stations(&self) -> &[f64] {
        &self.stations
    }

    /// When the base passes the last waypoint (and goes on straight at its speed), s.
    #[must_use]
    pub fn end_time(&self) -> f64 {
        self.profile.end_time()
    }

    /// The base at time `t`: on the path at the profile's distance, heading along it.
    #[must_use]
    pub fn state_at(&self, t: f64) -> BaseState {
        let progress = self.profile.at(t);
        let pose = self.pose_at(progress.distance);
        let tangent = DVec2::from_angle(pose.heading);
        let normal = tangent.perp();
        let (speed, acceleration) = (progress.speed, progress.acceleration);
        let velocity = speed * tangent;
        let acceleration = acceleration * tangent + speed * speed * pose.curvature * normal;
        let yaw_rate = speed * pose.curvature;
        let yaw_acceleration =
            progress.acceleration * pose.curvature + speed * speed * pose.curvature_rate;
        BaseState {
            position: pose.position.extend(self.config.height),
            velocity: velocity.extend(0.0),
            acceleration: acceleration.extend(0.0),
            attitude: DQuat::from_rotation_z(pose.heading),
            angular_velocity: DVec3::new(0.0, 0.0, yaw_rate),
            angular_acceleration: DVec3::new(0.0, 0.0, yaw_acceleration),
        }
    }

    /// The pose at arc length `s` along the path (straight on past its end).
    fn pose_at(&self, s: f64) -> PathPose {
        let index = self.pieces.partition_point(|p| p.station <= s).saturating_sub(1);
        let piece = &self.pieces[index];
        let u = (s - piece.station).max(0.0);
        if u <= piece.length || index + 1 < self.pieces.len() {
            return piece.pose(u.min(piece.length), &self.rule);
        }
        let end = piece.pose(piece.length, &self.rule);
        PathPose {
            position: end.position + (u - piece.length) * DVec2::from_angle(end.heading),
            curvature: 0.0,
            curvature_rate: 0.0,
            ..end
        }
    }
}

fn check_scalars(config: &PathConfig) -> Result<(), BaseError> {
    if config.points.len() < 2 {
        return Err(BaseError::new(
            "points",
            format!("must hold at least two points, got {}", config.points.len()),
        ));
    }
    for (i, point) in config.points.iter().enumerate() {
        finite(&format!("points[{i}].position[0]"), point.position.x)?;
        finite(&format!("points[{i}].position[1]"), point.position.y)?;
        non_negative(&format!("points[{i}].speed"), point.speed)?;
    }
    finite("height", config.height)?;
    positive("turn_radius", config.turn_radius)?;
    positive("transition_length", config.transition_length)?;
    positive("max_acceleration", config.max_acceleration)?;
    non_negative("start_time", config.start_time)?;
    if config.start_time > MAX_START_TIME {
        return Err(BaseError::new(
            "start_time",
            format!(
                "must be at most {MAX_START_TIME:e} s (tmav_base::MAX_START_TIME), got {:e} s",
                config.start_time
            ),
        ));
    }
    Ok(())
}

/// The pieces from the first waypoint to the last, and the waypoints' stations.
fn build_pieces(
    config: &PathConfig,
    legs: &[DVec2],
    turns: &[Turn],
    rule: &[(f64, f64); 16],
) -> (Vec<Piece>, Vec<f64>) {
    let mut pieces: Vec<Piece> = Vec::new();
    let mut stations = vec![0.0];
    let mut next = Piece {
        station: 0.0,
        length: 0.0,
        start: config.points[0].position,
        heading: legs[0].to_angle(),
        shape: Shape::Straight,
    };
    let mut push = |pieces: &mut Vec<Piece>, length: f64, shape: Shape| {
        if length <= 0.0 {
            return;
        }
        let piece = Piece { length, shape, ..next };
        let end = piece.pose(length, rule);
        pieces.push(piece);
        next = Piece {
            station: piece.station + length,
            start: end.position,
            heading: end.heading,
            ..next
        };
    };
    for (i, leg) in legs.iter().enumerate() {
        let straight = leg.length() - turns[i].tangent - turns[i + 1].tangent;
        push(&mut pieces, straight.max(0.0), Shape::Straight);
        let turn = turns[i + 1];
        if i + 1 == legs.len() || turn.deflection == 0.0 {
            stations.push(pieces.last().map_or(0.0, |p| p.station + p.length));
            continue;
        }
        let curvature = turn.deflection.signum() / config.turn_radius;
        let turn_start = pieces.last().map_or(0.0, |p| p.station + p.length);
        stations.push(turn_start + 0.5 * turn.length());
        push(
            &mut pieces,
            turn.transition,
            Shape::Transition { peak_curvature: curvature, entering: true },
        );
        push(&mut pieces, turn.arc, Shape::Arc { curvature });
        push(
            &mut pieces,
            turn.transition,
            Shape::Transition { peak_curvature: curvature, entering: false },
        );
    }
    if pieces.is_empty() {
        pieces.push(Piece { length: 0.0, ..next });
    }
    (pieces, stations)
}

#[cfg(test)]
mod tests;
