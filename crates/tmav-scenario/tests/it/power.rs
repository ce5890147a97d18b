//! Power through the tether in the closed loop (issue 16, docs/power.md), against closed
//! forms: a powered hover's steady state against momentum theory and the power balance, the
//! energy books of a run that hits the power limit with a battery, the `U^2/4R` limit
//! flagged exactly where the closed form puts it, and bad power sections refused with their
//! field paths.

use serde_json::{Value, json};
use tmav_scenario::{RunOutput, Scenario, run};

use crate::bad_input::refused_in_both_orders as refused;
use crate::fixtures::fixture_runs;
use crate::{fixture_spec, fixture_text};

/// The recorded run of a fixture.
fn fixture_output(name: &str) -> &'static RunOutput {
    &fixture_runs().iter().find(|r| r.name == name).unwrap_or_else(|| panic!("{name}")).output
}

/// One extra column of a run, by name.
fn column(output: &RunOutput, name: &str) -> Vec<f64> {
    output.extra_columns.column(name).unwrap_or_else(|| panic!("no column {name}")).collect()
}

fn assert_close(actual: f64, expected: f64, relative: f64, what: &str) {
    let error = (actual - expected).abs();
    assert!(error <= relative * expected.abs(), "{what}: {actual} vs {expected} (error {error:e})");
}

/// Loop resistance per metre of a pair of copper conductors of `cross_section` m^2, ohm/m:
/// each conductor carries the current one way, `2 rho_e / A_c`.
fn pair_resistance_per_metre(cross_section: f64) -> f64 {
    2.0 * 1.72e-8 / cross_section
}

/// The powered hover of `power-tethered-hover` at its end (40 s, the vehicle at rest to
/// 1e-13 m/s), against closed forms written out here independently of tmav-power: the thrust
/// is the weight plus the massless tether's pull `m g + T`; four discs share it, each drawing
/// `T_k^{3/2} / (FM sqrt(2 rho A))` (D20); the bus adds 25 W to the shaft power over the
/// drives' 85 %; the converter (95 %) draws that from the tether of `R = 2 rho_e L / A_c`
/// at `U_v = (U + sqrt(U^2 - 4 P R)) / 2`. Tolerance 1e-9 relative: the state is steady to
/// 1e-11 relative (tension 5 N to 1.3e-10 N), and every other step is rounding.
#[test]
fn a_powered_hover_matches_the_steady_closed_form() {
    let output = fixture_output("power-tethered-hover");
    let sample = output.samples.last().expect("samples");
    let (mass, gravity, rho) = (2.132, 9.796, 1.225);
    assert!(sample.velocity.length() < 1e-9, "at rest: {:?}", sample.velocity);
    let thrust = mass * gravity + sample.tension_vehicle;
    assert_close(sample.thrust, thrust, 1e-9, "thrust");
    let area = std::f64::consts::PI * 0.254 * 0.254 / 4.0;
    let share: f64 = thrust / 4.0;
    let shaft = 4.0 * share.powf(1.5) / (0.6 * (2.0 * rho * area).sqrt());
    let bus = shaft / 0.85 + 15.0 + 10.0;
    let resistance = pair_resistance_per_metre(5e-7) * sample.tether_length;
    let input = bus / 0.95;
    let voltage = 0.5 * (200.0 + (200.0_f64.powi(2) - 4.0 * input * resistance).sqrt());
    let current = input / voltage;
    let last = |name: &str| *column(output, name).last().expect("rows");
    assert_close(last("power"), bus, 1e-9, "bus power");
    assert_close(last("power_demand"), bus, 1e-9, "power asked");
    assert_close(last("vehicle_voltage"), voltage, 1e-9, "vehicle voltage");
    assert_close(last("current"), current, 1e-9, "current");
    assert_close(last("tether_loss"), current * current * resistance, 1e-9, "tether loss");
    assert_close(last("supply_power"), 200.0 * current, 1e-9, "supply power");
    assert_eq!(last("power_limited"), 0.0);
    let summary = &output.summary;
    assert_eq!(summary.power_limited_time, Some(0.0));
    assert_eq!(summary.min_battery_energy, None, "no battery");
    assert!(summary.min_vehicle_voltage.expect("with power") < voltage + 1e-9);
    // 40 s at the hover's supply power, but for the first second's transient (<2 %).
    assert_close(summary.energy.expect("with power"), 40.0 * 200.0 * current, 0.02, "energy");
}

