//! A 3-D replay of a run in the page: the vehicle with its body frame (and its rotors when
//! `trajectory.csv` records them), the tether as it is (the lumped nodes, or the straight or
//! slack line of the viscoelastic model) coloured by tension, the anchor or a moving base,
//! the waypoints, the path so far, and the disturbance and wind as arrows. Play, pause, a
//! time slider, a speed, orbit and zoom with the mouse.
//!
//! [`replay()`] reads the run's `trajectory.csv` by column name, so it draws what the file
//! holds: rotors once `rotor_K_thrust` (and `rotor_K_command`) columns appear, a moving base
//! once `base_x`, `base_y`, `base_z` do (the tether's lower end at `winch_x`.. if present,
//! else at the base). The page's player is a small hand-written renderer (`player.js`: a
//! perspective projection onto a 2-D canvas), no library, no network. Each frame is a pure
//! function of the slider's time and the view: the clock only moves the slider while
//! playing.
//!
//! The data is decimated to a budget and quantised (module `encode`): at most
//! [`VALUE_BUDGET`] numbers of the trajectory per run (every sample of a 70-s flight's
//! 0.01-s samples but every second, i.e. 0.02 s; longer runs proportionally fewer) and
//! [`NODE_BUDGET`] tether node positions; each channel as 16-bit integers over its range.

pub(crate) mod columns;
mod encode;
mod page;

use std::fmt::Write;

use glam::{DQuat, DVec3, EulerRot};
use tmav_attitude::EulerOrder;
use tmav_scenario::Scenario;

use crate::chart::drawable;
use crate::error::PlotError;
use crate::tether_shape::TetherSnapshot;
use columns::Columns;
use encode::{Encoded, js_channel, js_number, js_numbers, js_string, quantise, quantise_unit};
pub use page::replay_page;
pub(crate) use page::{REPLAY_STYLE, replay_script, replay_section};

/// At most this many numbers of the trajectory per replay (about 270 KB once encoded):
/// samples are thinned to every k-th (the first and last kept) to stay within it.
pub const VALUE_BUDGET: usize = 100_000;
/// At most this many tether node positions per replay (about 320 KB with their tensions).
pub const NODE_BUDGET: usize = 30_000;

/// What the replay takes from the scenario (the rest comes from the run's files).
#[derive(Clone, Debug, PartialEq)]
pub struct ReplayScene {
    /// The tether's fixed anchor (the winch; on a moving base where it is at t = 0), m;
    /// `None` in free flight.
    pub anchor: Option<DVec3>,
    /// Where the tether attaches, in the body frame, m.
    pub attachment_offset_body: DVec3,
    /// The reference's waypoints, m, in order (none on a moving base, whose waypoints are in
    /// its frame).
    pub waypoints: Vec<DVec3>,
    /// The initial position, m.
    pub start: DVec3,
    /// The tension set point `T*`, N, when there is a tether (the tension colours' middle).
    pub tension_setpoint: Option<f64>,
    /// The thrust bound `fmax`, N (the thrust arrow's full length).
    pub thrust_max: Option<f64>,
    /// The order of the `roll_deg`, `pitch_deg`, `yaw_deg` columns.
    pub euler_order: EulerOrder,
    /// The ground's height, m, if the scenario has a ground (else the grid is drawn at 0).
    pub ground_height: Option<f64>,
    /// Rotor positions in the body frame, m, in column order; empty to place the rotors of
    /// the `rotor_K_thrust` columns evenly around the body (the trajectory file does not
    /// say where they are).
    pub rotor_positions_body: Vec<DVec3>,
}

impl ReplayScene {
    /// The scene of a scenario: its anchor and attachment, waypoints, start, set point,
    /// thrust bound, Euler order and ground.
    #[must_use]
    pub fn of(scenario: &Scenario) -> Self {
        let base = &scenario.config.plant.base;
        // On a moving base the waypoints are in its frame: no inertial points to draw (the
        // reference's marker follows the `x_ref` columns), and the anchor is the winch at t = 0
        // (the tether's lower end follows the `winch_x` columns).
        let waypoints = if base.is_fixed() {
            scenario.config.reference.positions().to_vec()
        } else {
            Vec::new()
        };
        Self {
            anchor: scenario.config.plant.tether.map(|t| base.point_at(0.0, t.anchor).position),
            attachment_offset_body: scenario
                .config
                .plant
                .tether
                .map_or(DVec3::ZERO, |t| t.attachment_offset_body),
            waypoints,
            start: scenario.config.plant.initial_body.position,
            tension_setpoint: scenario.tension_setpoint(),
            thrust_max: Some(scenario.thrust_range().max),
            euler_order: scenario.config.euler_order,
            ground_height: scenario.config.plant.ground.map(|g| g.height),
            rotor_positions_body: scenario
                .config
                .plant
                .rotors
                .as_ref()
                .map_or_else(Vec::new, |r| {
                    r.airframe.rotors().iter().map(|rotor| rotor.position_body).collect()
                }),
        }
    }
}

