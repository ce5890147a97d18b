//! The controller interface in Python: what a Python controller is given (`Observation`,
//! `TetherObservation`, `BaseObservation`, `RotorsObservation`, `Target`) and what it returns
//! (`ThrustNormal`, `ThrustAttitude`, `ThrustTorque`, `RotorThrusts`, `Winch`), mirrors of
//! `tmav_control`'s types.
//!
//! Vectors are tuples of floats, built when read (a controller pays only for what it reads);
//! quaternions are `(x, y, z, w)` (scalar last, as glam and SciPy's `Rotation.from_quat`), body
//! to inertial.

use glam::{DQuat, DVec3};
use pyo3::prelude::*;
use tmav_control::{
    BaseObservation, Command, FlightCommand, MAX_ROTORS, Observation, RotorsObservation, Setpoints,
    Target, TetherObservation,
};

use tmav_sim::Readable;

type Vector = (f64, f64, f64);

fn tuple(v: DVec3) -> Vector {
    (v.x, v.y, v.z)
}

fn vector(v: [f64; 3]) -> DVec3 {
    DVec3::from_array(v)
}

/// What a controller sees at the start of a step: time, the vehicle's state, the tether
/// (`None` in free flight).
#[pyclass(name = "Observation", module = "tmav", frozen)]
pub(crate) struct PyObservation {
    pub(crate) observation: Observation,
}

#[pymethods]
impl PyObservation {
    /// Time, s.
    #[getter]
    fn time(&self) -> f64 {
        self.observation.time
    }

    /// Position of the centre of mass, inertial (Z up), m.
    #[getter]
    fn position(&self) -> Vector {
        tuple(self.observation.vehicle.position)
    }

    /// Velocity, inertial, m/s.
    #[getter]
    fn velocity(&self) -> Vector {
        tuple(self.observation.vehicle.velocity)
    }

    /// Attitude, body to inertial, as `(x, y, z, w)`.
    #[getter]
    fn attitude(&self) -> (f64, f64, f64, f64) {
        let q = self.observation.vehicle.attitude;
        (q.x, q.y, q.z, q.w)
    }

    /// The body's z axis in inertial axes (the rotor normal when the thrust axis is body z).
    #[getter]
    fn z_axis(&self) -> Vector {
        tuple(self.observation.vehicle.attitude * DVec3::Z)
    }

    /// Angular rate in body axes, rad/s.
    #[getter]
    fn rate_body(&self) -> Vector {
        tuple(self.observation.vehicle.rate_body)
    }

    /// The tether and winch as the controllers may know them; `None` in free flight.
    #[getter]
    fn tether(&self) -> Option<PyTetherObservation> {
        self.observation.tether.map(|tether| PyTetherObservation { tether })
    }

    /// The base the winch stands on (a truck, a ship); `None` when it is fixed.
    #[getter]
    fn base(&self) -> Option<PyBaseObservation> {
        self.observation.base.map(|base| PyBaseObservation { base })
    }

    /// The rotors as the controllers may know them (speeds, known health); `None` for a
    /// vehicle modelled by its total thrust.
    #[getter]
    fn rotors(&self) -> Option<PyRotorsObservation> {
        self.observation.rotors.map(|rotors| PyRotorsObservation { rotors })
    }

    fn __repr__(&self) -> String {
        let o = &self.observation;
        let elided = |present: bool| if present { "..." } else { "None" };
        format!(
            "Observation(time={}, position={:?}, velocity={:?}, tether={}, base={})",
            Readable(o.time),
            self.position(),
            self.velocity(),
            elided(o.tether.is_some()),
            elided(o.base.is_some())
        )
    }
}

/// The moving base's motion, exact (from its model, not differentiated): inertial axes.
#[pyclass(name = "BaseObservation", module = "tmav", frozen)]
pub(crate) struct PyBaseObservation {
    base: BaseObservation,
}

#[pymethods]
impl PyBaseObservation {
    /// Position of the base's reference point, m.
    #[getter]
    fn position(&self) -> Vector {
        tuple(self.base.position)
    }

    /// Its velocity, m/s.
    #[getter]
    fn velocity(&self) -> Vector {
        tuple(self.base.velocity)
    }

