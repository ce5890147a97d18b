//! The model functions people script with: the viscoelastic tether's coefficients and
//! tension for a material and a length (eq. 12), `G(s)` (eq. 11) with its poles, zeros and
//! frequency response, the closed tension loop under eq. 25, and gain design from overshoot
//! and peak time. Each wraps the Rust function the simulation uses.

use numpy::{AllowTypeChange, IntoPyArray, PyArray1, PyArrayLike1, PyArrayLikeDyn, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyInt};
use tmav_plot::TensionLoopResponse;
use tmav_tether::{Complex64, TetherMaterial, ViscoelasticCoefficients};

use crate::arguments::whole_number;
use tmav_sim::Readable;

fn value_error(message: impl std::fmt::Display) -> PyErr {
    pyo3::exceptions::PyValueError::new_err(message.to_string())
}

/// A tether's cross-section and viscoelastic moduli (the paper's Table 1): `diameter` (m),
/// `parallel_modulus` E1 (Pa, the spring beside the damper), `series_modulus` E2 (Pa) and
/// `viscosity` eta (Pa s). `TetherMaterial.paper()` is Table 1.
#[pyclass(name = "TetherMaterial", module = "tmav", frozen)]
#[derive(Clone, Copy)]
pub(crate) struct PyTetherMaterial {
    pub(crate) material: TetherMaterial,
}

#[pymethods]
impl PyTetherMaterial {
    #[new]
    fn new(
        diameter: f64,
        parallel_modulus: f64,
        series_modulus: f64,
        viscosity: f64,
    ) -> PyResult<Self> {
        TetherMaterial::new(diameter, parallel_modulus, series_modulus, viscosity)
            .map(|material| Self { material })
            .map_err(value_error)
    }

    /// The paper's Table 1: 10 mm, E1 = 0.194 GPa, E2 = 0.543 GPa, eta = 0.096 GPa s.
    #[staticmethod]
    fn paper() -> PyResult<Self> {
        Self::new(10e-3, 0.194e9, 0.543e9, 0.096e9)
    }

    /// The coefficients `ka, kb, da` of an unstretched length `length` (m), eq. 12.
    fn coefficients(&self, length: f64) -> PyResult<PyTetherCoefficients> {
        if !(length.is_finite() && length > 0.0) {
            return Err(value_error(format!(
                "length must be positive and finite, got {}",
                Readable(length)
            )));
        }
        Ok(PyTetherCoefficients { coefficients: self.material.coefficients(length) })
    }

    /// Diameter, m.
    #[getter]
    fn diameter(&self) -> f64 {
        self.material.diameter()
    }

    /// E1, Pa.
    #[getter]
    fn parallel_modulus(&self) -> f64 {
        self.material.parallel_modulus()
    }

    /// E2, Pa.
    #[getter]
    fn series_modulus(&self) -> f64 {
        self.material.series_modulus()
    }

    /// eta, Pa s.
    #[getter]
    fn viscosity(&self) -> f64 {
        self.material.viscosity()
    }

    fn __repr__(&self) -> String {
        let m = &self.material;
        format!(
            "TetherMaterial(diameter={}, parallel_modulus={}, series_modulus={}, viscosity={})",
            Readable(m.diameter()),
            Readable(m.parallel_modulus()),
            Readable(m.series_modulus()),
            Readable(m.viscosity())
        )
    }
}

/// One viscoelastic element: spring `kb` (N/m) in series with spring `ka` (N/m) beside damper
/// `da` (N s/m). Its tension, `G(s) = T(s)/U(s)` from tether velocity to tension, its poles
/// and zeros and its frequency response.
#[pyclass(name = "TetherCoefficients", module = "tmav", frozen)]
#[derive(Clone, Copy)]
pub(crate) struct PyTetherCoefficients {
    coefficients: ViscoelasticCoefficients,
}

/// Refuses `values` (the argument `name`) with a `TypeError` if NumPy reads it as complex
/// numbers, whose imaginary parts the conversion to floats would silently drop (with only
/// NumPy's `ComplexWarning`). A Python float or int passes at once.
fn refuse_complex(py: Python<'_>, values: &Bound<'_, PyAny>, name: &str) -> PyResult<()> {
    if values.is_exact_instance_of::<PyFloat>() || values.is_exact_instance_of::<PyInt>() {
        return Ok(());
    }
    let dtype = py.import("numpy")?.call_method1("asarray", (values,))?.getattr("dtype")?;
    if dtype.getattr("kind")?.extract::<String>()? == "c" {
        return Err(pyo3::exceptions::PyTypeError::new_err(format!(
            "{name} must be real numbers, got dtype {dtype}"
        )));
    }
    Ok(())
}

