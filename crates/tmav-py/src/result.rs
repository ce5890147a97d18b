//! A run's records as Python sees them: one float64 NumPy array per `trajectory.csv` column
//! (the same names and the same numbers: CSV writes each in its shortest round-trip form), the
//! `summary.json` dict, and a lumped tether's nodes in `tether.csv`'s columns. The columns are
//! the rows of one `(columns, samples)` array (one allocation, filled a tile of samples at a
//! time), and are
//! gathered without the GIL ([`RunParts::of`]); [`RunParts::into_python`] hands them to the
//! pure-Python `tmav.RunResult`.

use numpy::IntoPyArray;
use numpy::ndarray::Array2;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyDict;
use tmav_scenario::{RunOutput, TETHER_COLUMNS, TRAJECTORY_COLUMNS, summary_to_json};

/// A run's records, column by column.
pub(crate) struct RunParts {
    /// `trajectory.csv`'s column names, in its order, the extra columns after.
    names: Vec<String>,
    /// Samples.
    rows: usize,
    /// The columns one after the other, `block[column * rows + row]`: one allocation, handed
    /// to NumPy as a `(columns, rows)` array whose rows are the columns' arrays.
    block: Vec<f64>,
    /// `summary.json`'s text.
    summary: String,
    /// `tether.csv`'s columns (`node` as integers), for a lumped tether.
    tether: Option<TetherColumns>,
}

struct TetherColumns {
    node: Vec<i64>,
    values: Vec<(&'static str, Vec<f64>)>,
}

impl RunParts {
    /// The columns of `output`.
    pub(crate) fn of(output: &RunOutput) -> Self {
        let rows = output.samples.len();
        let extra = output.extra_columns.names();
        let mut names: Vec<String> = TRAJECTORY_COLUMNS.iter().map(|n| (*n).to_owned()).collect();
        names.extend_from_slice(extra);
        let mut block = vec![0.0; names.len() * rows];
        fill_trajectory_columns(&mut block[..TRAJECTORY_COLUMNS.len() * rows], &output.samples);
        for (k, name) in extra.iter().enumerate() {
            let start = (TRAJECTORY_COLUMNS.len() + k) * rows;
            let values = output.extra_columns.column(name).into_iter().flatten();
            for (slot, value) in block[start..start + rows].iter_mut().zip(values) {
                *slot = value;
            }
        }
        Self {
            names,
            rows,
            block,
            summary: summary_to_json(&output.summary),
            tether: (!output.tether.is_empty()).then(|| tether_columns(output)),
        }
    }

    /// `tmav.RunResult(columns, summary, tether)`.
    pub(crate) fn into_python(self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let shape = (self.names.len(), self.rows);
        let block = Array2::from_shape_vec(shape, self.block)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?
            .into_pyarray(py);
        let columns = PyDict::new(py);
        for (index, name) in self.names.into_iter().enumerate() {
            columns.set_item(name, block.get_item(index)?)?;
        }
        // Looked up once per process: an import through the interpreter costs more than the
        // rest of the hand-over.
        static JSON_LOADS: PyOnceLock<Py<PyAny>> = PyOnceLock::new();
        static RUN_RESULT: PyOnceLock<Py<PyAny>> = PyOnceLock::new();
        let summary = JSON_LOADS.import(py, "json", "loads")?.call1((self.summary,))?;
        let tether = match self.tether {
            None => py.None().into_bound(py),
            Some(tether) => {
                let dict = PyDict::new(py);
                let mut values = tether.values.into_iter();
                if let Some((name, t)) = values.next() {
                    dict.set_item(name, t.into_pyarray(py))?;
                }
                dict.set_item(TETHER_COLUMNS[1], tether.node.into_pyarray(py))?;
                for (name, column) in values {
                    dict.set_item(name, column.into_pyarray(py))?;
                }
                dict.into_any()
            }
        };
        let class = RUN_RESULT.import(py, "tmav._result", "RunResult")?;
        Ok(class.call1((columns, summary, tether))?.unbind())
    }
}

/// The samples' [`TRAJECTORY_COLUMNS`] transposed into `block` (the columns one after the
/// other, `samples.len()` values each) a tile at a time: each tile's rows are built once, then
/// each column's run of the tile is written in order. Written value by value at
/// `column * rows + row`, the bounds checks cost as much as the values (1.8 M instructions a
/// 7,001-sample run against 1.0 M). One vector per column, never zeroed, was tried: it saves
/// the zeroing but its 32 NumPy owners made `tmav.run` slower.
fn fill_trajectory_columns(block: &mut [f64], samples: &[tmav_scenario::Sample]) {
    const TILE: usize = 64;
    let rows = samples.len();
    if rows == 0 {
        return;
    }
    let mut tile = [[0.0; TRAJECTORY_COLUMNS.len()]; TILE];
    for (index, chunk) in samples.chunks(TILE).enumerate() {
        let start = index * TILE;
        for (row, sample) in tile.iter_mut().zip(chunk) {
            *row = sample.row();
        }
        for (column, destination) in block.chunks_exact_mut(rows).enumerate() {
            let run = &mut destination[start..start + chunk.len()];
            for (slot, row) in run.iter_mut().zip(&tile) {
                *slot = row[column];
            }
        }
    }
}

/// `tether.csv`'s rows as columns: one row per node per sample, nodes from the winch.
fn tether_columns(output: &RunOutput) -> TetherColumns {
    let rows: usize = output.tether.iter().map(|s| s.positions.len()).sum();
    let mut node = Vec::with_capacity(rows);
    let names = [
        TETHER_COLUMNS[0],
        TETHER_COLUMNS[2],
        TETHER_COLUMNS[3],
        TETHER_COLUMNS[4],
        TETHER_COLUMNS[5],
    ];
    let mut values: Vec<(&'static str, Vec<f64>)> =
        names.iter().map(|name| (*name, Vec::with_capacity(rows))).collect();
    for sample in &output.tether {
        for (index, p) in sample.positions.iter().enumerate() {
            let tension = sample.segment_tensions.get(index).copied().unwrap_or(0.0);
            node.push(index as i64);
            for ((_, column), value) in values.iter_mut().zip([sample.time, p.x, p.y, p.z, tension])
            {
                column.push(value);
            }
        }
    }
    TetherColumns { node, values }
}
