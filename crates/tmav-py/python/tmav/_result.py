"""The records of a run: ``RunResult``."""

import numbers
from typing import Any, Dict, Optional

import numpy as np


class RunResult:
    """What a run recorded.

    Attributes:
        columns: one float64 NumPy array per column of ``trajectory.csv`` (same names, same
            order, the extra columns of a run with a controller after them), one row per
            sample (every ``output.sample_interval`` and at the end).
        summary: the ``summary.json`` dict (``rms_error``, ``max_tension``, ...).
        tether: for a lumped-mass tether, ``tether.csv``'s columns (``t``, ``node``, ``x``,
            ``y``, ``z``, ``segment_tension``; one row per node per sample, nodes from the
            winch), else ``None``.
    """

    def __init__(
        self,
        columns: Dict[str, np.ndarray],
        summary: Dict[str, Any],
        tether: Optional[Dict[str, np.ndarray]],
    ) -> None:
        self.columns = columns
        self.summary = summary
        self.tether = tether

    def __getitem__(self, name: str) -> np.ndarray:
        """The column ``name`` (``result["x"]``)."""
        return self.columns[name]

    def __len__(self) -> int:
        """The number of samples."""
        return len(self.columns["t"])

    def tether_nodes(self, sample: int) -> np.ndarray:
        """The lumped tether's node positions at sample ``sample`` (a whole number; negative
        counts from the end, as in a list), shape ``(nodes, 3)``."""
        if self.tether is None:
            raise ValueError("this run has no lumped-mass tether")
        times = np.unique(self.tether["t"])
        # A bool would index NumPy's array as a mask, a float not at all.
        if isinstance(sample, bool) or not isinstance(sample, numbers.Integral):
            raise TypeError(f"sample must be a whole number, got {type(sample).__name__}")
        if not -len(times) <= sample < len(times):
            raise IndexError(f"sample must lie in [-{len(times)}, {len(times)}), got {sample}")
        rows = self.tether["t"] == times[sample]
        return np.column_stack([self.tether[k][rows] for k in ("x", "y", "z")])

    def to_pandas(self):
        """The columns as a ``pandas.DataFrame`` (needs pandas: ``pip install pandas``)."""
        try:
            import pandas
        except ImportError as error:  # pragma: no cover - depends on the environment
            raise ImportError("RunResult.to_pandas() needs pandas: pip install pandas") from error
        return pandas.DataFrame(self.columns)

    def __repr__(self) -> str:
        return (
            f"RunResult({self.summary.get('name')!r}, {len(self)} samples, "
            f"rms_error={self.summary.get('rms_error')})"
        )