    /// Its acceleration, m/s^2.
    #[getter]
    fn acceleration(&self) -> Vector {
        tuple(self.base.acceleration)
    }

    /// Base axes to inertial axes, `(x, y, z, w)` (a ship's roll, pitch and yaw).
    #[getter]
    fn attitude(&self) -> (f64, f64, f64, f64) {
        let q = self.base.attitude;
        (q.x, q.y, q.z, q.w)
    }

    /// Angular velocity, inertial axes, rad/s.
    #[getter]
    fn angular_velocity(&self) -> Vector {
        tuple(self.base.angular_velocity)
    }

    /// Heading of the base's track, rad from +X counter-clockwise.
    #[getter]
    fn heading(&self) -> f64 {
        self.base.heading
    }

    fn __repr__(&self) -> String {
        format!(
            "BaseObservation(position={:?}, velocity={:?}, heading={})",
            self.position(),
            self.velocity(),
            Readable(self.base.heading)
        )
    }
}

/// The rotors as the controllers may know them: their speeds (the ESCs' telemetry) and
/// their health as the fault detection reports it (a failure shows only after its detection
/// delay). One entry per rotor, in the airframe's order.
#[pyclass(name = "RotorsObservation", module = "tmav", frozen)]
pub(crate) struct PyRotorsObservation {
    rotors: RotorsObservation,
}

#[pymethods]
impl PyRotorsObservation {
    /// Number of rotors.
    #[getter]
    fn count(&self) -> usize {
        self.rotors.count
    }

    /// Rotor speeds, rad/s.
    #[getter]
    fn speeds(&self) -> Vec<f64> {
        self.rotors.speeds().to_vec()
    }

    /// Each rotor's known effectiveness in `[0, 1]` (1 healthy, 0 off).
    #[getter]
    fn effectiveness(&self) -> Vec<f64> {
        self.rotors.effectiveness().to_vec()
    }

    /// Whether each rotor is known to be stuck at its speed.
    #[getter]
    fn stuck(&self) -> Vec<bool> {
        self.rotors.stuck[..self.rotors.count].to_vec()
    }

    fn __repr__(&self) -> String {
        format!("RotorsObservation(speeds={:?})", self.rotors.speeds())
    }
}

/// The tether as the controllers may know it: the load cell's tension, the geometry, the
/// winch.
#[pyclass(name = "TetherObservation", module = "tmav", frozen)]
pub(crate) struct PyTetherObservation {
    tether: TetherObservation,
}

#[pymethods]
impl PyTetherObservation {
    /// The tension the load cell reads, N (with its delay and noise).
    #[getter]
    fn tension(&self) -> f64 {
        self.tether.tension
    }

    /// The winch (tether anchor), inertial, m.
    #[getter]
    fn anchor(&self) -> Vector {
        tuple(self.tether.anchor)
    }

    /// The attachment point on the vehicle, inertial, m.
    #[getter]
    fn attachment(&self) -> Vector {
        tuple(self.tether.attachment)
    }

    /// Unit vector from the attachment point towards the anchor.
    #[getter]
    fn toward_anchor(&self) -> Vector {
        tuple(self.tether.toward_anchor)
    }

    /// Unit vector of the tether's pull on the vehicle.
    #[getter]
    fn pull_direction(&self) -> Vector {
        tuple(self.tether.pull_direction)
    }

    /// Distance from the anchor to the attachment point, m.
    #[getter]
    fn distance(&self) -> f64 {
        self.tether.distance
    }

    /// Its rate, m/s (positive moving away).
    #[getter]
    fn distance_rate(&self) -> f64 {
        self.tether.distance_rate
    }

    /// The deployed length, m.
    #[getter]
    fn deployed_length(&self) -> f64 {
        self.tether.deployed_length
    }

    /// The winch's actual reel-in speed over the last step, m/s.
    #[getter]
    fn winch_speed(&self) -> f64 {
        self.tether.winch_speed
    }
}

/// Where the mission wants the vehicle at this step.
#[pyclass(name = "Target", module = "tmav", frozen)]
pub(crate) struct PyTarget {
    pub(crate) target: Target,
}

