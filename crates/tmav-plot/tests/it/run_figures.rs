//! The plots of runs: structure, series and axis ranges against the samples.

use tmav_plot::{Figure, SeriesKind, error_rms_figure, run_figures};
use tmav_scenario::{RunOutput, Scenario, ScenarioSpec, parse_spec};

use crate::svg::{check_figure, contains_all};

/// A paper fixture cut to `duration` seconds, so debug-build tests stay quick; the cut keeps
/// the first waypoint switch (14 s) and the disturbance start (15 s) inside the run.
fn shortened(text: &str, duration: f64) -> Scenario {
    let mut spec: ScenarioSpec = parse_spec(text).unwrap_or_else(|e| panic!("fixture: {e}"));
    spec.simulation.duration = duration;
    Scenario::from_spec(spec).unwrap_or_else(|e| panic!("fixture: {e:?}"))
}

fn flown(scenario: &Scenario) -> RunOutput {
    tmav_scenario::run(scenario).unwrap_or_else(|e| panic!("{}: {e}", scenario.name()))
}

fn tethered() -> Scenario {
    shortened(include_str!("../../../../fixtures/paper-tethered.json"), 20.0)
}

fn free() -> Scenario {
    shortened(include_str!("../../../../fixtures/paper-free.json"), 20.0)
}

fn figure<'a>(figures: &'a [Figure], name: &str) -> &'a Figure {
    figures.iter().find(|f| f.file_name == name).unwrap_or_else(|| panic!("no {name}"))
}

#[test]
fn tethered_run_has_four_valid_plots_with_their_series() {
    let scenario = tethered();
    let output = flown(&scenario);
    let figures = run_figures(&scenario, &output.samples).unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<&str> = figures.iter().map(|f| f.file_name.as_str()).collect();
    assert_eq!(names, ["position.svg", "path.svg", "actuators.svg", "tether.svg"]);
    for f in &figures {
        check_figure(f);
    }
    let tether = figure(&figures, "tether.svg");
    let slack = &tether.panels[0].series[0];
    assert_eq!((slack.name.as_str(), slack.kind), ("tether slack", SeriesKind::Shading));
    assert!(
        slack.elements >= 1,
        "the paper's tethered flight goes slack in its first 20 s (slack time {} s)",
        output.summary.slack_time
    );
}

#[test]
fn free_run_has_no_tether_plot() {
    let scenario = free();
    let output = flown(&scenario);
    let figures = run_figures(&scenario, &output.samples).unwrap_or_else(|e| panic!("{e}"));
    assert!(figures.iter().all(|f| f.file_name != "tether.svg"));
    assert_eq!(figures.len(), 3);
    for f in &figures {
        check_figure(f);
    }
}

/// The axes are checked against the samples directly, not against what the plot recorded.
#[test]
fn axis_ranges_contain_the_recorded_samples() {
    let scenario = tethered();
    let output = flown(&scenario);
    let s = &output.samples;
    let figures = run_figures(&scenario, s).unwrap_or_else(|e| panic!("{e}"));
    let position = figure(&figures, "position.svg");
    let components: [fn(glam::DVec3) -> f64; 3] = [|v| v.x, |v| v.y, |v| v.z];
    for (panel, component) in position.panels.iter().zip(components) {
        assert!(contains_all(&panel.x_range, s.iter().map(|q| q.time)));
        assert!(
            contains_all(&panel.y_range, s.iter().map(|q| component(q.position))),
            "{}",
            panel.y_label
        );
        assert!(
            contains_all(&panel.y_range, s.iter().map(|q| component(q.reference))),
            "{}",
            panel.y_label
        );
    }
    let actuators = figure(&figures, "actuators.svg");
    let range = scenario.thrust_range();
    let tilt_max = scenario.tilt_max().expect("a built-in law");
    assert!(contains_all(
        &actuators.panels[0].y_range,
        s.iter().map(|q| q.thrust).chain([range.min, range.max])
    ));
    assert!(contains_all(
        &actuators.panels[1].y_range,
        s.iter().map(|q| q.tilt.to_degrees()).chain([tilt_max.to_degrees()])
    ));
    let tether = figure(&figures, "tether.svg");
    assert!(contains_all(&tether.panels[0].y_range, s.iter().map(|q| q.tension).chain([5.0])));
    assert!(contains_all(
        &tether.panels[1].y_range,
        s.iter().flat_map(|q| [q.tether_length, q.anchor_distance])
    ));
    let path = figure(&figures, "path.svg");
    let waypoints = scenario.config.reference.positions();
    assert!(contains_all(
        &path.panels[0].x_range,
        s.iter().map(|q| q.position.x).chain(waypoints.iter().map(|w| w.x))
    ));
    assert!(contains_all(
        &path.panels[0].y_range,
        s.iter().map(|q| q.position.y).chain(waypoints.iter().map(|w| w.y))
    ));
    assert!(contains_all(&path.panels[1].y_range, s.iter().map(|q| q.position.z).chain([0.0])));
}

