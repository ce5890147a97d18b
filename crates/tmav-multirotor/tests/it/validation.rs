//! Bad rotors and rotor sets are refused with the rotor, the field and the rule; sets that
//! cannot produce some torque are refused with the reason (D15's effectiveness matrix of rank
//! below 4).

use glam::DVec3;
use tmav_multirotor::*;

use crate::layouts::rotor_properties;

fn rotor_at(x: f64, y: f64, spin: Spin) -> Rotor {
    Rotor {
        position_body: DVec3::new(x, y, 0.0),
        thrust_axis_body: DVec3::Z,
        spin,
        properties: rotor_properties(),
    }
}

fn quad_plus(spins: [Spin; 4]) -> Vec<Rotor> {
    let hubs = [(0.2, 0.0), (0.0, 0.2), (-0.2, 0.0), (0.0, -0.2)];
    hubs.iter().zip(spins).map(|(&(x, y), spin)| rotor_at(x, y, spin)).collect()
}

use Spin::{Clockwise as Cw, CounterClockwise as Ccw};

#[test]
fn a_valid_quad_is_accepted() {
    let airframe = Airframe::new(quad_plus([Ccw, Cw, Ccw, Cw])).expect("a plain quad is valid");
    assert_eq!(airframe.rotor_count(), 4);
}

/// Every hub on the body X axis: no rotor can roll the body.
#[test]
fn rotors_on_a_line_are_refused() {
    let rotors = vec![
        rotor_at(-0.3, 0.0, Ccw),
        rotor_at(-0.1, 0.0, Cw),
        rotor_at(0.1, 0.0, Ccw),
        rotor_at(0.3, 0.0, Cw),
    ];
    let error = Airframe::new(rotors).expect_err("a line of rotors accepted");
    assert_eq!(error, AirframeError::RankDeficient(RankDeficiency::AllOnALine));
    assert!(error.to_string().contains("one line"), "{error}");
    // Also a line that misses the centre of mass (roll torque tied to thrust).
    let offset = vec![
        rotor_at(-0.3, 0.1, Ccw),
        rotor_at(-0.1, 0.1, Cw),
        rotor_at(0.1, 0.1, Ccw),
        rotor_at(0.3, 0.1, Cw),
    ];
    assert_eq!(
        Airframe::new(offset),
        Err(AirframeError::RankDeficient(RankDeficiency::AllOnALine))
    );
}

/// An octo-X whose rotors all spin counter-clockwise cannot yaw without changing its thrust.
#[test]
fn rotors_all_spinning_one_way_are_refused() {
    let octo = Airframe::octo_x(0.3, &rotor_properties()).unwrap();
    let rotors: Vec<Rotor> = octo.rotors().iter().map(|r| Rotor { spin: Ccw, ..*r }).collect();
    let error = Airframe::new(rotors).expect_err("one-way spins accepted");
    assert_eq!(error, AirframeError::RankDeficient(RankDeficiency::AllSpinTheSameWay));
    assert!(error.to_string().contains("spin the same way"), "{error}");
}

/// A quad with neighbouring rotors spinning the same way: the yaw row is the difference of the
/// roll and pitch rows, so some torque combination is out of reach; neither of the named
/// reasons applies and the dependency is reported as such.
#[test]
fn other_dependent_sets_are_refused_with_the_measure() {
    let error = Airframe::new(quad_plus([Ccw, Ccw, Cw, Cw])).expect_err("dependent set accepted");
    assert!(
        matches!(error, AirframeError::RankDeficient(RankDeficiency::Dependent { hadamard_ratio }) if hadamard_ratio.abs() < 1e-10),
        "{error:?}"
    );
    let three = quad_plus([Ccw, Cw, Ccw, Cw])[..3].to_vec();
    assert_eq!(
        Airframe::new(three),
        Err(AirframeError::RankDeficient(RankDeficiency::TooFewRotors { count: 3 }))
    );
    assert_eq!(Airframe::new(Vec::new()), Err(AirframeError::NoRotors));
}