#[pymethods]
impl PyTarget {
    /// Desired position, inertial, m (the active waypoint; carried by the base when the
    /// reference is relative to it).
    #[getter]
    fn position(&self) -> Vector {
        tuple(self.target.position)
    }

    /// The desired position's velocity, inertial, m/s, when the mission feeds it forward (a
    /// reference moving with the base); zeros otherwise.
    #[getter]
    fn velocity(&self) -> Vector {
        tuple(self.target.velocity)
    }

    /// Its acceleration, inertial, m/s^2, when fed forward; zeros otherwise.
    #[getter]
    fn acceleration(&self) -> Vector {
        tuple(self.target.acceleration)
    }

    fn __repr__(&self) -> String {
        format!("Target(position={:?})", self.position())
    }
}

/// Total thrust (N) along a rotor normal (a unit vector, inertial), with zero heading; with
/// ideal attitude the vehicle turns to it at once, with an inner loop the loop steers to it.
/// `reel_in_speed` (m/s, negative reels out) when the controller drives the winch.
#[pyclass(name = "ThrustNormal", module = "tmav", frozen)]
pub(crate) struct ThrustNormal {
    #[pyo3(get)]
    thrust: f64,
    normal: [f64; 3],
    #[pyo3(get)]
    reel_in_speed: Option<f64>,
}

#[pymethods]
impl ThrustNormal {
    #[new]
    #[pyo3(signature = (thrust, normal, reel_in_speed = None))]
    fn new(thrust: f64, normal: [f64; 3], reel_in_speed: Option<f64>) -> Self {
        Self { thrust, normal, reel_in_speed }
    }

    /// The rotor normal.
    #[getter]
    fn normal(&self) -> Vector {
        tuple(vector(self.normal))
    }

    fn __repr__(&self) -> String {
        format!(
            "ThrustNormal(thrust={}, normal={:?}, reel_in_speed={:?})",
            Readable(self.thrust),
            self.normal,
            self.reel_in_speed
        )
    }
}

/// Total thrust (N) and the whole attitude `(x, y, z, w)` (body to inertial), for ideal
/// attitude or an inner loop; `reel_in_speed` as for `ThrustNormal`.
#[pyclass(name = "ThrustAttitude", module = "tmav", frozen)]
pub(crate) struct ThrustAttitude {
    #[pyo3(get)]
    thrust: f64,
    #[pyo3(get)]
    attitude: (f64, f64, f64, f64),
    #[pyo3(get)]
    reel_in_speed: Option<f64>,
}

#[pymethods]
impl ThrustAttitude {
    #[new]
    #[pyo3(signature = (thrust, attitude, reel_in_speed = None))]
    fn new(thrust: f64, attitude: [f64; 4], reel_in_speed: Option<f64>) -> Self {
        let [x, y, z, w] = attitude;
        Self { thrust, attitude: (x, y, z, w), reel_in_speed }
    }
}

/// Total thrust (N) and a body torque (N m, body axes), for a controller with its own
/// attitude loop (`attitude_control` external). `normal_setpoint`, the rotor normal the loop
/// aims for, is only recorded (`commanded_tilt_deg`).
#[pyclass(name = "ThrustTorque", module = "tmav", frozen)]
pub(crate) struct ThrustTorque {
    #[pyo3(get)]
    thrust: f64,
    torque: [f64; 3],
    #[pyo3(get)]
    reel_in_speed: Option<f64>,
    normal_setpoint: Option<[f64; 3]>,
}

#[pymethods]
impl ThrustTorque {
    #[new]
    #[pyo3(signature = (thrust, torque, reel_in_speed = None, normal_setpoint = None))]
    fn new(
        thrust: f64,
        torque: [f64; 3],
        reel_in_speed: Option<f64>,
        normal_setpoint: Option<[f64; 3]>,
    ) -> Self {
        Self { thrust, torque, reel_in_speed, normal_setpoint }
    }

    /// The body torque, N m.
    #[getter]
    fn torque(&self) -> Vector {
        tuple(vector(self.torque))
    }

    /// The rotor normal aimed for, if given.
    #[getter]
    fn normal_setpoint(&self) -> Option<Vector> {
        self.normal_setpoint.map(|n| tuple(vector(n)))
    }
}