/// The path views share one scale in both axes (metres per pixel), so shapes are true:
/// within 2 %, the rounding of plot-area pixels.
#[test]
fn path_views_have_equal_scales() {
    let scenario = tethered();
    let output = flown(&scenario);
    let figures = run_figures(&scenario, &output.samples).unwrap_or_else(|e| panic!("{e}"));
    let path = figure(&figures, "path.svg");
    for panel in &path.panels {
        let [x0, y0, x1, y1] = panel.plot_area;
        let per_pixel_x = (panel.x_range.end - panel.x_range.start) / f64::from(x1 - x0);
        let per_pixel_y = (panel.y_range.end - panel.y_range.start) / f64::from(y1 - y0);
        assert!(
            (per_pixel_x / per_pixel_y - 1.0).abs() < 0.02,
            "{}: {per_pixel_x} vs {per_pixel_y} m/px",
            panel.y_label
        );
    }
}

#[test]
fn waypoint_switches_and_disturbance_are_marked() {
    let scenario = tethered();
    let output = flown(&scenario);
    let figures = run_figures(&scenario, &output.samples).unwrap_or_else(|e| panic!("{e}"));
    let panel = &figure(&figures, "position.svg").panels[0];
    let switches = panel
        .series
        .iter()
        .find(|s| s.name == "waypoint switch")
        .unwrap_or_else(|| panic!("no switch marks"));
    // Waypoints at 0 (not a switch), 14, 28, 42, 56 s: only 14 s lies in a 20-s run.
    assert_eq!((switches.elements, switches.x_data), (1, Some((14.0, 14.0))));
    let disturbance = panel
        .series
        .iter()
        .find(|s| s.name == "disturbance starts")
        .unwrap_or_else(|| panic!("no disturbance mark"));
    assert_eq!(disturbance.x_data, Some((15.0, 15.0)));
}

/// The paper's Figure 5: one line per run, each run named in the legend, each with its own
/// colour and marker so the runs stay apart in grey print.
#[test]
fn error_rms_comparison_holds_one_line_per_run() {
    let scenarios = [
        tethered(),
        free(),
        shortened(include_str!("../../../../fixtures/paper-tethered-inner-loop.json"), 20.0),
    ];
    let outputs: Vec<RunOutput> = scenarios.iter().map(flown).collect();
    let runs: Vec<(&Scenario, &[tmav_scenario::Sample])> =
        scenarios.iter().zip(&outputs).map(|(s, o)| (s, o.samples.as_slice())).collect();
    let figure = error_rms_figure(&runs).unwrap_or_else(|e| panic!("{e}"));
    check_figure(&figure);
    let panel = &figure.panels[0];
    let lines: Vec<_> = panel.series.iter().filter(|s| s.kind == SeriesKind::Line).collect();
    let names: Vec<&str> = lines.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(names, ["paper-tethered", "paper-free", "paper-tethered-inner-loop"]);
    assert!(lines.iter().all(|s| s.elements == 1));
    for (line, output) in lines.iter().zip(&outputs) {
        let e: Vec<f64> = output.samples.iter().map(|s| s.error_rms).collect();
        assert!(contains_all(&panel.y_range, e.iter().copied()), "{}", line.name);
    }
}

/// The distance of two `#RRGGBB` colours in RGB space.
fn colour_distance(a: &str, b: &str) -> f64 {
    let channel = |c: &str, k: usize| {
        f64::from(u8::from_str_radix(&c[1 + 2 * k..3 + 2 * k], 16).unwrap_or(0))
    };
    (0..3).map(|k| (channel(a, k) - channel(b, k)).powi(2)).sum::<f64>().sqrt()
}

/// How a series looks: its name, marker shape, dash and colour.
type Look = (String, Option<tmav_plot::Marker>, Option<(u32, u32)>, String);