/// One run's replay, ready to be put in a page.
#[derive(Clone, Debug, PartialEq)]
pub struct Replay {
    /// The run's name.
    pub name: String,
    /// Rows of its `trajectory.csv`.
    pub samples: usize,
    /// Samples in the replay (every `sample_stride`-th, and the last).
    pub frames: usize,
    /// One sample of the file in this many is kept.
    pub sample_stride: usize,
    /// Tether snapshots in the replay (0 without a lumped tether's `tether.csv`).
    pub tether_frames: usize,
    /// One tether snapshot in this many is kept.
    pub tether_stride: usize,
    /// Rotors drawn (from the `rotor_K_thrust` columns).
    pub rotors: usize,
    /// First and last time, s.
    pub time_span: (f64, f64),
    /// The top of the tension colour scale, N: the largest tension of the file's rows and
    /// of the tether snapshots (0 without a tether).
    pub tension_scale: f64,
    /// The run's largest tension over every step (`summary.json`'s `max_tension`), N, when
    /// the caller has it ([`Replay::with_run_peak_tension`]): the page says it beside the
    /// scale, which only sees the recorded rows.
    pub run_peak_tension: Option<f64>,
    /// The data as a JavaScript object literal.
    data: String,
}

impl Replay {
    /// The size of its data in the page, bytes.
    #[must_use]
    pub fn data_bytes(&self) -> usize {
        self.data.len()
    }

    /// The same replay, its page naming `peak` (N, the run's largest tension over every
    /// step, as `summary.json`'s `max_tension` counts it) beside its tension colour scale.
    #[must_use]
    pub fn with_run_peak_tension(self, peak: f64) -> Self {
        Self { run_peak_tension: Some(peak), ..self }
    }

    /// The element id of its section: `replay-<name>`.
    #[must_use]
    pub fn element_id(&self) -> String {
        format!("replay-{}", self.name)
    }
}

/// Roll, pitch, yaw (radians) in `order` to the attitude, the inverse of
/// `tmav_attitude::euler_angles`.
fn attitude(order: EulerOrder, [roll, pitch, yaw]: [f64; 3]) -> DQuat {
    match order {
        EulerOrder::Zyx => DQuat::from_euler(EulerRot::ZYX, yaw, pitch, roll),
        EulerOrder::Zxy => DQuat::from_euler(EulerRot::ZXY, yaw, roll, pitch),
        EulerOrder::Xyz => DQuat::from_euler(EulerRot::XYZ, roll, pitch, yaw),
        EulerOrder::Yxz => DQuat::from_euler(EulerRot::YXZ, pitch, roll, yaw),
        EulerOrder::Xzy => DQuat::from_euler(EulerRot::XZY, roll, yaw, pitch),
        EulerOrder::Yzx => DQuat::from_euler(EulerRot::YZX, pitch, yaw, roll),
    }
}

/// The rows kept: every `stride`-th from the first, and the last.
fn kept_rows(rows: usize, stride: usize) -> Vec<usize> {
    let mut kept: Vec<usize> = (0..rows).step_by(stride.max(1)).collect();
    if rows > 0 && kept.last() != Some(&(rows - 1)) {
        kept.push(rows - 1);
    }
    kept
}

fn is_constant(values: &[f64]) -> bool {
    values.windows(2).all(|w| w[0].to_bits() == w[1].to_bits())
}

/// The largest finite magnitude of `values` (0 for none).
fn largest(values: impl Iterator<Item = f64>) -> f64 {
    values.filter_map(drawable).map(f64::abs).fold(0.0, f64::max)
}

/// Whether the replay draws the column `name` (the others are not read).
fn is_drawn(name: &str) -> bool {
    ["t", "roll_deg", "pitch_deg", "yaw_deg"].contains(&name)
        || SCALAR_CHANNELS.iter().any(|(_, column)| *column == name)
        || VECTOR_CHANNELS.iter().any(|(_, columns)| columns.contains(&name))
        || name.starts_with("rotor_")
}

