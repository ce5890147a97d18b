//! Bad input is refused with the field's path and the rule.

use tmav_power::{
    Battery, Conductors, Converter, ElectricsConfig, PowerError, RotorDisc, SpoolCircuit,
    TetherCable, TetherElectrics, VehiclePowerModel,
};

fn config() -> ElectricsConfig {
    ElectricsConfig {
        conductors: Conductors::new(2, 0.2e-6, 1.72e-8, 8960.0).unwrap(),
        circuit: SpoolCircuit::DeployedOnly,
        supply_voltage: 48.0,
        converter: Converter { min_input_voltage: 20.0, efficiency: 0.9 },
    }
}

/// An edit of a valid configuration that breaks one rule.
type Change = fn(&mut ElectricsConfig);

fn message<T: std::fmt::Debug>(result: Result<T, PowerError>) -> String {
    result.expect_err("refused").to_string()
}

#[test]
fn conductors_are_checked() {
    for (count, area, resistivity, density, field) in [
        (1, 1e-7, 1.7e-8, 8960.0, "conductors.count"),
        (3, 1e-7, 1.7e-8, 8960.0, "conductors.count"),
        (2, 0.0, 1.7e-8, 8960.0, "conductors.cross_section"),
        (2, -1e-7, 1.7e-8, 8960.0, "conductors.cross_section"),
        (2, 1e-7, 0.0, 8960.0, "conductors.resistivity"),
        (2, 1e-7, -1.0, 8960.0, "conductors.resistivity"),
        (2, 1e-7, f64::NAN, 8960.0, "conductors.resistivity"),
        (2, 1e-7, 1.7e-8, 0.0, "conductors.density"),
    ] {
        let text = message(Conductors::new(count, area, resistivity, density));
        assert!(text.starts_with(field), "{text}");
    }
    let conductors = Conductors::new(2, 1e-7, 1.7e-8, 8960.0).unwrap();
    assert!(message(TetherCable::new(conductors, -0.01)).starts_with("jacket_linear_density"));
}

#[test]
fn electrics_are_checked() {
    let cases: [(Change, &str); 8] = [
        (|c| c.supply_voltage = 0.0, "supply_voltage must be positive"),
        (|c| c.supply_voltage = -48.0, "supply_voltage must be positive"),
        (|c| c.converter.efficiency = 0.0, "converter.efficiency must lie in (0, 1]"),
        (|c| c.converter.efficiency = 1.01, "converter.efficiency must lie in (0, 1]"),
        (|c| c.converter.efficiency = f64::NAN, "converter.efficiency must lie in (0, 1]"),
        (|c| c.converter.min_input_voltage = 0.0, "converter.min_input_voltage must be positive"),
        (
            |c| c.converter.min_input_voltage = 50.0,
            "converter.min_input_voltage must not exceed supply_voltage, got 50 V > 48 V",
        ),
        (
            |c| c.circuit = SpoolCircuit::WholeCable { cable_length: 0.0 },
            "circuit.cable_length must be positive",
        ),
    ];
    for (change, expected) in cases {
        let mut c = config();
        change(&mut c);
        let text = message(TetherElectrics::new(c));
        assert!(text.starts_with(expected), "{text}");
    }
    // The boundaries are allowed: a lossless converter, a minimum at the supply.
    let mut c = config();
    c.converter = Converter { min_input_voltage: 48.0, efficiency: 1.0 };
    assert!(TetherElectrics::new(c).is_ok());
}

#[test]
fn rotors_vehicle_and_battery_are_checked() {
    assert!(message(RotorDisc::new(0.0, 0.7)).starts_with("disc_area"));
    assert!(message(RotorDisc::new(0.05, 0.0)).starts_with("figure_of_merit must lie in (0, 1]"));
    assert!(message(RotorDisc::new(0.05, 1.2)).starts_with("figure_of_merit"));
    assert!(message(RotorDisc::from_diameter(-0.2, 0.7)).starts_with("diameter"));
    let disc = RotorDisc::new(0.05, 0.7).unwrap();
    assert!(message(VehiclePowerModel::new(vec![], 0.8, 0.0, 0.0)).starts_with("rotors"));
    assert!(
        message(VehiclePowerModel::new(vec![disc], 0.0, 0.0, 0.0)).starts_with("drive_efficiency")
    );
    assert!(
        message(VehiclePowerModel::new(vec![disc], 0.8, -1.0, 0.0)).starts_with("avionics_power")
    );
    assert!(
        message(VehiclePowerModel::new(vec![disc], 0.8, 0.0, -1.0)).starts_with("payload_power")
    );
    assert!(message(Battery::new(0.0, 10.0)).starts_with("battery.capacity"));
    assert!(message(Battery::new(10.0, 0.0)).starts_with("battery.max_discharge_power"));
    let battery = Battery::new(10.0, 10.0).unwrap();
    assert!(message(battery.charged_to(1.5)).starts_with("battery.state_of_charge"));
    assert!(message(battery.charged_to(-0.1)).starts_with("battery.state_of_charge"));
}

/// A voltage, a power, a capacity and a cable length of 1e300 are refused with the bound and
/// its constant, the value printed as 1e300.
#[test]
fn values_beyond_the_physical_bounds_are_refused() {
    let mut c = config();
    c.supply_voltage = 1e300;
    assert_eq!(
        message(TetherElectrics::new(c)),
        "supply_voltage must be at most 1e6 V (tmav_power::MAX_VOLTAGE), got 1e300 V"
    );
    let mut c = config();
    c.circuit = SpoolCircuit::WholeCable { cable_length: 1e300 };
    assert!(
        message(TetherElectrics::new(c)).starts_with("circuit.cable_length must be at most 1e6 m")
    );
    let disc = RotorDisc::new(0.05, 0.6).unwrap();
    assert_eq!(
        message(VehiclePowerModel::new(vec![disc], 0.8, 1e300, 0.0)),
        "avionics_power must be at most 1e6 W (tmav_power::MAX_POWER), got 1e300 W"
    );
    assert!(message(Battery::new(1e300, 10.0)).contains("at most 1e12 J (tmav_power::MAX_ENERGY)"));
}
