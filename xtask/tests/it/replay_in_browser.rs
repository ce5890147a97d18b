//! The 3-D replay in a real browser (headless Chromium, as `report_in_browser`): the canvas
//! draws, its first and last frames differ, two runs differ, the slider moves the frame,
//! a frame is a pure function of the slider's time (the same with JavaScript's clock
//! frozen), playing advances the time at the speed chosen, nothing is logged as an error,
//! and the decoded data matches `trajectory.csv`.

use std::collections::BTreeMap;
use std::path::Path;

use crate::report_in_browser::{find_chromium, measured_text, render};
use crate::short_runs::{arg, read, short_fixture, xtask_ok};
use crate::temp_folder::TempFolder;

/// First in `<head>`: records uncaught errors, rejected promises and console errors and
/// warnings, before the page's own scripts run.
const WATCH_ERRORS: &str = r#"<script>
window.__errors = [];
window.addEventListener('error', (e) => window.__errors.push('error: ' + e.message));
window.addEventListener('unhandledrejection', (e) => window.__errors.push('rejection: ' + e.reason));
for (const level of ['error', 'warn']) {
  const original = console[level];
  console[level] = (...args) => { window.__errors.push(level + ': ' + args.join(' ')); original.apply(console, args); };
}
</script>
"#;

/// After `WATCH_ERRORS` for the frozen run: `Date`, `performance.now` and the animation
/// frames' time stamps stand still.
const FREEZE_CLOCK: &str = r#"<script>
(() => {
  const frozen = 1700000000000;
  const RealDate = Date;
  window.Date = class extends RealDate {
    constructor(...a) { if (a.length === 0) super(frozen); else super(...a); }
    static now() { return frozen; }
  };
  performance.now = () => 0;
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (callback) => raf(() => callback(0));
})();
</script>
"#;

/// Last in `<body>`: once loaded, for every player: the canvas' hash and inked pixels at the
/// first, middle and last time and again at the first and middle (moving the slider as a
/// user does: its value, then an `input` event); the decoded state at four frame times;
/// then plays the first player for 2 s of (virtual) time. Writes it all into a `<pre>`.
const MEASURE: &str = r#"<script>
window.addEventListener('load', () => {
  const hash = (canvas) => {
    const d = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
    let h = 2166136261, ink = 0;
    for (let i = 0; i < d.length; i++) { h ^= d[i]; h = Math.imul(h, 16777619) >>> 0; }
    for (let i = 0; i < d.length; i += 4) if (d[i] < 250 || d[i + 1] < 250 || d[i + 2] < 250) ink++;
    return h.toString(16) + ':' + ink;
  };
  const rows = [];
  for (const p of tmavReplay.players) {
    const n = p.times.length, t0 = p.times[0], t1 = p.times[n - 1], tm = 0.5 * (t0 + t1);
    const at = (t) => { p.slider.value = String(t); p.slider.dispatchEvent(new Event('input')); return hash(p.canvas); };
    rows.push(['frames', p.data.id, at(t0), at(tm), at(t1), at(t0), at(tm)].join(' '));
    for (const k of [0, Math.floor(n / 3), Math.floor((2 * n) / 3), n - 1]) {
      const t = p.times[k], s = p.sample(t);
      const bx = p.bodyAxis(t, [1, 0, 0]), bz = p.bodyAxis(t, [0, 0, 1]);
      rows.push(['sample', p.data.id, t, s.x, s.y, s.z, p.steps.x, p.steps.y, p.steps.z, ...bx, ...bz].join(' '));
    }
  }
  const p = tmavReplay.players[0];
  // The playback clock, step by step: animation-frame stamps 100 ms apart, then 2 s apart
  // (a hidden tab), at three speeds; no frame is requested meanwhile.
  const requestFrame = window.requestAnimationFrame;
  window.requestAnimationFrame = () => 0;
  for (const speed of ['0.25', '1', '5']) {
    p.speedSelect.value = speed;
    p.speedSelect.dispatchEvent(new Event('change'));
    p.setTime(p.times[0]);
    p.playing = true;
    p.lastStamp = null;
    p.tick(1000);
    const first = p.time;
    p.tick(1100);
    const second = p.time;
    p.tick(3100);
    rows.push(['speed', speed, second - first, p.time - second, first - p.times[0]].join(' '));
    p.playing = false;
  }
  window.requestAnimationFrame = requestFrame;
  p.speedSelect.value = '1';
  p.setTime(p.times[0]);
  p.button.click();
  setTimeout(() => {
    p.pause();
    rows.push('played ' + (p.time - p.times[0]));
    rows.push('errors ' + JSON.stringify(window.__errors));
    const out = document.createElement('pre');
    out.id = 'measured';
    out.textContent = rows.join('\n');
    document.body.appendChild(out);
  }, 2000);
});
</script>
"#;