/// `power-limited-battery` recorded at every step (sample interval = dt), so the columns
/// are the steps the metrics integrate.
fn limited_run_every_step() -> &'static RunOutput {
    static RUN: std::sync::OnceLock<RunOutput> = std::sync::OnceLock::new();
    RUN.get_or_init(|| {
        let mut spec = fixture_spec("power-limited-battery");
        spec.output.sample_interval = spec.simulation.dt;
        run(&crate::validated(spec)).expect("runs")
    })
}

/// Energy is conserved step by step and over the run: the supply's energy at the winch
/// (the summary's `energy`, summed here from the columns in the same order) is the energy
/// that reached the vehicle's bus through the converter plus the tether's `I^2 R` loss
/// plus the converter's loss; the bus gets, each step, what the rotors draw from the
/// converter, the battery and the unmet part; the battery's energy falls by what it gave.
/// Tolerances: 1e-12 relative on sums of 30,000 terms (rounding), 1e-9 on each step's
/// balance (the power balance's square root cancels about three digits at `U / 2`).
#[test]
fn energy_is_conserved_through_the_tether_and_the_battery() {
    let output = limited_run_every_step();
    let dt = 0.002;
    let steps = output.samples.len() - 1; // the last sample ends the run and starts no step
    let [supply, input, loss, drawn, battery, unmet, energy] = [
        "supply_power",
        "converter_input",
        "tether_loss",
        "power",
        "battery_power",
        "unmet_power",
        "battery_energy",
    ]
    .map(|name| column(output, name));
    let sum = |values: &[f64]| values[..steps].iter().fold(0.0, |acc, p| acc + p * dt);
    let efficiency = 0.95;
    let vehicle: Vec<f64> = input.iter().map(|p| efficiency * p).collect();
    let converter_loss: Vec<f64> = input.iter().map(|p| (1.0 - efficiency) * p).collect();
    let supplied = sum(&supply);
    assert_close(output.summary.energy.expect("with power"), supplied, 1e-12, "summary energy");
    let accounted = sum(&vehicle) + sum(&loss) + sum(&converter_loss);
    assert_close(accounted, supplied, 1e-12, "supply = vehicle + tether loss + converter loss");
    for k in 0..steps {
        assert_close(loss[k] + input[k], supply[k], 1e-9, "supply = loss + converter input");
        let bus = vehicle[k] + battery[k] + unmet[k];
        assert!(
            (bus - drawn[k]).abs() <= 1e-9 * drawn[k],
            "bus at step {k}: {bus} vs {}",
            drawn[k]
        );
    }
    let given = sum(&battery);
    assert_close(1500.0 - energy[steps - 1], given, 1e-12, "battery energy");
    assert_eq!(energy[steps - 1], 0.0, "the battery ran empty");
    assert_eq!(output.summary.min_battery_energy, Some(0.0));
}

