//! The octocopter rotor by rotor in the loop: the recorded rotor thrusts produce the recorded
//! thrust and torque, the rotors stay within their limits, ideal rotors reproduce the paper's
//! thrust-and-torque model, and bad airframes and failures are refused with the field path.

use tmav_multirotor::{Airframe, MotorLag, RotorDrag, RotorProperties};
use tmav_scenario::spec::{
    AirframeSpec, AttitudeControlSpec, DelaySpec, DetectionSpec, FailureSpec, FaultSpec,
    LayoutSpec, RotorListSpec, RotorPlacementSpec, RotorsSpec, SpinSpec,
};
use tmav_scenario::{RunOutput, Scenario, run};

use crate::{fixture_spec, validated};

fn column(output: &RunOutput, name: &str) -> Vec<f64> {
    output.extra_columns.column(name).unwrap_or_else(|| panic!("no column {name}")).collect()
}

fn airframe(spec: &AirframeSpec) -> Airframe {
    let LayoutSpec::OctoX(arm) = &spec.layout else { panic!("the fixtures fly an octo-X") };
    let r = &spec.rotor;
    let properties = RotorProperties {
        thrust_coefficient: r.thrust_coefficient,
        torque_coefficient: r.torque_coefficient,
        speed_min: r.speed_min,
        speed_max: r.speed_max,
        motor: MotorLag {
            time_constant_up: r.time_constant_up,
            time_constant_down: r.time_constant_down,
        },
        drag: RotorDrag::None,
    };
    Airframe::octo_x(arm.arm_length, &properties).expect("a valid airframe")
}

fn airframe_spec(spec: &tmav_scenario::ScenarioSpec) -> AirframeSpec {
    match &spec.vehicle.rotors {
        RotorsSpec::Airframe(airframe) => airframe.clone(),
        RotorsSpec::None => panic!("an octocopter fixture"),
    }
}

/// The recorded rotor thrusts, through the airframe's effectiveness matrix (computed here from
/// the geometry, independently of the plant's cached factors), give the recorded total thrust
/// and body torque. 1e-9 N and N m: the two sums of eight products differ only in rounding.
#[test]
fn recorded_rotor_thrusts_produce_the_recorded_thrust_and_torque() {
    let spec = fixture_spec("paper-tethered-octocopter");
    let model = airframe(&airframe_spec(&spec));
    let output = run(&validated(spec)).expect("flies");
    let thrusts: Vec<Vec<f64>> =
        (1..=8).map(|k| column(&output, &format!("rotor_{k}_thrust"))).collect();
    let torque = ["torque_x", "torque_y", "torque_z"].map(|name| column(&output, name));
    for (row, sample) in output.samples.iter().enumerate() {
        let rotor_thrusts: Vec<f64> = thrusts.iter().map(|t| t[row]).collect();
        let mut wrench = [0.0; 4];
        for (column, thrust) in model.effectiveness().iter().zip(&rotor_thrusts) {
            for (w, b) in wrench.iter_mut().zip(column) {
                *w += b * thrust;
            }
        }
        assert!(
            (wrench[0] - sample.thrust).abs() < 1e-9,
            "t = {}: {} vs {}",
            sample.time,
            wrench[0],
            sample.thrust
        );
        for axis in 0..3 {
            assert!((wrench[axis + 1] - torque[axis][row]).abs() < 1e-9, "t = {}", sample.time);
        }
    }
}

/// Every rotor's actual thrust and command lie within its limits, 0.25-5 N for the paper's
/// airframe (1e-12 N: the limits are `kT w^2` at the speed limits, computed the same way).
#[test]
fn rotor_thrusts_and_commands_stay_within_their_limits() {
    let output = run(&validated(fixture_spec("paper-free-octocopter"))).expect("flies");
    for k in 1..=8 {
        for name in [format!("rotor_{k}_thrust"), format!("rotor_{k}_command")] {
            for value in column(&output, &name) {
                assert!((0.25 - 1e-12..=5.0 + 1e-12).contains(&value), "{name} = {value}");
            }
        }
    }
    let summary = &output.summary;
    let (min, max) =
        (summary.min_rotor_thrust.expect("rotors"), summary.max_rotor_thrust.expect("rotors"));
    assert!(min >= 0.25 - 1e-12 && max <= 5.0 + 1e-12, "{min}..{max}");
    // The take-off asks for fmax at once: some rotors saturate.
    assert!(summary.rotor_saturation_time.expect("rotors") > 0.0);
}

/// Lag-free rotors with room to spare: speed limits of 0 and 20 N a rotor, motors at their
/// command at once.
fn ideal_rotors(spec: &mut tmav_scenario::ScenarioSpec) {
    if let RotorsSpec::Airframe(airframe) = &mut spec.vehicle.rotors {
        airframe.rotor.time_constant_up = 0.0;
        airframe.rotor.time_constant_down = 0.0;
        airframe.rotor.speed_min = 0.0;
        airframe.rotor.speed_max = (20.0f64 / airframe.rotor.thrust_coefficient).sqrt();
    }
}