/// `f` of each element of `values`, a float or anything NumPy reads as an array of real
/// numbers (a list, an integer array, any shape; the result has its shape).
fn elementwise<'py>(
    py: Python<'py>,
    values: &Bound<'py, PyAny>,
    f: impl Fn(f64) -> f64,
) -> PyResult<Bound<'py, PyAny>> {
    if let Ok(x) = values.extract::<f64>() {
        return Ok(f(x).into_pyobject(py)?.into_any());
    }
    let array: PyArrayLikeDyn<'py, f64, AllowTypeChange> = values.extract()?;
    Ok(array.as_array().mapv(f).into_pyarray(py).into_any())
}

/// `G(s)` where it is a finite number: refused at its poles (it is infinite there) and for
/// an `s` that is not finite; for an `|s|` so large that the direct formula overflows (near
/// 1e154), the same `G` as `(kb / s) (1 - (kb / da) / (s + (ka + kb) / da))`, divided
/// without overflow. `name` is the argument's, for the message.
fn transfer_at(c: &ViscoelasticCoefficients, s: Complex64, name: &str) -> PyResult<Complex64> {
    if !(s.re.is_finite() && s.im.is_finite()) {
        return Err(value_error(format!("{name} must be finite, got {s}")));
    }
    let (_, poles) = c.zeros_and_poles();
    if poles.iter().any(|&p| s == Complex64::new(p, 0.0)) {
        return Err(value_error(format!(
            "{name} = {s} is a pole of G(s) (poles 0 and -(ka + kb)/da = {}): G is infinite there",
            poles[1]
        )));
    }
    let direct = c.transfer_function(s);
    if direct.is_finite() {
        return Ok(direct);
    }
    let kb = Complex64::new(c.kb, 0.0);
    let relaxed = Complex64::new(c.kb / c.da, 0.0).fdiv(s + (c.ka + c.kb) / c.da);
    let g = kb.fdiv(s) * (1.0 - relaxed);
    if g.is_finite() {
        Ok(g)
    } else {
        Err(value_error(format!(
            "{name} = {s} is so close to a pole of G(s) that G overflows a double"
        )))
    }
}