/// The channels of the replay: (name in the page, source columns in the file).
const SCALAR_CHANNELS: [(&str, &str); 11] = [
    ("x", "x"),
    ("y", "y"),
    ("z", "z"),
    ("rx", "x_ref"),
    ("ry", "y_ref"),
    ("rz", "z_ref"),
    ("thrust", "thrust"),
    ("tension", "tension"),
    ("slack", "slack"),
    ("length", "tether_length"),
    ("distance", "anchor_distance"),
];
/// Vector channels: page prefix and the file's columns.
const VECTOR_CHANNELS: [(&str, [&str; 3]); 4] = [
    ("d", ["disturbance_x", "disturbance_y", "disturbance_z"]),
    ("w", ["wind_x", "wind_y", "wind_z"]),
    ("b", ["base_x", "base_y", "base_z"]),
    ("k", ["winch_x", "winch_y", "winch_z"]),
];

/// How a channel is packed and what it is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum ChannelKind {
    /// Quantised over its own range.
    Plain,
    /// A quaternion component, quantised over `[-1, 1]`.
    Quaternion,
    /// A rotor's thrust or command (scaled together in the page).
    Rotor,
}

/// One named channel of the page, over every row of the file.
struct Channel {
    name: String,
    values: Vec<f64>,
    kind: ChannelKind,
}

impl Channel {
    fn new(name: impl Into<String>, values: Vec<f64>, kind: ChannelKind) -> Self {
        Self { name: name.into(), values, kind }
    }
}

/// The attitude from the file's Euler angles as quaternions `qw`, `qx`, `qy`, `qz`, each on
/// the side of the previous one so the page's interpolation takes the short way.
fn attitude_channels(columns: &Columns, order: EulerOrder) -> Option<[Channel; 4]> {
    let [roll, pitch, yaw] = ["roll_deg", "pitch_deg", "yaw_deg"].map(|n| columns.get(n));
    let (roll, pitch, yaw) = (roll?, pitch?, yaw?);
    let mut quats: Vec<DQuat> = Vec::with_capacity(columns.rows());
    for row in 0..columns.rows() {
        let q = attitude(order, [roll[row], pitch[row], yaw[row]].map(f64::to_radians));
        let q = match quats.last() {
            Some(previous) if previous.dot(q) < 0.0 => -q,
            _ => q,
        };
        quats.push(q);
    }
    Some([("qw", 3), ("qx", 0), ("qy", 1), ("qz", 2)].map(|(name, part)| {
        Channel::new(
            name,
            quats.iter().map(|q| q.to_array()[part]).collect(),
            ChannelKind::Quaternion,
        )
    }))
}

/// The named channels of the file, over every row: what the page may draw.
fn channels(columns: &Columns, order: EulerOrder) -> Vec<Channel> {
    let mut out = Vec::new();
    for (name, column) in SCALAR_CHANNELS {
        if let Some(values) = columns.get(column) {
            out.push(Channel::new(name, values.to_vec(), ChannelKind::Plain));
        }
    }
    for (prefix, names) in VECTOR_CHANNELS {
        if let [Some(x), Some(y), Some(z)] = names.map(|n| columns.get(n)) {
            for (axis, values) in ["x", "y", "z"].iter().zip([x, y, z]) {
                out.push(Channel::new(
                    format!("{prefix}{axis}"),
                    values.to_vec(),
                    ChannelKind::Plain,
                ));
            }
        }
    }
    for k in 1..=columns.rotor_count() {
        for (prefix, suffix) in [("r", "thrust"), ("c", "command")] {
            if let Some(values) = columns.get(&format!("rotor_{k}_{suffix}")) {
                out.push(Channel::new(format!("{prefix}{k}"), values.to_vec(), ChannelKind::Rotor));
            }
        }
    }
    out.extend(attitude_channels(columns, order).into_iter().flatten());
    out
}

/// The smallest box holding every finite point given.
fn extent(points: impl Iterator<Item = DVec3>) -> (DVec3, DVec3) {
    let mut finite =
        points.filter_map(|p| Some(DVec3::new(drawable(p.x)?, drawable(p.y)?, drawable(p.z)?)));
    let first = finite.next().unwrap_or_default();
    finite.fold((first, first), |(lo, hi), p| (lo.min(p), hi.max(p)))
}

fn js_vector(v: DVec3) -> String {
    js_numbers([v.x, v.y, v.z])
}

