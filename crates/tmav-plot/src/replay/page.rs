//! The replay in a page: its section (canvas, controls, a note on the data), the script
//! with every replay's data and the player, and a page of replays alone.

use super::Replay;
use super::encode::js_number;
use crate::report::escape_html;

/// The page's player: the renderer, the controls and the decoding of the data.
const PLAYER_JS: &str = include_str!("player.js");

/// The style of the replay sections (added to the page's).
pub(crate) const REPLAY_STYLE: &str = "
section.replay { margin: 1em 0; }
canvas.replay-canvas { display: block; width: 100%; height: auto; border: 1px solid #ddd; cursor: grab; touch-action: none; background: #fff; }
.replay-controls { display: flex; flex-wrap: wrap; gap: 0.6em; align-items: center; margin: 0.4em 0; }
.replay-controls input[type=range] { flex: 1 1 20em; }
.replay-controls output { font-variant-numeric: tabular-nums; min-width: 7em; }
p.replay-note { font-size: 0.85em; color: #333; margin: 0.2em 0; }
";

/// A finite time for an attribute (the slider's range).
fn attribute_number(value: f64) -> String {
    if value.is_finite() { js_number(value) } else { "0".to_owned() }
}

/// The section of one replay: its canvas, controls and a note on what it shows.
pub(crate) fn replay_section(replay: &Replay) -> String {
    let id = escape_html(&replay.element_id());
    let (start, end) = replay.time_span;
    let (start, end) = (attribute_number(start), attribute_number(end));
    let speeds: String = ["0.1", "0.25", "0.5", "1", "2", "5", "10"]
        .iter()
        .map(|s| {
            format!(
                "<option value=\"{s}\"{}>{s}&times;</option>",
                if *s == "1" { " selected" } else { "" }
            )
        })
        .collect();
    let tether = if replay.tether_frames > 0 {
        format!(
            " Tether nodes from <code>tether.csv</code>: {} snapshots, one in {}.",
            replay.tether_frames, replay.tether_stride
        )
    } else {
        String::new()
    };
    let rotors = if replay.rotors > 0 {
        format!(
            " {} rotors, thrust as length along the rotor axis, command as a tick.",
            replay.rotors
        )
    } else {
        String::new()
    };
    let tension = tension_note(replay);
    format!(
        "<section class=\"replay\" id=\"{id}\">\n<h3>Replay: {name}</h3>\n<canvas class=\"replay-canvas\" width=\"960\" height=\"540\" tabindex=\"0\" aria-label=\"3-D replay of {name}\"></canvas>\n<div class=\"replay-controls\"><button type=\"button\" class=\"replay-play\">Play</button><input type=\"range\" class=\"replay-time\" min=\"{start}\" max=\"{end}\" step=\"any\" value=\"{start}\" aria-label=\"time [s]\"><output class=\"replay-clock\">t = {start} s</output><label>speed <select class=\"replay-speed\">{speeds}</select></label><label><input type=\"checkbox\" class=\"replay-follow\"> follow the vehicle</label><button type=\"button\" class=\"replay-reset\">Reset view</button></div>\n<p class=\"replay-note\">Drag to orbit, wheel to zoom, double-click to reset the view. The vehicle is drawn enlarged (5 % of the scene, at most a tenth of its distance to the winch), with its body axes x (red), y (green), z (blue); the tether is coloured by tension (scale at the bottom right; grey dashes: slack); arrows: disturbance force (wine) and wind (sky blue). Data: {frames} of {samples} samples (one in {stride}).{tether}{rotors}{tension}</p>\n</section>\n",
        name = escape_html(&replay.name),
        frames = replay.frames,
        samples = replay.samples,
        stride = replay.sample_stride,
    )
}

/// What the tension colour scale spans, and the run's peak when known: the scale sees only
/// the recorded rows and snapshots, `summary.json` every step, so the two may differ.
fn tension_note(replay: &Replay) -> String {
    if replay.tension_scale.is_nan() || replay.tension_scale <= 0.0 {
        return String::new();
    }
    let peak = replay.run_peak_tension.filter(|p| p.is_finite()).map_or_else(String::new, |p| {
        format!("; the run's peak over every step (<code>summary.json</code>'s <code>max_tension</code>): {p:.1} N")
    });
    let snapshots = if replay.tether_frames > 0 { " and the tether snapshots" } else { "" };
    format!(
        " Tension colour: 0 to {:.1} N, the largest tension in <code>trajectory.csv</code>'s {} rows{snapshots}{peak}.",
        replay.tension_scale, replay.samples
    )
}

/// The script that plays `replays`: their data, then the player.
pub(crate) fn replay_script<'a>(replays: impl IntoIterator<Item = &'a Replay>) -> String {
    let mut script = String::with_capacity(PLAYER_JS.len() + 65_536);
    script.push_str("<script>\nwindow.tmavReplayData = [\n");
    for replay in replays {
        script.push_str(&replay.data);
        script.push_str(",\n");
    }
    script.push_str("];\n</script>\n<script>\n");
    script.push_str(PLAYER_JS);
    script.push_str("</script>\n");
    script
}

/// A page holding only `replays`, one after the other: self-contained, offline.
#[must_use]
pub fn replay_page(title: &str, replays: &[Replay]) -> String {
    let mut html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>{title}</title>\n<style>body {{ font-family: sans-serif; margin: 1.5em auto; max-width: 1040px; padding: 0 1em; color: #111; }}{REPLAY_STYLE}</style>\n</head>\n<body>\n<h1>{title}</h1>\n",
        title = escape_html(title)
    );
    for replay in replays {
        html.push_str(&replay_section(replay));
    }
    html.push_str(&replay_script(replays.iter()));
    html.push_str("</body>\n</html>\n");
    html
}