#[pymethods]
impl PyTetherCoefficients {
    #[new]
    fn new(ka: f64, kb: f64, da: f64) -> PyResult<Self> {
        for (name, value) in [("ka", ka), ("kb", kb), ("da", da)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(value_error(format!(
                    "{name} must be positive and finite, got {}",
                    Readable(value)
                )));
            }
        }
        Ok(Self { coefficients: ViscoelasticCoefficients { ka, kb, da } })
    }

    /// Spring beside the damper, N/m.
    #[getter]
    fn ka(&self) -> f64 {
        self.coefficients.ka
    }

    /// Series spring, N/m.
    #[getter]
    fn kb(&self) -> f64 {
        self.coefficients.kb
    }

    /// Damper, N s/m.
    #[getter]
    fn da(&self) -> f64 {
        self.coefficients.da
    }

    /// The tension for elongation `elongation` (m; a float or an array) with the inner
    /// element at `inner` (m): `kb (elongation - inner)`, 0 when slack.
    #[pyo3(signature = (elongation, inner = 0.0))]
    fn tension<'py>(
        &self,
        py: Python<'py>,
        elongation: &Bound<'py, PyAny>,
        inner: f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        if !inner.is_finite() {
            return Err(value_error(format!("inner must be finite, got {}", Readable(inner))));
        }
        let c = self.coefficients;
        refuse_complex(py, elongation, "elongation")?;
        // NaN in, NaN out (as NumPy's functions do), not the zero of a slack tether.
        elementwise(
            py,
            elongation,
            |delta| {
                if delta.is_nan() { delta } else { c.tension(delta, inner) }
            },
        )
    }

    /// The stiffness at rest, `ka kb / (ka + kb)`, N/m.
    #[getter]
    fn static_stiffness(&self) -> f64 {
        self.coefficients.static_stiffness()
    }

    /// The stiffness of a sudden stretch, `kb`, N/m.
    #[getter]
    fn instantaneous_stiffness(&self) -> f64 {
        self.coefficients.instantaneous_stiffness()
    }

    /// The inner element's time constant while taut, `da / (ka + kb)`, s.
    #[getter]
    fn relaxation_time(&self) -> f64 {
        self.coefficients.relaxation_time()
    }

    /// `G(s)` at complex `s` (N per m/s); refused at a pole of `G` and for a non-finite `s`.
    fn transfer_function(&self, s: Complex64) -> PyResult<Complex64> {
        transfer_at(&self.coefficients, s, "s")
    }

    /// `G(j w)` at each angular frequency of `angular_frequency` (rad/s; an array or a
    /// list), a complex array; refused at `w = 0` (the pole of `G` at the origin) and for a
    /// non-finite `w`, naming its index.
    fn frequency_response<'py>(
        &self,
        py: Python<'py>,
        angular_frequency: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<Complex64>>> {
        let c = self.coefficients;
        refuse_complex(py, angular_frequency, "angular_frequency")?;
        let angular_frequency: PyArrayLike1<'py, f64, AllowTypeChange> =
            angular_frequency.extract()?;
        let out = angular_frequency
            .as_array()
            .iter()
            .enumerate()
            .map(|(i, &w)| {
                transfer_at(
                    &c,
                    Complex64::new(0.0, w),
                    &format!("angular_frequency[{i}] (s = j w)"),
                )
            })
            .collect::<PyResult<Vec<Complex64>>>()?;
        Ok(out.into_pyarray(py))
    }

    /// Zeros of `G`, rad/s: `[-ka/da]`.
    fn zeros(&self) -> Vec<f64> {
        self.coefficients.zeros_and_poles().0
    }

    /// Poles of `G`, rad/s: `[0, -(ka + kb)/da]`.
    fn poles(&self) -> Vec<f64> {
        self.coefficients.zeros_and_poles().1
    }

    /// The state-space realisation `(A, B, C, D)` (states `[x1, delta]`, input the tether
    /// velocity, output the tension), as NumPy arrays.
    fn state_space<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, pyo3::types::PyTuple>> {
        let ss = self.coefficients.state_space();
        let a = PyArray1::from_vec(py, vec![ss.a[0][0], ss.a[0][1], ss.a[1][0], ss.a[1][1]])
            .reshape([2, 2])?;
        let b = PyArray1::from_vec(py, ss.b.to_vec()).reshape([2, 1])?;
        let c = PyArray1::from_vec(py, ss.c.to_vec()).reshape([1, 2])?;
        pyo3::types::PyTuple::new(
            py,
            [a.into_any(), b.into_any(), c.into_any(), ss.d.into_pyobject(py)?.into_any()],
        )
    }

    /// The tension loop under eq. 25 (`U = kp (T* - T)`, the vehicle held still) with gain
    /// `gain` (m/(s N)): `H = kp G / (1 + kp G)`, its poles and zeros and both responses over
    /// a log-spaced grid of `points_per_decade` points a decade (1 to 10,000).
    #[pyo3(signature = (gain, points_per_decade = None), text_signature = "($self, gain, points_per_decade=20)")]
    fn tension_loop(
        &self,
        gain: f64,
        points_per_decade: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyTensionLoop> {
        // More than 10,000 a decade is no finer a plot, and 10**12 would exhaust memory.
        let rule = "a whole number from 1 to 10,000";
        let points_per_decade = points_per_decade
            .map_or(Ok(20), |n| whole_number(n, "points_per_decade", 1..=10_000, rule))?;
        if !(gain.is_finite() && gain > 0.0) {
            return Err(value_error(format!(
                "gain must be positive and finite, got {}",
                Readable(gain)
            )));
        }
        Ok(PyTensionLoop {
            response: TensionLoopResponse::new(self.coefficients, gain, points_per_decade),
        })
    }

    fn __repr__(&self) -> String {
        let c = &self.coefficients;
        format!(
            "TetherCoefficients(ka={}, kb={}, da={})",
            Readable(c.ka),
            Readable(c.kb),
            Readable(c.da)
        )
    }
}

/// The closed tension loop `H(s) = kp G(s) / (1 + kp G(s))` and its response.
#[pyclass(name = "TensionLoop", module = "tmav", frozen)]
pub(crate) struct PyTensionLoop {
    response: TensionLoopResponse,
}

#[pymethods]
impl PyTensionLoop {
    /// `kp`, m/(s N).
    #[getter]
    fn gain(&self) -> f64 {
        self.response.gain
    }