/// What the measuring script found.
#[derive(Debug, Default)]
struct Found {
    /// Per player id: the five frame hashes (`hash:ink`).
    frames: BTreeMap<String, Vec<String>>,
    /// Per player id: `[t, x, y, z, step x, step y, step z, body x (3), body z (3)]`.
    samples: BTreeMap<String, Vec<[f64; 13]>>,
    played: f64,
    /// Per speed: the time advanced by a 100 ms step, by a 2 s step, and by the first
    /// stamp (which only starts the clock).
    speeds: Vec<(f64, [f64; 3])>,
    errors: String,
}

fn measured(dom: &str) -> Found {
    let mut found = Found::default();
    for line in measured_text(dom).lines() {
        let fields: Vec<&str> = line.split(' ').collect();
        match fields[0] {
            "frames" => {
                found.frames.insert(
                    fields[1].to_owned(),
                    fields[2..].iter().map(|s| (*s).to_owned()).collect(),
                );
            }
            "sample" => {
                let mut values = [0.0; 13];
                for (value, text) in values.iter_mut().zip(&fields[2..]) {
                    *value = text.parse().unwrap_or_else(|_| panic!("bad number in {line:?}"));
                }
                found.samples.entry(fields[1].to_owned()).or_default().push(values);
            }
            "played" => found.played = fields[1].parse().unwrap_or(f64::NAN),
            "speed" => {
                let number = |k: usize| fields[k].parse().unwrap_or(f64::NAN);
                found.speeds.push((number(1), [number(2), number(3), number(4)]));
            }
            "errors" => found.errors = fields[1..].join(" "),
            _ => {}
        }
    }
    found
}

/// The page with the watching script first in `<head>` (and the frozen clock, if asked)
/// and the measuring script last in `<body>`, written beside it.
fn instrumented(page: &Path, frozen: bool) -> std::path::PathBuf {
    let html = String::from_utf8(read(page)).unwrap_or_default();
    let head = if frozen {
        format!("<head>\n{WATCH_ERRORS}{FREEZE_CLOCK}")
    } else {
        format!("<head>\n{WATCH_ERRORS}")
    };
    let html = html.replacen("<head>\n", &head, 1);
    let (before, after) = html.rsplit_once("</body>").unwrap_or_else(|| panic!("no </body>"));
    let path =
        page.with_file_name(format!("measure-{}.html", if frozen { "frozen" } else { "running" }));
    std::fs::write(&path, format!("{before}{MEASURE}</body>{after}"))
        .unwrap_or_else(|e| panic!("{e}"));
    path
}

/// The rotation matrix's first and third columns (body x and z in the world) of ZYX Euler
/// angles, written out by hand: `R = Rz(yaw) Ry(pitch) Rx(roll)`.
fn body_axes([roll, pitch, yaw]: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let (sr, cr) = roll.sin_cos();
    let (sp, cp) = pitch.sin_cos();
    let (sy, cy) = yaw.sin_cos();
    ([cy * cp, sy * cp, -sp], [cy * sp * cr + sy * sr, sy * sp * cr - cy * sr, cp * cr])
}