/// Starts `spec` hovering at its first waypoint, held there, so the attitude loop only rejects
/// the disturbance.
fn hovering(spec: &mut tmav_scenario::ScenarioSpec) {
    let waypoint = spec.reference.waypoints[0].clone();
    spec.reference.waypoints = vec![waypoint.clone()];
    spec.vehicle.initial_position = waypoint.position;
}

fn largest_gap(a: &RunOutput, b: &RunOutput) -> f64 {
    a.samples
        .iter()
        .zip(&b.samples)
        .map(|(a, b)| (a.position - b.position).length())
        .fold(0.0, f64::max)
}

/// The paper's model is the limit case: lag-free rotors that never reach a limit give the
/// thrust and torque the attitude loop asks for (the allocation is then the pseudo-inverse,
/// exact to rounding), so the flight is the inner-loop one. Hovering under the disturbance,
/// free and tethered, no rotor nears a limit and the trajectories agree within 1e-6 m over
/// 70 s (they drift apart by rounding only; a 20-ms motor lag moves them by millimetres).
#[test]
fn ideal_rotors_reproduce_the_thrust_and_torque_model() {
    for (octocopter, reference) in [
        ("paper-free-octocopter", "paper-free-inner-loop"),
        ("paper-tethered-octocopter", "paper-tethered-inner-loop"),
    ] {
        let (mut spec, mut inner) = (fixture_spec(octocopter), fixture_spec(reference));
        ideal_rotors(&mut spec);
        hovering(&mut spec);
        hovering(&mut inner);
        let ours = run(&validated(spec)).expect("flies");
        let theirs = run(&validated(inner)).expect("flies");
        assert_eq!(ours.summary.rotor_saturation_time, Some(0.0), "{octocopter}");
        let gap = largest_gap(&ours, &theirs);
        assert!(gap < 1e-6, "{octocopter} vs {reference}: {gap} m");
    }
}

/// The paper's own flights ask the attitude loop for torques no octocopter can give at low
/// thrust (rotors cannot pull): even ideal rotors saturate for a fraction of a second after
/// the waypoint switches, where the thrust-and-torque model gives any torque. The flights
/// still agree: E_RMS over the run within 0.1 % (measured 0.03 %).
#[test]
fn ideal_rotors_fly_the_paper_flights_within_a_tenth_of_a_percent() {
    let mut spec = fixture_spec("paper-free-octocopter");
    ideal_rotors(&mut spec);
    let ours = run(&validated(spec)).expect("flies").summary;
    let theirs = run(&validated(fixture_spec("paper-free-inner-loop"))).expect("flies").summary;
    let relative = (ours.rms_error - theirs.rms_error).abs() / theirs.rms_error;
    assert!(relative < 1e-3, "{} vs {} m", ours.rms_error, theirs.rms_error);
    let saturated = ours.rotor_saturation_time.expect("rotors");
    assert!(saturated > 0.0 && saturated < 1.0, "{saturated} s");
}

fn refused(spec: tmav_scenario::ScenarioSpec, path: &str, words: &str) {
    let errors = Scenario::from_spec(spec).map(|_| ()).expect_err("refused");
    assert!(
        errors.iter().any(|e| e.path == path && e.rule.contains(words)),
        "no {path} with {words:?}: {errors:?}"
    );
}

fn with_airframe(change: impl FnOnce(&mut AirframeSpec)) -> tmav_scenario::ScenarioSpec {
    let mut spec = fixture_spec("paper-free-octocopter");
    if let RotorsSpec::Airframe(airframe) = &mut spec.vehicle.rotors {
        change(airframe);
    }
    spec
}

fn failure(time: f64, rotor: usize) -> FailureSpec {
    FailureSpec {
        time,
        rotor,
        fault: FaultSpec::Stuck,
        detection: DetectionSpec::After(DelaySpec { delay: 0.1 }),
    }
}

#[test]
fn bad_airframes_and_failures_are_refused_with_the_field_path() {
    refused(
        with_airframe(|a| a.rotor.thrust_coefficient = 0.0),
        "vehicle.rotors.rotor.thrust_coefficient",
        "positive",
    );
    refused(
        with_airframe(|a| a.rotor.torque_coefficient = -1e-7),
        "vehicle.rotors.rotor.torque_coefficient",
        "positive",
    );
    refused(
        with_airframe(|a| a.rotor.speed_min = 2000.0),
        "vehicle.rotors.rotor.speed_min",
        "below speed_max",
    );
    refused(
        with_airframe(|a| a.rotor.time_constant_up = -0.02),
        "vehicle.rotors.rotor.time_constant_up",
        "not negative",
    );
    refused(
        with_airframe(|a| a.failures = vec![failure(20.0, 9)]),
        "vehicle.rotors.failures[0].rotor",
        "1..=8",
    );
    refused(
        with_airframe(|a| a.failures = vec![failure(0.0, 0)]),
        "vehicle.rotors.failures[0].rotor",
        "1..=8",
    );
    refused(
        with_airframe(|a| a.failures = vec![failure(71.0, 1)]),
        "vehicle.rotors.failures[0].time",
        "within the run",
    );
    refused(
        with_airframe(|a| a.failures = vec![failure(f64::NAN, 1)]),
        "vehicle.rotors.failures[0].time",
        "within the run",
    );
    refused(
        with_airframe(|a| {
            a.failures = vec![FailureSpec {
                fault: FaultSpec::Effectiveness(tmav_scenario::spec::EffectivenessSpec {
                    factor: 1.5,
                }),
                ..failure(20.0, 1)
            }]
        }),
        "vehicle.rotors.failures[0].fault.factor",
        "",
    );
    let mut ideal = fixture_spec("paper-free-octocopter");
    ideal.attitude_control = AttitudeControlSpec::Ideal;
    refused(ideal, "attitude_control", "rotational dynamics");
    let mut strong = fixture_spec("paper-free-octocopter");
    strong.vehicle.thrust_max = 41.0;
    refused(strong, "vehicle.thrust_max", "within what the rotors give");
}