    /// Poles of `H`, rad/s, slower first (always real and negative).
    fn poles(&self) -> Vec<f64> {
        self.response.closed_loop_poles().to_vec()
    }

    /// Zeros of `H` (those of `G`), rad/s.
    fn zeros(&self) -> Vec<f64> {
        self.response.closed_loop_zeros()
    }

    /// `H` at complex `s`: 1 at a pole of `G` (the limit of `kp G / (1 + kp G)`); refused for
    /// a non-finite `s` and where `H` is infinite (its poles).
    fn transfer_function(&self, s: Complex64) -> PyResult<Complex64> {
        if !(s.re.is_finite() && s.im.is_finite()) {
            return Err(value_error(format!("s must be finite, got {s}")));
        }
        let (_, poles) = self.response.coefficients.zeros_and_poles();
        if poles.iter().any(|&p| s == Complex64::new(p, 0.0)) {
            return Ok(Complex64::new(1.0, 0.0));
        }
        let h = self.response.closed_loop(s);
        if h.is_finite() {
            return Ok(h);
        }
        // A huge |s| overflows G's direct formula: H from G evaluated without overflow.
        let loop_gain = transfer_at(&self.response.coefficients, s, "s")? * self.response.gain;
        let h = loop_gain.fdiv(loop_gain + 1.0);
        if h.is_finite() {
            Ok(h)
        } else {
            Err(value_error(format!(
                "s = {s} is a pole of H(s) ({:?}) or so close to one that H overflows",
                self.response.closed_loop_poles()
            )))
        }
    }

    /// The grid's angular frequencies, rad/s.
    #[getter]
    fn angular_frequency<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.response
            .points
            .iter()
            .map(|p| p.angular_frequency)
            .collect::<Vec<_>>()
            .into_pyarray(py)
    }

    /// `G(j w)` on the grid.
    #[getter]
    fn open_loop<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<Complex64>> {
        self.response.points.iter().map(|p| p.open_loop).collect::<Vec<_>>().into_pyarray(py)
    }

    /// `H(j w)` on the grid.
    #[getter]
    fn closed_loop<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<Complex64>> {
        self.response.points.iter().map(|p| p.closed_loop).collect::<Vec<_>>().into_pyarray(py)
    }
}

/// Gains of a second-order response `y'' + kd y' + kp y = kp r` with the overshoot and peak
/// time asked for.
#[pyclass(name = "GainDesign", module = "tmav", frozen)]
pub(crate) struct PyGainDesign {
    /// Overshoot, a fraction of the step.
    #[pyo3(get)]
    overshoot: f64,
    /// Time of the first peak, s.
    #[pyo3(get)]
    peak_time: f64,
    /// zeta.
    #[pyo3(get)]
    damping_ratio: f64,
    /// wn, rad/s.
    #[pyo3(get)]
    natural_frequency: f64,
    /// `kp = wn^2`, 1/s^2 (the paper's k1 or k3).
    #[pyo3(get)]
    stiffness_gain: f64,
    /// `kd = 2 zeta wn`, 1/s (the paper's k2 or k4).
    #[pyo3(get)]
    damping_gain: f64,
}

#[pymethods]
impl PyGainDesign {
    fn __repr__(&self) -> String {
        format!(
            "GainDesign(overshoot={}, peak_time={}, damping_ratio={}, natural_frequency={}, stiffness_gain={}, damping_gain={})",
            Readable(self.overshoot),
            Readable(self.peak_time),
            Readable(self.damping_ratio),
            Readable(self.natural_frequency),
            Readable(self.stiffness_gain),
            Readable(self.damping_gain)
        )
    }
}

/// The gains `(kp, kd)` for overshoot `overshoot` (a fraction in (0, 1)) and peak time
/// `peak_time` (s): `design_gains(0.02, 2.0)` gives the paper's height gains 6.29 and 3.91.
#[pyfunction]
pub(crate) fn design_gains(overshoot: f64, peak_time: f64) -> PyResult<PyGainDesign> {
    let d = tmav_control::design_second_order(overshoot, peak_time).map_err(value_error)?;
    Ok(PyGainDesign {
        overshoot: d.overshoot,
        peak_time: d.peak_time,
        damping_ratio: d.damping_ratio,
        natural_frequency: d.natural_frequency,
        stiffness_gain: d.stiffness_gain,
        damping_gain: d.damping_gain,
    })
}