/// The limit flag against the closed form `U^2 / 4R` (the converter's 40 V minimum is below
/// `U / 2 = 50 V`, so maximum power transfer binds), with `R = 2 rho_e L / A_c` at each
/// step's deployed length: the recorded capacity is it to 1e-12; every step whose converter
/// would draw more than it (`P / eta`, P what the rotors draw, for steps not cut) is flagged
/// and no other; a flagged step runs the tether at exactly `U / 2` and the capacity. The
/// flag first rises when the climb starts at 10 s.
#[test]
fn the_maximum_power_transfer_limit_is_flagged_exactly_where_it_binds() {
    let output = limited_run_every_step();
    let steps = output.samples.len() - 1;
    let [capacity, drawn, input, voltage, limited, short] = [
        "power_capacity",
        "power",
        "converter_input",
        "vehicle_voltage",
        "power_limited",
        "power_short",
    ]
    .map(|name| column(output, name));
    let per_metre = pair_resistance_per_metre(1e-7);
    let mut flagged = 0;
    let mut first_flag = None;
    for k in 0..steps {
        let sample = &output.samples[k];
        let limit = 100.0 * 100.0 / (4.0 * per_metre * sample.tether_length);
        assert_close(capacity[k], limit, 1e-12, "capacity");
        let wanted = drawn[k] / 0.95;
        if short[k] == 0.0 && (wanted - limit).abs() > 1e-9 * limit {
            assert_eq!(limited[k] == 1.0, wanted > limit, "step {k}: {wanted} W for {limit} W");
        }
        if limited[k] == 1.0 {
            flagged += 1;
            first_flag.get_or_insert(sample.time);
            assert_eq!(voltage[k], 50.0, "step {k} at U/2");
            assert_close(input[k], limit, 1e-12, "converter input at the limit");
        } else {
            assert_eq!(short[k], 0.0, "short only when limited");
        }
    }
    let first = first_flag.expect("the run hits the limit");
    assert!((10.0..10.1).contains(&first), "first flagged at {first} s");
    let limited_time = output.summary.power_limited_time.expect("with power");
    assert_close(limited_time, flagged as f64 * 0.002, 1e-12, "power_limited_time");
}

/// `"power": {"kind": "none"}` and no power section are the same scenario (the fixtures'
/// outputs, which have none, are covered by output_identity).
#[test]
fn an_absent_power_section_is_none() {
    let mut value: Value = serde_json::from_str(&fixture_text("paper-tethered")).expect("JSON");
    value["power"] = json!({"kind": "none"});
    let explicit = tmav_scenario::parse_spec(&value.to_string()).expect("parses");
    assert_eq!(explicit, fixture_spec("paper-tethered"));
}

/// power-tethered-hover as a JSON tree, edited by `edit`.
fn hover_with(edit: impl Fn(&mut Value)) -> Value {
    let mut value: Value =
        serde_json::from_str(&fixture_text("power-tethered-hover")).expect("JSON");
    edit(&mut value);
    value
}

#[test]
fn bad_electrics_are_refused_with_their_field_paths() {
    let cases: [(&str, Value, &str, &[&str]); 8] = [
        (
            "/power/conductors/resistivity",
            json!(0.0),
            "power.conductors.resistivity",
            &["positive"],
        ),
        (
            "/power/conductors/cross_section",
            json!(-1e-7),
            "power.conductors.cross_section",
            &["positive"],
        ),
        ("/power/conductors/count", json!(3), "power.conductors.count", &["even"]),
        ("/power/supply_voltage", json!(0.0), "power.supply_voltage", &["positive"]),
        ("/power/converter/efficiency", json!(1.5), "power.converter.efficiency", &["(0, 1]"]),
        ("/power/converter/efficiency", json!(0.0), "power.converter.efficiency", &["(0, 1]"]),
        (
            "/power/converter/min_input_voltage",
            json!(250.0),
            "power.converter.min_input_voltage",
            &["supply_voltage", "250"],
        ),
        ("/power/rotors/figure_of_merit", json!(1.2), "power.rotors.figure_of_merit", &["(0, 1]"]),
    ];
    for (pointer, bad, path, words) in cases {
        refused(
            &hover_with(|v| *v.pointer_mut(pointer).expect(pointer) = bad.clone()),
            path,
            words,
        );
    }
}

