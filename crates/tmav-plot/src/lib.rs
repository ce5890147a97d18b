//! Pictures of tmav runs: SVG plots and a self-contained HTML report.
//!
//! Everything here returns text (SVG or HTML strings); nothing reads or writes files, so the
//! caller (`xtask`) decides where they go.
//!
//! - [`run_figures`]: the plots of one run (position against the reference, the path from
//!   above and from the side, thrust and tilt against their bounds, tether tension and
//!   length with slack intervals shaded). [`error_rms_figure`] puts `E_RMS(t)` of several
//!   runs on the same axes (the paper's Figure 5).
//! - [`tether_shape_figure`]: the shape of a lumped-mass tether at a few instants, from the
//!   rows of a `tether.csv` ([`parse_tether_csv`]).
//! - [`TensionLoopResponse`]: the frequency response of the tether's `G(s)` and of the
//!   closed tension loop `kp G / (1 + kp G)`, with poles and zeros; [`bode_figure`] draws it.
//! - [`sweep_figures`]: each metric of a sweep's `runs.csv` ([`parse_runs_csv`]) against
//!   each axis, and histograms of the metrics of random draws; [`sweep_report_html`] puts
//!   them on a page with the sweep file and the aggregates.
//! - [`report_html`]: one HTML page with the runs' parameters, their summaries side by
//!   side, each run's 3-D [`replay()`] and every plot inline; [`replay_page`] is a page of
//!   replays alone.
//!
//! Every plot is a [`Figure`]: the SVG text plus a [`PanelLayout`] per panel that records
//! the axis ranges, the plot area in SVG pixels and the style of every series, so tests can
//! find each series in the SVG and check that the axes contain the data.
//!
//! Conventions: SI units on every axis except angles, which are drawn in degrees (the axis
//! label says so). Runs and signals are told apart by line style and marker shape as well as
//! colour, so the plots read in grey print.
//!
//! ```
//! let text = include_str!("../../../fixtures/tension-step.json");
//! let scenario = tmav_scenario::Scenario::from_json(text).map_err(|e| format!("{e:?}"))?;
//! let output = tmav_scenario::run(&scenario)?;
//! let figures = tmav_plot::run_figures(&scenario, &output.samples)?;
//! assert!(figures.iter().any(|f| f.file_name == "tether.svg"));
//! assert!(figures.iter().all(|f| f.svg.starts_with("<svg")));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod bode;
mod chart;
mod envelope_map;
mod error;
mod figure;
mod power_plot;
mod replay;
mod report;
mod run_plots;
mod style;
mod sweep_plots;
mod sweep_report;
mod tether_shape;

/// The vector and quaternion types of this crate's API, re-exported so callers need no glam
/// dependency of their own (and cannot pick a different version).
pub use glam;

pub use bode::{BodePoint, TensionLoopResponse, bode_figure};
pub use envelope_map::envelope_map_figure;
pub use error::PlotError;
pub use figure::{DrawnLabel, DrawnMarker, Figure, PanelLayout, SeriesKind, SeriesLayout};
pub use power_plot::power_figure;
pub use replay::{NODE_BUDGET, Replay, ReplayScene, VALUE_BUDGET, replay, replay_page};
pub use report::{ReportRun, escape_html, metric_unit, report_html};
pub use run_plots::{error_rms_figure, rotor_figure, run_figures};
pub use style::{Marker, SeriesStyle};
pub use sweep_plots::{AxisSampling, SweepAxis, SweepRuns, parse_runs_csv, sweep_figures};
pub use sweep_report::{AggregateTable, SweepReport, sweep_report_html};
pub use tether_shape::{TetherSnapshot, parse_tether_csv, tether_shape_figure};