/// The decoded states against the run's `trajectory.csv`, at frame times (which are the
/// file's times exactly): positions within half a quantisation step (plus 1e-9 m of
/// decoding round-off); body axes within 2e-4 (each quaternion component is rounded to
/// 1/32766, and a rotation's axes move by at most about twice that per component).
fn assert_decoded_as_recorded(found: &Found, out: &Path, runs: &[&str]) {
    for name in runs {
        let csv =
            String::from_utf8(read(&out.join(name).join("trajectory.csv"))).unwrap_or_default();
        let samples = tmav_scenario::read_trajectory_csv(&csv).unwrap_or_else(|e| panic!("{e}"));
        let checked = found
            .samples
            .get(&format!("replay-{name}"))
            .unwrap_or_else(|| panic!("no samples of {name}"));
        assert_eq!(checked.len(), 4);
        for v in checked {
            let s = samples
                .iter()
                .find(|s| s.time == v[0])
                .unwrap_or_else(|| panic!("{name}: no sample at t = {}", v[0]));
            for axis in 0..3 {
                let recorded = s.position.to_array()[axis];
                assert!(
                    (v[1 + axis] - recorded).abs() <= 0.5 * v[4 + axis] + 1e-9,
                    "{name} t = {}: position {axis} {} vs {recorded}",
                    v[0],
                    v[1 + axis]
                );
            }
            let (x, z) = body_axes(s.euler);
            for k in 0..3 {
                assert!(
                    (v[7 + k] - x[k]).abs() < 2e-4 && (v[10 + k] - z[k]).abs() < 2e-4,
                    "{name} t = {}: body axes {v:?} vs {x:?} {z:?}",
                    v[0]
                );
            }
        }
    }
}

/// A copy of the run folder `from` named `octo-short`, its `trajectory.csv` with the
/// columns of later issues appended: `rotor_K_thrust` and `rotor_K_command` for eight
/// rotors (a share of the thrust each, varying by rotor) and a base moving at 0.5 m/s.
fn with_future_columns(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap_or_else(|e| panic!("{e}"));
    let spec = String::from_utf8(read(&from.join("scenario.json"))).unwrap_or_default();
    let mut json: serde_json::Value = serde_json::from_str(&spec).unwrap_or_else(|e| panic!("{e}"));
    json["name"] = "octo-short".into();
    std::fs::write(to.join("scenario.json"), json.to_string()).unwrap_or_else(|e| panic!("{e}"));
    std::fs::copy(from.join("summary.json"), to.join("summary.json"))
        .unwrap_or_else(|e| panic!("{e}"));
    let csv = String::from_utf8(read(&from.join("trajectory.csv"))).unwrap_or_default();
    let mut lines = csv.lines();
    let mut text = lines.next().unwrap_or_default().to_owned();
    for k in 1..=8 {
        text.push_str(&format!(",rotor_{k}_thrust,rotor_{k}_command"));
    }
    text.push_str(",base_x,base_y,base_z\n");
    for line in lines {
        let t: f64 = line.split(',').next().and_then(|v| v.parse().ok()).unwrap_or(0.0);
        text.push_str(line);
        for k in 1..=8 {
            let thrust = 2.0 + 0.3 * f64::from(k) + (t + f64::from(k)).sin();
            text.push_str(&format!(",{thrust},{}", thrust + 0.2));
        }
        text.push_str(&format!(",{},0,0\n", 0.5 * t));
    }
    std::fs::write(to.join("trajectory.csv"), text).unwrap_or_else(|e| panic!("{e}"));
}