/// Two series are told apart by their marker shape, their dash, or a colour at least 100
/// apart in RGB (the six base colours' closest pair, orange and vermilion, is 67 apart and
/// differs in shape; a colour and its darkened copy, 56 to 69 apart, must differ otherwise).
fn assert_distinguishable(context: &str, series: &[Look]) {
    for (i, a) in series.iter().enumerate() {
        for b in &series[i + 1..] {
            let same_look = a.1 == b.1 && a.2 == b.2;
            assert!(
                !same_look || colour_distance(&a.3, &b.3) >= 100.0,
                "{context}: {} and {} differ only in a shade ({} vs {})",
                a.0,
                b.0,
                a.3,
                b.3
            );
        }
    }
}

#[test]
fn run_styles_differ_in_colour_and_marker() {
    for count in [2, 6, 8, 9, 13, 18] {
        let styles: Vec<tmav_plot::SeriesStyle> =
            (0..count).map(|i| tmav_plot::SeriesStyle::run(i, count)).collect();
        for (i, a) in styles.iter().enumerate() {
            for b in &styles[i + 1..] {
                assert_ne!(a.svg_colour(), b.svg_colour(), "{count} runs: colours repeat");
            }
        }
        for window in styles.windows(8) {
            let mut markers: Vec<String> =
                window.iter().map(|s| format!("{:?}", s.marker)).collect();
            markers.sort();
            markers.dedup();
            assert_eq!(markers.len(), 8, "any eight neighbouring runs have eight marker shapes");
        }
        let looks: Vec<_> = styles
            .iter()
            .enumerate()
            .map(|(i, s)| (format!("run {}", i + 1), s.marker, s.dash, s.svg_colour()))
            .collect();
        assert_distinguishable(&format!("{count} runs"), &looks);
    }
}

/// `rotors.svg` of an octocopter (hover-tethered-octocopter-rotor-fail cut to 21 s, past its rotor failure at 20 s): eight
/// rotor lines, every pair told apart in the drawn layout (rotors 7 and 8 once looked like
/// 1 and 2: same shapes, a darker shade), and the title fits (checked by `check_figure`).
#[test]
fn the_eight_rotors_of_an_octocopter_are_told_apart() {
    let scenario = shortened(
        include_str!("../../../../fixtures/hover-tethered-octocopter-rotor-fail.json"),
        21.0,
    );
    let output = flown(&scenario);
    let mut csv = Vec::new();
    tmav_scenario::write_trajectory_csv(&output.samples, &output.extra_columns, &mut csv)
        .expect("in memory");
    let csv = String::from_utf8(csv).expect("UTF-8");
    let figure = tmav_plot::rotor_figure(&scenario, &csv).expect("draws").expect("rotors");
    check_figure(&figure);
    let rotors: Vec<_> = figure.panels[0]
        .series
        .iter()
        .filter(|s| s.name.starts_with("rotor ") && s.name != "rotor limits")
        .map(|s| (s.name.clone(), s.marker, s.dash, s.colour.clone()))
        .collect();
    assert_eq!(rotors.len(), 8, "{rotors:?}");
    assert_distinguishable("rotors.svg", &rotors);
    let mut shapes: Vec<String> = rotors.iter().map(|r| format!("{:?}", r.1)).collect();
    shapes.sort();
    shapes.dedup();
    assert_eq!(shapes.len(), 8, "eight rotors, eight shapes");
}

#[test]
fn no_samples_is_a_clear_error() {
    let scenario = tethered();
    let error = run_figures(&scenario, &[]).err().map(|e| e.to_string()).unwrap_or_default();
    assert!(error.contains("no samples") && error.contains("paper-tethered"), "{error}");
}

/// A point that is not a number is left out: the line breaks there (two pieces instead of
/// one), and the legend says how many points were left out.
#[test]
fn non_finite_samples_are_left_out_and_counted_in_the_legend() {
    let scenario = tethered();
    let mut output = flown(&scenario);
    output.samples[3].thrust = f64::NAN;
    let figures = run_figures(&scenario, &output.samples).unwrap_or_else(|e| panic!("{e}"));
    let actuators = figure(&figures, "actuators.svg");
    let thrust = &actuators.panels[0].series.iter().find(|s| s.name == "thrust f (applied)");
    let thrust = thrust.unwrap_or_else(|| panic!("no thrust series"));
    assert_eq!((thrust.skipped, thrust.elements), (1, 2));
    let parsed = check_figure(actuators);
    assert!(
        parsed.texts.iter().any(|t| t == "thrust f (applied): 1 points not finite, left out"),
        "{:?}",
        parsed.texts
    );
}