/// The tether's snapshots as channels `x`, `y`, `z`, `T`, frame-major (a frame's nodes are
/// consecutive, padded with missing values to the most nodes of any frame).
fn tether_data(snapshots: &[TetherSnapshot]) -> (String, usize, usize, f64) {
    let nodes = snapshots.iter().map(|s| s.nodes.len()).max().unwrap_or(0);
    let count = snapshots.len();
    let stride = (count * nodes).div_ceil(NODE_BUDGET).max(1);
    let kept = kept_rows(count, stride);
    let mut columns: [Vec<f64>; 4] = Default::default();
    for &i in &kept {
        let s = &snapshots[i];
        for node in 0..nodes {
            let p = s.nodes.get(node).copied().unwrap_or(DVec3::NAN);
            let t = s.segment_tensions.get(node).copied().flatten().unwrap_or(f64::NAN);
            for (column, value) in columns.iter_mut().zip([p.x, p.y, p.z, t]) {
                column.push(value);
            }
        }
    }
    let tension_max = largest(columns[3].iter().copied());
    let [x, y, z, t] = columns.map(|c| js_channel(&quantise(&c)));
    let times = js_numbers(kept.iter().map(|&i| snapshots[i].time));
    let data =
        format!("{{\"times\":{times},\"nodes\":{nodes},\"x\":{x},\"y\":{y},\"z\":{z},\"T\":{t}}}");
    (data, kept.len(), stride, tension_max)
}

/// The replay of the run `name` from the text of its `trajectory.csv` and, for a
/// lumped-mass tether, the snapshots of its `tether.csv`. The file needs the columns
/// `t`, `x`, `y`, `z`; every other column is drawn when present (see the module docs).
/// Values that are not numbers are left out of the drawing, never refused.
///
/// ```
/// let text = include_str!("../../../fixtures/tension-step.json");
/// let scenario = tmav_scenario::Scenario::from_json(text).map_err(|e| format!("{e:?}"))?;
/// let output = tmav_scenario::run(&scenario)?;
/// let mut csv = Vec::new();
/// tmav_scenario::write_trajectory_csv(&output.samples, &output.extra_columns, &mut csv)?;
/// let scene = tmav_plot::ReplayScene::of(&scenario);
/// let replay = tmav_plot::replay(scenario.name(), &scene, std::str::from_utf8(&csv)?, None)?;
/// assert_eq!(replay.samples, output.samples.len());
/// assert!(tmav_plot::replay_page("one run", &[replay]).contains("<canvas"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn replay(
    name: &str,
    scene: &ReplayScene,
    trajectory_csv: &str,
    tether: Option<&[TetherSnapshot]>,
) -> Result<Replay, PlotError> {
    let columns = Columns::parse(trajectory_csv, is_drawn)?;
    for required in ["t", "x", "y", "z"] {
        if columns.get(required).is_none() {
            return Err(PlotError::BadInput {
                line: 1,
                rule: format!("the header has no column {required:?} (a replay needs t, x, y, z)"),
            });
        }
    }
    let rows = columns.rows();
    if rows == 0 {
        return Err(PlotError::NoData(format!("run {name:?}: trajectory.csv has no rows")));
    }
    let channels = channels(&columns, scene.euler_order);
    let varying = channels.iter().filter(|c| !is_constant(&c.values)).count().max(1);
    let stride = (rows * varying).div_ceil(VALUE_BUDGET).max(1);
    let kept = kept_rows(rows, stride);
    let times: Vec<f64> = kept.iter().map(|&i| columns.get("t").unwrap_or(&[])[i]).collect();
    let (tether_data, tether_frames, tether_stride, node_tension_max) =
        match tether.filter(|s| !s.is_empty()) {
            Some(snapshots) => tether_data(snapshots),
            None => ("null".to_owned(), 0, 1, 0.0),
        };
    let mut scales = Scales::of(&channels, rows);
    scales.tension = scales.tension.max(node_tension_max);
    let (lo, hi) = scene_extent(&columns, scene, tether);
    let data = format!(
        "{{\"id\":{},\"name\":{},\"times\":{},\"ch\":{},\"rotors\":{},\"rotorPositions\":[{}],\"scene\":{},\"tether\":{tether_data},\"every\":{stride},\"tetherEvery\":{tether_stride}}}",
        js_string(&format!("replay-{name}")),
        js_string(name),
        js_numbers(times.iter().copied()),
        channel_data(&channels, &kept),
        columns.rotor_count(),
        scene.rotor_positions_body.iter().map(|p| js_vector(*p)).collect::<Vec<_>>().join(","),
        scene_data(scene, (lo, hi), &scales),
    );
    Ok(Replay {
        name: name.to_owned(),
        samples: rows,
        frames: kept.len(),
        sample_stride: stride,
        tether_frames,
        tether_stride,
        rotors: columns.rotor_count(),
        time_span: (times[0], times[times.len() - 1]),
        tension_scale: scales.tension,
        run_peak_tension: None,
        data,
    })
}