/// A layout's bad numbers are refused at their own field, with the rule: a negative arm at
/// `layout.arm_length` (it was named `layout` alone), and lengths and rotor strengths so large
/// that the rank test overflowed (an arm of 1e308 m, or a thrust coefficient of 1e300, were
/// A motor time constant and a detection delay of 1e300 ran: the time constant is refused
/// with tmav-multirotor's bound, the delay as later than the run (70 s), both at their field
/// and printed as 1e300.
#[test]
fn huge_motor_lags_and_detection_delays_are_refused_at_their_field() {
    refused(
        with_airframe(|a| a.rotor.time_constant_down = 1e300),
        "vehicle.rotors.rotor.time_constant_down",
        "must be at most 1e3 s (tmav_multirotor::MAX_MOTOR_TIME_CONSTANT), got 1e300 s",
    );
    let late = FailureSpec {
        detection: DetectionSpec::After(DelaySpec { delay: 1e300 }),
        ..failure(20.0, 1)
    };
    refused(
        with_airframe(|a| a.failures = vec![late.clone()]),
        "vehicle.rotors.failures[0].detection.delay",
        "must lie within the run, [0, 70] s (a later detection is none: use detection never), got 1e300 s",
    );
}

/// refused before as rotors that "cannot control the vehicle", with `det = NaN` or 0).
#[test]
fn huge_or_negative_rotor_numbers_are_refused_at_their_field() {
    let octo_x = |arm_length| LayoutSpec::OctoX(tmav_scenario::spec::ArmSpec { arm_length });
    refused(
        with_airframe(|a| a.layout = octo_x(-0.3)),
        "vehicle.rotors.layout.arm_length",
        "positive",
    );
    refused(
        with_airframe(|a| a.layout = octo_x(1e308)),
        "vehicle.rotors.layout.arm_length",
        "at most 1e6 m (the divergence check's bound), got 1e308",
    );
    refused(
        with_airframe(|a| a.rotor.thrust_coefficient = 1e300),
        "vehicle.rotors.rotor.speed_max",
        "at most 1e6",
    );
    refused(
        with_airframe(|a| a.rotor.speed_max = 1e300),
        "vehicle.rotors.rotor.speed_max",
        "thrust_coefficient and torque_coefficient times speed_max^2",
    );
    let far = RotorPlacementSpec {
        position: [1e300, 0.0, 0.0],
        thrust_axis: [0.0, 0.0, 1.0],
        spin: SpinSpec::Clockwise,
    };
    refused(
        with_airframe(|a| a.layout = LayoutSpec::List(RotorListSpec { rotors: vec![far; 4] })),
        "vehicle.rotors.layout.rotors[0].position[0]",
        "within +-1e6 m",
    );
}

/// Rotors that cannot make a torque about some axis are refused with the reason: all on one
/// line, or all spinning the same way.
#[test]
fn rotor_sets_without_a_torque_are_refused_with_the_reason() {
    let place = |x: f64, y: f64, spin| RotorPlacementSpec {
        position: [x, y, 0.0],
        thrust_axis: [0.0, 0.0, 1.0],
        spin,
    };
    let on_a_line = [-0.3, -0.1, 0.1, 0.3].map(|x| {
        place(x, 0.0, if x < 0.0 { SpinSpec::Clockwise } else { SpinSpec::CounterClockwise })
    });
    refused(
        with_airframe(|a| {
            a.layout = LayoutSpec::List(RotorListSpec { rotors: on_a_line.to_vec() })
        }),
        "vehicle.rotors.layout",
        "one line",
    );
    let same_way = [(0.3, 0.0), (0.0, 0.3), (-0.3, 0.0), (0.0, -0.3)]
        .map(|(x, y)| place(x, y, SpinSpec::CounterClockwise));
    refused(
        with_airframe(|a| a.layout = LayoutSpec::List(RotorListSpec { rotors: same_way.to_vec() })),
        "vehicle.rotors.layout",
        "spin the same way",
    );
}