/// Plotting is pure: twice the same input gives the same bytes.
#[test]
fn plots_are_deterministic() {
    let scenario = tethered();
    let output = flown(&scenario);
    let a = run_figures(&scenario, &output.samples).unwrap_or_else(|e| panic!("{e}"));
    let b = run_figures(&scenario, &output.samples).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(a, b);
}

/// `power.svg` of a run that hits the power limit with a battery (power-limited-battery cut
/// to 25 s, past the battery's emptying near 19 s): five panels (power, voltage, current,
/// loss, battery), the limited steps shaded, the voltage panel's range holding the supply
/// and the converter's minimum, and each line's data the recorded column's range. No power
/// section, no power plot.
#[test]
fn a_run_with_power_has_a_power_plot_and_one_without_has_none() {
    let scenario = shortened(include_str!("../../../../fixtures/power-limited-battery.json"), 25.0);
    let output = flown(&scenario);
    let mut csv = Vec::new();
    tmav_scenario::write_trajectory_csv(&output.samples, &output.extra_columns, &mut csv)
        .expect("in memory");
    let csv = String::from_utf8(csv).expect("UTF-8");
    let figure = tmav_plot::power_figure(&scenario, &csv).expect("draws").expect("with power");
    check_figure(&figure);
    assert_eq!(figure.file_name, "power.svg");
    let labels: Vec<&str> = figure.panels.iter().map(|p| p.y_label.as_str()).collect();
    assert_eq!(
        labels,
        ["power [W]", "voltage [V]", "current [A]", "tether loss [W]", "battery [J]"]
    );
    let shading = &figure.panels[0].series[0];
    assert_eq!((shading.name.as_str(), shading.kind), ("power-limited", SeriesKind::Shading));
    assert!(shading.elements > 0, "the limit is reached and shaded");
    assert!(contains_all(&figure.panels[1].y_range, [100.0, 40.0]), "supply and minimum");
    let drawn = figure.panels[0].series.iter().find(|s| s.name == "bus power drawn");
    let (low, high) = drawn.and_then(|s| s.y_data).expect("bus power data");
    let column: Vec<f64> = output.extra_columns.column("power").expect("power").collect();
    let max = column.iter().copied().fold(f64::MIN, f64::max);
    assert!((high - max).abs() < 1e-9 && low >= 0.0, "{low}..{high} vs max {max}");
    let without = tethered();
    let mut csv = Vec::new();
    let output = flown(&without);
    tmav_scenario::write_trajectory_csv(&output.samples, &output.extra_columns, &mut csv)
        .expect("in memory");
    let none = tmav_plot::power_figure(&without, std::str::from_utf8(&csv).expect("UTF-8"));
    assert!(none.expect("reads").is_none());
}

/// On a moving base the path plot draws the base's path (where the winch rides) and the
/// recorded reference, which moves with the base, instead of the waypoints (given in the
/// base's frame, they are no inertial points).
#[test]
fn a_moving_base_draws_its_path() {
    let scenario = shortened(include_str!("../../../../fixtures/truck-follow-paper.json"), 30.0);
    let output = flown(&scenario);
    let figures = run_figures(&scenario, &output.samples).unwrap_or_else(|e| panic!("{e}"));
    let path = figure(&figures, "path.svg");
    check_figure(path);
    for panel in &path.panels {
        let names: Vec<&str> = panel.series.iter().map(|s| s.name.as_str()).collect();
        assert!(names.contains(&"the base's path (at the winch)"), "{names:?}");
        assert!(!names.contains(&"waypoints (in order)"), "{names:?}");
    }
}

/// The replay's scene on a moving base: no waypoints (they are in the base's frame) and the
/// anchor where the base has the winch at t = 0 (the truck's reference point is 1 m up, the
/// winch 2 m behind and 1.5 m above it); on a fixed base the waypoints and the anchor as given.
#[test]
fn the_replay_scene_of_a_moving_base() {
    let scenario = shortened(include_str!("../../../../fixtures/truck-follow-paper.json"), 1.0);
    let scene = tmav_plot::ReplayScene::of(&scenario);
    assert!(scene.waypoints.is_empty());
    assert_eq!(scene.anchor, Some(glam::DVec3::new(-2.0, 0.0, 2.5)));
    let fixed = tmav_plot::ReplayScene::of(&tethered());
    assert_eq!(fixed.waypoints.len(), 5);
    assert_eq!(fixed.anchor, Some(glam::DVec3::ZERO));
}
