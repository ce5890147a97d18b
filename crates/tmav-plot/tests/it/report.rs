//! The report page: structure, escaping, and no reference to anything outside the file.

use tmav_plot::{Replay, ReplayScene, ReportRun, escape_html, replay, report_html, run_figures};
use tmav_scenario::{Scenario, parse_spec};

fn scenario(text: &str, description: &str) -> Scenario {
    let mut spec = parse_spec(text).unwrap_or_else(|e| panic!("{e}"));
    spec.description = description.to_owned();
    Scenario::from_spec(spec).unwrap_or_else(|e| panic!("{e:?}"))
}

/// The replay of a run, from its samples written as `trajectory.csv`.
fn replay_of(scenario: &Scenario, samples: &[tmav_scenario::Sample]) -> Replay {
    let mut csv = Vec::new();
    tmav_scenario::write_trajectory_csv(samples, &tmav_scenario::ExtraColumns::none(), &mut csv)
        .unwrap_or_else(|e| panic!("{e}"));
    let text = String::from_utf8(csv).unwrap_or_else(|e| panic!("{e}"));
    replay(scenario.name(), &ReplayScene::of(scenario), &text, None)
        .unwrap_or_else(|e| panic!("{e}"))
}

/// The report of two runs, with their replays when `replays` is set, and its number of plots.
fn page_with(replays: bool) -> (String, usize) {
    let a = scenario(
        include_str!("../../../../fixtures/tension-step.json"),
        "tension <step> & \"quotes\" 'here'",
    );
    let b = scenario(include_str!("../../../../fixtures/height-step.json"), "height step");
    let outputs = [&a, &b].map(|s| tmav_scenario::run(s).unwrap_or_else(|e| panic!("{e}")));
    let figures: Vec<_> = [&a, &b]
        .iter()
        .zip(&outputs)
        .map(|(s, o)| run_figures(s, &o.samples).unwrap_or_else(|e| panic!("{e}")))
        .collect();
    let comparison =
        tmav_plot::error_rms_figure(&[(&a, &outputs[0].samples), (&b, &outputs[1].samples)])
            .unwrap_or_else(|e| panic!("{e}"));
    let replayed: Vec<Replay> =
        [&a, &b].iter().zip(&outputs).map(|(s, o)| replay_of(s, &o.samples)).collect();
    let shown = |i: usize| replays.then(|| &replayed[i]);
    let runs = [
        ReportRun {
            scenario: &a,
            summary: &outputs[0].summary,
            figures: &figures[0],
            replay: shown(0),
        },
        ReportRun {
            scenario: &b,
            summary: &outputs[1].summary,
            figures: &figures[1],
            replay: shown(1),
        },
    ];
    let count = figures.iter().map(Vec::len).sum::<usize>() + 1;
    (report_html("two <runs>", &runs, Some(&comparison)), count)
}

fn page() -> (String, usize) {
    page_with(false)
}

#[test]
fn every_plot_is_inline_once_with_a_unique_id() {
    let (html, count) = page();
    assert_eq!(html.matches("<figure class=\"plot\"").count(), count);
    assert_eq!(html.matches("<svg ").count(), count);
    let mut ids: Vec<&str> = html
        .split("<figure class=\"plot\" id=\"")
        .skip(1)
        .filter_map(|rest| rest.split('"').next())
        .collect();
    let n = ids.len();
    ids.sort_unstable();
    ids.dedup();
    assert_eq!(ids.len(), n, "figure ids are unique");
    for id in ["plot-error-rms", "plot-tension-step-tether", "plot-height-step-position"] {
        assert!(ids.contains(&id), "{id}");
    }
}

#[test]
fn text_from_scenario_files_is_escaped() {
    let (html, _) = page();
    assert!(html.contains("tension &lt;step&gt; &amp; &quot;quotes&quot; &#39;here&#39;"));
    assert!(!html.contains("<step>"));
    assert!(html.contains("<title>two &lt;runs&gt;</title>"));
}

/// Self-contained: no script, style sheet, image, font or frame is fetched from anywhere.
/// The only URL is the SVG namespace name, which browsers never fetch. Without replays the
/// page has no script at all; with them, its scripts are inline (no `src`), and the player
/// makes no request (no fetch, XMLHttpRequest, import or web socket).
#[test]
fn page_references_nothing_outside_itself() {
    for replays in [false, true] {
        let (html, _) = page_with(replays);
        for forbidden in [
            "<link",
            "<img",
            "<iframe",
            "src=",
            "url(",
            "@import",
            "fetch(",
            "XMLHttpRequest",
            "import(",
            "WebSocket",
            "navigator.sendBeacon",
        ] {
            assert!(!html.contains(forbidden), "{forbidden}");
        }
        assert_eq!(html.contains("<script"), replays);
        let urls = html.matches("http").count();
        let namespaces = html.matches("xmlns=\"http://www.w3.org/2000/svg\"").count();
        assert_eq!(urls, namespaces);
    }
}

/// Each run with a replay gets its section (canvas, slider, play button) inside its run
/// section, above its plots, and the page gets the player once.
#[test]
fn replays_sit_in_their_run_sections_with_one_player() {
    let (html, _) = page_with(true);
    assert_eq!(html.matches("<canvas class=\"replay-canvas\"").count(), 2);
    assert_eq!(html.matches("class=\"replay-time\"").count(), 2);
    assert_eq!(html.matches("window.tmavReplay = ").count(), 1);
    for name in ["tension-step", "height-step"] {
        let section = html.find(&format!("<section id=\"run-{name}\"")).unwrap_or(usize::MAX);
        let replay =
            html.find(&format!("<section class=\"replay\" id=\"replay-{name}\"")).unwrap_or(0);
        let first_plot = html.find(&format!("id=\"plot-{name}-position\"")).unwrap_or(0);
        assert!(section < replay && replay < first_plot, "{name}: {section} {replay} {first_plot}");
    }
}