#[test]
#[ignore = "needs Chromium: run with --ignored or `cargo xtask ci`"]
fn replay_draws_moves_and_is_a_pure_function_of_time_in_headless_chromium() {
    let chromium = find_chromium();
    let scratch = TempFolder::new("replay-browser");
    let runs = ["tethered-short", "free-short", "lumped-short"];
    let files = [
        short_fixture(scratch.path(), "paper-tethered", runs[0], 16.0),
        short_fixture(scratch.path(), "paper-free", runs[1], 16.0),
        short_fixture(scratch.path(), "paper-tethered-lumped", runs[2], 3.0),
    ];
    let out = scratch.path().join("out");
    xtask_ok(&[
        "run-scenario",
        arg(&files[0]),
        arg(&files[1]),
        arg(&files[2]),
        "--no-plots",
        "--report",
        "--out",
        arg(&out),
    ]);
    let report = out.join("report.html");
    let render_page = |frozen: bool, label: &str| {
        let page = instrumented(&report, frozen);
        measured(&render(&chromium, &page, &scratch.path().join(format!("profile-{label}")), 1200))
    };
    let running = render_page(false, "running");
    let frozen = render_page(true, "frozen");
    assert_eq!(running.errors, "[]", "errors or warnings logged");
    assert_eq!(frozen.errors, "[]", "errors or warnings logged with the clock frozen");
    let ids: Vec<String> = runs.iter().map(|n| format!("replay-{n}")).collect();
    assert_eq!(running.frames.keys().cloned().collect::<Vec<_>>(), {
        let mut sorted = ids.clone();
        sorted.sort();
        sorted
    });
    for id in &ids {
        let f = &running.frames[id];
        let ink: usize = f[0].split(':').nth(1).and_then(|n| n.parse().ok()).unwrap_or(0);
        assert!(ink > 5000, "{id}: only {ink} pixels drawn");
        assert_ne!(f[0], f[2], "{id}: first and last frame are the same");
        assert_ne!(f[0], f[1], "{id}: the slider did not move the frame");
        assert_eq!((&f[3], &f[4]), (&f[0], &f[1]), "{id}: a time drawn twice gave two frames");
        assert_eq!(f, &frozen.frames[id], "{id}: other frames with the clock frozen");
    }
    assert_ne!(running.frames[&ids[0]][1], running.frames[&ids[1]][1], "two runs, one picture");
    // Played for 2 s of virtual time at 1x: the time moved on (by how much depends on how
    // many animation frames the headless browser produced); frozen, it stays.
    assert!(running.played > 0.0, "playing did not advance the time");
    assert_eq!(frozen.played, 0.0, "with the clock frozen the time cannot advance");
    assert_decoded_as_recorded(&running, &out, &runs);
    // The speed control: a step of the animation frames' stamps advances the replay by the
    // elapsed time times the speed (a hidden tab's 2 s gap by at most 0.25 s times it), the
    // first stamp only starts the clock; to 1e-9 s, the rounding of times near 1 s.
    let speeds: Vec<f64> = running.speeds.iter().map(|(s, _)| *s).collect();
    assert_eq!(speeds, [0.25, 1.0, 5.0], "{:?}", running.speeds);
    for (speed, [short, long, start]) in &running.speeds {
        assert!((short - 0.1 * speed).abs() < 1e-9, "{speed}x: 100 ms advanced {short} s");
        assert!((long - 0.25 * speed).abs() < 1e-9, "{speed}x: a 2 s gap advanced {long} s");
        assert_eq!(*start, 0.0, "{speed}x: the first stamp moved the time");
    }

    // Columns that later issues add (rotors, issue 13; a moving base, issue 15), appended to
    // a copy of a run: the replay draws them, without errors, and so differs from the run.
    with_future_columns(&out.join(runs[0]), &out.join("octo-short"));
    xtask_ok(&["report", arg(&out)]);
    let future = render_page(false, "future");
    assert_eq!(future.errors, "[]", "errors or warnings logged with rotor and base columns");
    let (octo, plain) = (&future.frames["replay-octo-short"], &future.frames[&ids[0]]);
    assert_ne!(octo[1], plain[1], "rotors and base columns changed nothing drawn");
    assert_eq!(plain, &running.frames[&ids[0]], "the other runs draw as before");

    // The replay page alone draws the same frames as the report's players.
    xtask_ok(&["replay", arg(&out)]);
    let alone = measured(&render(
        &chromium,
        &instrumented(&out.join("replay.html"), false),
        &scratch.path().join("profile-alone"),
        1200,
    ));
    assert_eq!(alone.errors, "[]");
    for id in &ids {
        assert_eq!(alone.frames[id], running.frames[id], "{id}: the replay page draws otherwise");
    }
}