/// One broken field at a time on rotor 3 (index 2): the error names the rotor and the field.
#[test]
fn bad_rotor_fields_are_refused_and_named() {
    let good = rotor_properties();
    let cases: Vec<(RotorProperties, &str)> = vec![
        (RotorProperties { thrust_coefficient: 0.0, ..good }, "thrust_coefficient"),
        (RotorProperties { thrust_coefficient: f64::NAN, ..good }, "thrust_coefficient"),
        (RotorProperties { torque_coefficient: -1e-7, ..good }, "torque_coefficient"),
        (RotorProperties { speed_min: -1.0, ..good }, "speed_min"),
        (RotorProperties { speed_max: 200.0, ..good }, "speed_min must be below speed_max"),
        (RotorProperties { speed_max: 100.0, ..good }, "speed_min must be below speed_max"),
        (RotorProperties { speed_max: f64::INFINITY, ..good }, "speed_min must be below speed_max"),
        (
            RotorProperties {
                motor: MotorLag { time_constant_up: -0.02, time_constant_down: 0.04 },
                ..good
            },
            "motor.time_constant_up",
        ),
        (
            RotorProperties {
                motor: MotorLag { time_constant_up: 0.02, time_constant_down: -0.04 },
                ..good
            },
            "motor.time_constant_down",
        ),
        (
            RotorProperties { drag: RotorDrag::Linear { coefficient: -1e-4 }, ..good },
            "drag.coefficient",
        ),
        (
            RotorProperties {
                motor: MotorLag { time_constant_up: 1e300, time_constant_down: 0.04 },
                ..good
            },
            "motor.time_constant_up must be at most 1e3 s (tmav_multirotor::MAX_MOTOR_TIME_CONSTANT), got 1e300 s",
        ),
    ];
    for (properties, field) in cases {
        let mut rotors = quad_plus([Ccw, Cw, Ccw, Cw]);
        rotors[2].properties = properties;
        let error = Airframe::new(rotors).expect_err("bad rotor accepted");
        let message = error.to_string();
        assert!(message.starts_with("rotor 3: ") && message.contains(field), "{message}");
    }
    let mut tilted = quad_plus([Ccw, Cw, Ccw, Cw]);
    tilted[0].thrust_axis_body = DVec3::new(0.1, 0.0, 1.0);
    let error = Airframe::new(tilted).expect_err("non-unit axis accepted");
    assert!(
        matches!(error, AirframeError::ThrustAxis { index: 0, .. })
            && error.to_string().contains("unit vector"),
        "{error}"
    );
    let mut lost = quad_plus([Ccw, Cw, Ccw, Cw]);
    lost[1].position_body.y = f64::NAN;
    assert!(matches!(Airframe::new(lost), Err(AirframeError::Position { index: 1, .. })));
}

/// Axes that cancel, and layout parameters out of range.
#[test]
fn bad_layouts_are_refused() {
    let mut opposed = quad_plus([Ccw, Cw, Ccw, Cw]);
    opposed[1].thrust_axis_body = -DVec3::Z;
    opposed[3].thrust_axis_body = -DVec3::Z;
    assert_eq!(Airframe::new(opposed), Err(AirframeError::NoThrustDirection));
    let p = rotor_properties();
    for arm in [0.0, -0.3, f64::NAN] {
        assert!(matches!(Airframe::octo_x(arm, &p), Err(AirframeError::ArmLength(_))));
    }
    for efficiency in [0.0, 1.5, f64::NAN] {
        let error = Airframe::coaxial_x8(0.3, 0.1, efficiency, &p).expect_err("bad efficiency");
        assert!(error.to_string().contains("lower_rotor_efficiency"), "{error}");
    }
    assert!(matches!(
        Airframe::coaxial_x8(0.3, -0.1, 1.0, &p),
        Err(AirframeError::RotorSeparation(_))
    ));
    for eta in [-0.1, 1.01, f64::NAN] {
        assert!(RotorCondition::degraded(eta).is_err());
    }
}

/// A time constant of zero is a lag-free motor (the paper's limit case): accepted, and its
/// speed is the command at once, whatever the time since the command.
#[test]
fn a_lag_free_motor_is_at_its_command_at_once() {
    let mut rotors = quad_plus([Ccw, Cw, Ccw, Cw]);
    for rotor in &mut rotors {
        rotor.properties.motor = MotorLag { time_constant_up: 0.0, time_constant_down: 0.0 };
    }
    let airframe = Airframe::new(rotors).expect("lag-free motors are valid");
    let properties = airframe.rotors()[0].properties;
    for elapsed in [0.0, 1e-9, 0.002] {
        assert_eq!(properties.speed_after(300.0, 600.0, elapsed), 600.0);
        assert_eq!(properties.speed_after(600.0, 300.0, elapsed), 300.0);
    }
    assert_eq!(properties.speed_rate(300.0, 600.0), 0.0);
}
