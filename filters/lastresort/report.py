"""Reports: JSON-ready summaries of a run, written atomically."""
from __future__ import annotations

import json

import numpy as np

from .io import atomic_output

__all__ = ["quality_summary", "write_json", "to_jsonable"]


def quality_summary(stats: dict) -> dict:
    """The report's quality block from ``quality_stats``: measure, min, mean, below_threshold,
    plus slivers and the dihedral angle range."""
    keys = ("measure", "min", "mean", "below_threshold", "threshold", "slivers",
            "min_dihedral_deg", "max_dihedral_deg", "count")
    return {k: to_jsonable(stats[k]) for k in keys if k in stats}


def to_jsonable(value):
    if isinstance(value, dict):
        return {str(k): to_jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [to_jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return value


def write_json(path, report: dict) -> None:
    with atomic_output(path) as tmp:
        tmp.write_text(json.dumps(to_jsonable(report), indent=2, sort_keys=False) + "\n")
