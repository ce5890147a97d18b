//! `cargo xtask bode`: the tether and its tension loop in the frequency domain.

use std::path::PathBuf;

use tmav_plot::TensionLoopResponse;

use crate::output::{OutputFolder, write_file};
use crate::run_scenario::{load_all, workspace_root};

/// Points per decade of the response: smooth curves, a CSV of a few hundred rows.
const POINTS_PER_DECADE: usize = 50;

pub(crate) fn run(file: Option<PathBuf>, out: Option<PathBuf>) -> Result<(), String> {
    let root = workspace_root();
    let file = file.unwrap_or_else(|| root.join("fixtures/paper-tethered.json"));
    let mut scenarios = load_all(std::slice::from_ref(&file))?;
    let (_, scenario) = scenarios.remove(0);
    let tether = scenario.config.plant.tether.ok_or_else(|| {
        format!("{}: tether: the scenario has no tether (kind \"none\"); a Bode plot of the tether needs one", file.display())
    })?;
    let length = tether.initial.length;
    let coefficients = tether.material.coefficients(length);
    let gain = scenario.spec.tether.tension_control().and_then(|law| law.gain()).ok_or_else(|| {
        format!("{}: tether.tension_control: external; the closed tension loop's Bode plot needs a built-in winch law's gain kp", file.display())
    })?;
    let response = TensionLoopResponse::new(coefficients, gain, POINTS_PER_DECADE);
    let figure = tmav_plot::bode_figure(scenario.name(), &response).map_err(|e| e.to_string())?;
    let json = serde_json::json!({
        "scenario": scenario.name(),
        "tether_length": length,
        "ka": coefficients.ka,
        "kb": coefficients.kb,
        "da": coefficients.da,
        "tension_gain": gain,
        "open_loop": {
            "transfer_function": "G(s) = da kb (s + ka/da) / (s (da s + ka + kb))",
            "zeros": response.open_loop_zeros(),
            "poles": response.open_loop_poles(),
        },
        "closed_loop": {
            "transfer_function": "H(s) = kp G(s) / (1 + kp G(s))",
            "zeros": response.closed_loop_zeros(),
            "poles": response.closed_loop_poles(),
        },
        "units": "rad/s for poles and zeros, N/m for ka and kb, N s/m for da, m/(s N) for the gain",
    });
    let mut json_text = serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?;
    json_text.push('\n');
    let out = out.unwrap_or_else(|| root.join("target").join("bode").join(scenario.name()));
    OutputFolder::prepare(&out).map_err(|e| format!("--out {e}; nothing was written"))?;
    write_file(&out.join("bode.svg"), figure.svg.as_bytes())?;
    write_file(&out.join("bode.csv"), response.to_csv().as_bytes())?;
    write_file(&out.join("bode.json"), json_text.as_bytes())?;
    println!(
        "{}: tether at L = {length} m: ka = {:.1} N/m, kb = {:.1} N/m, da = {:.1} N s/m; kp = {gain} m/(s N)",
        scenario.name(),
        coefficients.ka,
        coefficients.kb,
        coefficients.da
    );
    let list =
        |values: &[f64]| values.iter().map(|v| format!("{v:.4}")).collect::<Vec<_>>().join(", ");
    println!(
        "  G(s):             zeros [{}] rad/s, poles [{}] rad/s",
        list(&response.open_loop_zeros()),
        list(&response.open_loop_poles())
    );
    println!(
        "  kp G/(1 + kp G):  zeros [{}] rad/s, poles [{}] rad/s",
        list(&response.closed_loop_zeros()),
        list(&response.closed_loop_poles())
    );
    println!("wrote {}/{{bode.svg,bode.csv,bode.json}}", out.display());
    Ok(())
}