/// One thrust per rotor (N, in the airframe's order), for a vehicle with rotors whose
/// scenario leaves the attitude to the program (`attitude_control` external): the plant turns
/// each into a motor speed command within the rotor's limits. `reel_in_speed` as for
/// `ThrustNormal`.
#[pyclass(name = "RotorThrusts", module = "tmav", frozen)]
pub(crate) struct RotorThrusts {
    thrusts: Vec<f64>,
    #[pyo3(get)]
    reel_in_speed: Option<f64>,
}

#[pymethods]
impl RotorThrusts {
    #[new]
    #[pyo3(signature = (thrusts, reel_in_speed = None))]
    fn new(thrusts: Vec<f64>, reel_in_speed: Option<f64>) -> PyResult<Self> {
        if thrusts.len() > MAX_ROTORS {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "thrusts: at most {MAX_ROTORS} rotors, got {}",
                thrusts.len()
            )));
        }
        Ok(Self { thrusts, reel_in_speed })
    }

    /// The rotor thrusts, N.
    #[getter]
    fn thrusts(&self) -> Vec<f64> {
        self.thrusts.clone()
    }

    fn __repr__(&self) -> String {
        format!("RotorThrusts(thrusts={:?}, reel_in_speed={:?})", self.thrusts, self.reel_in_speed)
    }
}

/// A winch command alone (the reel-in speed, m/s), for a controller that drives only the
/// winch (`tether.tension_control` external, the flight left to built-in laws).
#[pyclass(name = "Winch", module = "tmav", frozen)]
pub(crate) struct Winch {
    #[pyo3(get)]
    reel_in_speed: f64,
}

#[pymethods]
impl Winch {
    #[new]
    fn new(reel_in_speed: f64) -> Self {
        Self { reel_in_speed }
    }
}

/// The command a controller returned, or why it is not one.
pub(crate) fn command_of(returned: &Bound<'_, PyAny>) -> PyResult<Command> {
    let with_reel = |flight: FlightCommand, reel: Option<f64>, setpoints: Setpoints| Command {
        flight: Some(flight),
        reel_in_speed: reel,
        setpoints,
    };
    if let Ok(c) = returned.cast::<ThrustNormal>() {
        let c = c.get();
        let flight = FlightCommand::ThrustNormal { thrust: c.thrust, normal: vector(c.normal) };
        return Ok(with_reel(flight, c.reel_in_speed, Setpoints::default()));
    }
    if let Ok(c) = returned.cast::<ThrustTorque>() {
        let c = c.get();
        let flight =
            FlightCommand::ThrustTorque { thrust: c.thrust, torque_body: vector(c.torque) };
        let setpoints = Setpoints { normal: c.normal_setpoint.map(vector), ..Setpoints::default() };
        return Ok(with_reel(flight, c.reel_in_speed, setpoints));
    }
    if let Ok(c) = returned.cast::<ThrustAttitude>() {
        let c = c.get();
        let (x, y, z, w) = c.attitude;
        let flight = FlightCommand::ThrustAttitude {
            thrust: c.thrust,
            attitude: DQuat::from_xyzw(x, y, z, w),
        };
        return Ok(with_reel(flight, c.reel_in_speed, Setpoints::default()));
    }
    if let Ok(c) = returned.cast::<RotorThrusts>() {
        let c = c.get();
        let thrusts = tmav_control::RotorThrusts::new(&c.thrusts)
            .expect("at most MAX_ROTORS thrusts, checked when the command was made");
        let flight = FlightCommand::RotorThrusts(thrusts);
        return Ok(with_reel(flight, c.reel_in_speed, Setpoints::default()));
    }
    if let Ok(c) = returned.cast::<Winch>() {
        return Ok(Command::winch(c.get().reel_in_speed));
    }
    Err(pyo3::exceptions::PyTypeError::new_err(format!(
        "must return tmav.ThrustNormal, tmav.ThrustAttitude, tmav.ThrustTorque, tmav.RotorThrusts or tmav.Winch, got {}",
        returned.get_type().name().map_or_else(|_| "?".to_owned(), |n| n.to_string())
    )))
}