#[test]
fn a_bad_battery_is_refused_with_its_field_path() {
    let battery = |field: &str, bad: Value| {
        hover_with(move |v| {
            let mut b = json!({"kind": "buffer", "capacity": 1000.0, "max_discharge_power": 100.0, "initial_state_of_charge": 1.0});
            b[field] = bad.clone();
            v["power"]["battery"] = b;
        })
    };
    refused(&battery("capacity", json!(0.0)), "power.battery.capacity", &["positive"]);
    refused(
        &battery("max_discharge_power", json!(-5.0)),
        "power.battery.max_discharge_power",
        &["positive"],
    );
    refused(
        &battery("initial_state_of_charge", json!(1.5)),
        "power.battery.initial_state_of_charge",
        &["[0, 1]"],
    );
}

#[test]
fn power_must_fit_the_rest_of_the_scenario() {
    let free = hover_with(|v| v["tether"] = json!({"kind": "none"}));
    refused(&free, "power", &["tether"]);
    let lumped_mass = hover_with(|v| v["power"]["tether_mass"] = json!("from_cable"));
    refused(&lumped_mass, "power.tether_mass", &["lumped_mass"]);
    // The octocopter has eight rotors: four discs do not fit it.
    let mut octocopter: Value =
        serde_json::from_str(&fixture_text("power-limited-battery")).expect("JSON");
    octocopter["power"]["rotors"]["count"] = json!(4);
    refused(&octocopter, "power.rotors.count", &["8"]);
}

/// With `tether_mass: from_cable`, the lumped tether's mass per metre must be the cable's:
/// two 1 mm^2 copper conductors (0.01792 kg/m) in a 0.06208 kg/m jacket make the 0.08 kg/m
/// of tethered-aware-lumped; any other jacket is refused at `tether.linear_density` with
/// the sum the file should state.
#[test]
fn a_lumped_tether_takes_its_mass_from_the_cable_when_asked() {
    let with_jacket = |jacket: f64| {
        let mut value: Value =
            serde_json::from_str(&fixture_text("tethered-aware-lumped")).expect("JSON");
        let mut power = hover_with(|_| {})["power"].clone();
        power["conductors"]["cross_section"] = json!(1e-6);
        power["jacket_linear_density"] = json!(jacket);
        power["tether_mass"] = json!("from_cable");
        value["power"] = power;
        value
    };
    let accepted = with_jacket(0.08 - 2.0 * 1e-6 * 8960.0);
    Scenario::from_json(&accepted.to_string()).expect("the cable is the tether");
    refused(&with_jacket(0.05), "tether.linear_density", &["from_cable", "0.06792", "0.08"]);
}

/// Values of 1e300 ran before: each is refused at its field with tmav-power's bound, named
/// in the rule, and the value printed as 1e300, not as 301 digits.
#[test]
fn absurdly_large_power_values_are_refused_at_their_field() {
    let cases: [(&str, Value, &str, &str); 5] = [
        (
            "/power/avionics_power",
            json!(1e300),
            "power.avionics_power",
            "1e6 W (tmav_power::MAX_POWER)",
        ),
        (
            "/power/payload_power",
            json!(1e300),
            "power.payload_power",
            "1e6 W (tmav_power::MAX_POWER)",
        ),
        (
            "/power/supply_voltage",
            json!(1e300),
            "power.supply_voltage",
            "1e6 V (tmav_power::MAX_VOLTAGE)",
        ),
        (
            "/power/circuit",
            json!({"kind": "whole_cable", "cable_length": 1e300}),
            "power.circuit.cable_length",
            "1e6 m (tmav_power::MAX_CABLE_LENGTH)",
        ),
        (
            "/power/battery",
            json!({"kind": "buffer", "capacity": 1e300, "max_discharge_power": 100.0, "initial_state_of_charge": 1.0}),
            "power.battery.capacity",
            "1e12 J (tmav_power::MAX_ENERGY)",
        ),
    ];
    for (pointer, bad, path, bound) in cases {
        let value = hover_with(|v| *v.pointer_mut(pointer).expect(pointer) = bad.clone());
        refused(&value, path, &["must be at most", bound, "got 1e300"]);
    }
}
