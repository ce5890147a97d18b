//! The tables of docs/power.md for the paper's vehicle (m = 2.132 kg, 2-40 N, tilt 30 deg,
//! body drag area 0.1 m^2, T* = 5 N at the winch) on the lumped fixture's tether material:
//! `cargo run --release -p tmav-envelope --example envelope_tables [straight|best|conductors]`.
//! Markdown rows on standard output; each entry is the highest feasible height, m, and the
//! limit that binds above it.

// An example is a small program: printing its tables is its purpose.
#![allow(clippy::print_stdout)]

#[path = "../benches/support.rs"]
mod support;

use glam::DVec2;
use tmav_envelope::{Envelope, Grid, Limit, PowerLimits};
use tmav_power::{Conductors, TetherCable};

use support::{axis, material, paper_config, power, rotors};

const WINDS: [f64; 7] = [0.0, 2.5, 5.0, 7.5, 10.0, 12.5, 15.0];
const DENSITIES: [f64; 5] = [0.01, 0.02, 0.04, 0.08, 0.12];

/// The envelope of the paper's vehicle on a tether of `linear_density` (kg/m) and `diameter`
/// (m) with the fixture's moduli and drag coefficients, the wind towards `direction`, heights
/// every metre up to `max_height`; with `power`, eight rotors too.
fn envelope(
    linear_density: f64,
    diameter: f64,
    direction: DVec2,
    max_height: f64,
    power: Option<PowerLimits>,
) -> Envelope {
    let mut c = paper_config(Grid {
        horizontal_distances: vec![0.0],
        heights: axis(1.0, max_height, max_height as usize),
        wind_speeds: vec![0.0],
    });
    c.tether.material = material(diameter);
    c.tether.max_tension = 0.05 * c.tether.material.coefficients(1.0).static_stiffness();
    c.tether.linear_density = linear_density;
    c.wind.direction = direction;
    c.vehicle.rotors = power.is_some().then(rotors);
    c.power = power;
    Envelope::new(c).expect("a valid envelope")
}

fn name(limit: Option<Limit>) -> &'static str {
    limit.map_or("grid top", |l| l.name())
}

/// Table 1: straight above the winch.
fn straight() {
    for mu in DENSITIES {
        let e = envelope(mu, 0.01, DVec2::X, 200.0, None);
        let mut row = format!("| {mu} |");
        for wind in WINDS {
            let m = e.max_height(0.0, wind, 1e-4).expect("valid").expect("feasible low down");
            row += &format!(" {:.2} ({}) |", m.height, name(m.binding_above));
        }
        println!("{row}");
    }
}

/// Table 2: the best of distances 0-40 m (every 2 m) downwind, across and upwind.
fn best() {
    for mu in DENSITIES {
        let mut row = format!("| {mu} |");
        for wind in WINDS {
            let mut best: Option<(f64, f64, &str, Option<Limit>)> = None;
            for (side, direction) in [("down", DVec2::X), ("across", DVec2::Y), ("up", -DVec2::X)] {
                let e = envelope(mu, 0.01, direction, 200.0, None);
                for d in axis(0.0, 40.0, 21) {
                    if let Some(m) = e.max_height(d, wind, 1e-3).expect("valid")
                        && best.is_none_or(|b| m.height > b.0 + 1e-9)
                    {
                        best = Some((m.height, d, side, m.binding_above));
                    }
                }
            }
            let (h, d, side, limit) = best.expect("feasible somewhere");
            // In calm air, or straight above the winch, the wind's side does not matter.
            let at =
                if wind == 0.0 || d == 0.0 { format!("{d} m") } else { format!("{side} {d} m") };
            row += &format!(" {h:.2} ({at}, {}) |", name(limit));
        }
        println!("{row}");
    }
}

/// Table 3: two copper conductors of each cross-section plus 15 g/m of jacket, 5 mm outside,
/// eight 10-inch rotors (FM 0.65, drives 0.8, 15 W onboard), converter 0.95, straight up.
fn conductors() {
    for (supply, min_input) in [(48.0, 20.0), (400.0, 160.0)] {
        println!("supply {supply} V, converter from {min_input} V");
        for area_mm2 in [0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1.0, 1.5, 2.5] {
            let conductors = Conductors::new(2, area_mm2 * 1e-6, 1.72e-8, 8960.0).expect("valid");
            let cable = TetherCable::new(conductors, 0.015).expect("valid");
            let power = power(area_mm2 * 1e-6, supply, min_input);
            let e = envelope(cable.linear_density(), 0.005, DVec2::X, 300.0, Some(power));
            let mut row = format!(
                "| {area_mm2} | {:.1} | {:.3} |",
                cable.linear_density() * 1e3,
                conductors.loop_resistance_per_length()
            );
            for wind in [0.0, 10.0] {
                let m = e.max_height(0.0, wind, 1e-3).expect("valid").expect("feasible low down");
                let s = e.point(0.0, m.height, wind).expect("valid").state.expect("steady");
                let p = s.power.expect("with power");
                row += &format!(
                    " {:.1} ({}) | {:.0} W, {:.0} V |",
                    m.height,
                    name(m.binding_above),
                    p.demand.total,
                    p.flow.vehicle_voltage
                );
            }
            println!("{row}");
        }
    }
}

fn main() {
    match std::env::args().nth(1).as_deref() {
        Some("best") => best(),
        Some("conductors") => conductors(),
        _ => straight(),
    }
}