#[test]
fn summary_and_parameters_are_side_by_side() {
    let (html, _) = page();
    assert!(html.contains(
        "<thead><tr><th>metric</th><th>tension-step</th><th>height-step</th></tr></thead>"
    ));
    assert!(html.contains(
        "<thead><tr><th>field</th><th>tension-step</th><th>height-step</th></tr></thead>"
    ));
    // The runs differ in their tether: that row is marked, and an identical one is not.
    assert!(html.contains(
        "<tr class=\"differs\"><td>tether.kind &ne;</td><td>viscoelastic</td><td>none</td></tr>"
    ));
    assert!(html.contains("<tr><td>environment.gravity</td>"));
}

#[test]
fn escaping_covers_the_five_special_characters() {
    assert_eq!(escape_html("a&b<c>d\"e'f"), "a&amp;b&lt;c&gt;d&quot;e&#39;f");
    assert_eq!(escape_html("plain ü"), "plain ü");
}

/// Issue 17's budget: the report of the four default flights (70 s each, every plot, the
/// comparison and four replays, as `cargo xtask run-scenario --report` writes it) stays
/// under 3 MB. It is 2.00 MB (docs/plots.md).
#[test]
fn the_default_four_flight_report_stays_under_3_mb() {
    let scenarios: Vec<Scenario> = [
        include_str!("../../../../fixtures/paper-free.json"),
        include_str!("../../../../fixtures/paper-tethered.json"),
        include_str!("../../../../fixtures/paper-free-inner-loop.json"),
        include_str!("../../../../fixtures/paper-tethered-inner-loop.json"),
    ]
    .iter()
    .map(|text| Scenario::from_json(text).unwrap_or_else(|e| panic!("{e:?}")))
    .collect();
    let outputs: Vec<_> =
        scenarios.iter().map(|s| tmav_scenario::run(s).unwrap_or_else(|e| panic!("{e}"))).collect();
    let figures: Vec<_> = scenarios
        .iter()
        .zip(&outputs)
        .map(|(s, o)| run_figures(s, &o.samples).unwrap_or_else(|e| panic!("{e}")))
        .collect();
    let replays: Vec<Replay> =
        scenarios.iter().zip(&outputs).map(|(s, o)| replay_of(s, &o.samples)).collect();
    let pairs: Vec<(&Scenario, &[tmav_scenario::Sample])> =
        scenarios.iter().zip(&outputs).map(|(s, o)| (s, o.samples.as_slice())).collect();
    let comparison = tmav_plot::error_rms_figure(&pairs).unwrap_or_else(|e| panic!("{e}"));
    let runs: Vec<ReportRun<'_>> = (0..4)
        .map(|i| ReportRun {
            scenario: &scenarios[i],
            summary: &outputs[i].summary,
            figures: &figures[i],
            replay: Some(&replays[i]),
        })
        .collect();
    let html = report_html("four flights", &runs, Some(&comparison));
    assert!(html.len() < 3_000_000, "the report is {} bytes", html.len());
    for r in &replays {
        assert!(r.data_bytes() < 300_000, "{}: {} bytes of replay data", r.name, r.data_bytes());
    }
}

/// The summary table shows every metric of `summary.json` but the name: the hover-window
/// RMS values of every run, and the rotor and power metrics in a row each when at least one
/// run has them (`-` for a run without), so a rotor failure's saturation time is on the
/// page, not only in the file. The cells are the summary's values, rounded as labelled.
#[test]
fn the_summary_table_shows_hover_rotor_and_power_metrics() {
    let a = scenario(include_str!("../../../../fixtures/tension-step.json"), "a");
    let b = scenario(include_str!("../../../../fixtures/height-step.json"), "b");
    let plain = tmav_scenario::run(&a).unwrap_or_else(|e| panic!("{e}")).summary;
    let mut rotors = tmav_scenario::run(&b).unwrap_or_else(|e| panic!("{e}")).summary;
    rotors.min_rotor_thrust = Some(0.0);
    rotors.max_rotor_thrust = Some(5.0);
    rotors.rotor_saturation_time = Some(19.97);
    rotors.unallocated_torque_rms = Some(30.5234);
    let run = |scenario, summary| ReportRun { scenario, summary, figures: &[], replay: None };
    let html = report_html("t", &[run(&a, &plain), run(&b, &rotors)], None);
    let hover = format!(
        "<tr><td>RMS of E_RMS in the hover windows [m]</td><td>{:.4}</td><td>{:.4}</td></tr>",
        plain.rms_error_hover, rotors.rms_error_hover
    );
    assert!(html.contains(&hover), "no hover row {hover}");
    assert!(
        html.contains("<tr><td>time with a rotor saturated [s]</td><td>-</td><td>19.970</td></tr>")
    );
    assert!(html.contains(
        "<tr><td>RMS of the torque not allocated [N m]</td><td>-</td><td>30.5234</td></tr>"
    ));
    // No run has power: no power row.
    assert!(!html.contains("largest power drawn"));
    let without_rotors = report_html("t", &[run(&a, &plain)], None);
    assert!(!without_rotors.contains("rotor saturated"));
}