/// The extent of the scene: the path, waypoints, start, anchor, base path, tether nodes and
/// the ground under the start (finite points only, clamped as the plots clamp them).
fn scene_extent(
    columns: &Columns,
    scene: &ReplayScene,
    tether: Option<&[TetherSnapshot]>,
) -> (DVec3, DVec3) {
    let points = |names: [&str; 3]| -> Vec<DVec3> {
        match names.map(|n| columns.get(n)) {
            [Some(x), Some(y), Some(z)] => {
                (0..columns.rows()).map(|i| DVec3::new(x[i], y[i], z[i])).collect()
            }
            _ => Vec::new(),
        }
    };
    let nodes = tether.into_iter().flatten().flat_map(|s| s.nodes.iter().copied());
    extent(
        points(["x", "y", "z"])
            .into_iter()
            .chain(scene.waypoints.iter().copied())
            .chain([scene.start])
            .chain(scene.anchor)
            .chain(points(["base_x", "base_y", "base_z"]))
            .chain(nodes)
            .chain(scene.ground_height.map(|h| DVec3::new(scene.start.x, scene.start.y, h))),
    )
}

/// The run's largest values, which scale the colours and arrows.
struct Scales {
    tension: f64,
    rotor: f64,
    disturbance: f64,
    wind: f64,
}

impl Scales {
    fn of(channels: &[Channel], rows: usize) -> Self {
        let find = |n: &str| channels.iter().find(|c| c.name == n).map(|c| c.values.as_slice());
        let magnitude = |prefix: &str| match ["x", "y", "z"].map(|a| find(&format!("{prefix}{a}")))
        {
            [Some(x), Some(y), Some(z)] => {
                largest((0..rows).map(|i| DVec3::new(x[i], y[i], z[i]).length()))
            }
            _ => 0.0,
        };
        let rotor_values = channels
            .iter()
            .filter(|c| c.kind == ChannelKind::Rotor)
            .flat_map(|c| c.values.iter().copied());
        Self {
            tension: largest(find("tension").unwrap_or(&[]).iter().copied()),
            rotor: largest(rotor_values),
            disturbance: magnitude("d"),
            wind: magnitude("w"),
        }
    }
}

/// The channels as the object literal `{"x": {...}, ...}`, at the kept rows.
fn channel_data(channels: &[Channel], kept: &[usize]) -> String {
    let entries: Vec<String> = channels
        .iter()
        .map(|channel| {
            let picked: Vec<f64> = kept.iter().map(|&i| channel.values[i]).collect();
            let encoded: Encoded = match channel.kind {
                ChannelKind::Quaternion => quantise_unit(&picked),
                ChannelKind::Plain | ChannelKind::Rotor => quantise(&picked),
            };
            format!("{}:{}", js_string(&channel.name), js_channel(&encoded))
        })
        .collect();
    format!("{{{}}}", entries.join(","))
}

/// The scene as an object literal: anchor, attachment, waypoints, start, set point, thrust
/// bound, ground, extent and scales.
fn scene_data(scene: &ReplayScene, (lo, hi): (DVec3, DVec3), scales: &Scales) -> String {
    let optional =
        |v: Option<f64>| v.filter(|v| v.is_finite()).map_or_else(|| "null".to_owned(), js_number);
    let mut data = String::new();
    let _ = write!(
        data,
        "{{\"anchor\":{},\"attach\":{},\"waypoints\":[{}],\"start\":{},\"setpoint\":{},\"thrustMax\":{},\"ground\":{},\"lo\":{},\"hi\":{},\"tensionMax\":{},\"rotorMax\":{},\"disturbanceMax\":{},\"windMax\":{}}}",
        scene.anchor.map_or_else(|| "null".to_owned(), js_vector),
        js_vector(scene.attachment_offset_body),
        scene.waypoints.iter().map(|p| js_vector(*p)).collect::<Vec<_>>().join(","),
        js_vector(scene.start),
        optional(scene.tension_setpoint),
        optional(scene.thrust_max),
        optional(scene.ground_height),
        js_vector(lo),
        js_vector(hi),
        js_number(scales.tension),
        js_number(scales.rotor),
        js_number(scales.disturbance),
        js_number(scales.wind),
    );
    data
}

#[cfg(test)]
mod tests;
