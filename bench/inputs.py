"""Benchmark inputs: the bundled samples, pymeshlab's closed samples and folded surfaces of any size."""
from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]


def _make_samples():
    spec = importlib.util.spec_from_file_location("make_samples", REPO / "sample_meshes" / "make_samples.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def folded_surface(subdivisions: int):
    """The sample's folded "brain-like" sphere at 20·4^s triangles (s=4: 5k, 5: 20k, 6: 80k, 7: 320k)."""
    samples = _make_samples()
    points, faces = samples.icosphere(subdivisions)
    return samples.folded(points), faces.astype(np.int32)


def read(path):
    from lastresort.io import read_surface

    return read_surface(path)


def pymeshlab_sample(name: str):
    import pymeshlab

    return read(Path(pymeshlab.__file__).parent / "tests" / "sample_meshes" / name)


def standard_inputs(sizes=(4, 5)):
    """(name, points, triangles) for the recovery and quality benchmarks."""
    out = [(f"folded_{20 * 4 ** s}", *folded_surface(s)) for s in sizes]
    for name in ("nested_shells.ply", "twin_boxes.ply"):
        out.append((name.removesuffix(".ply"), *read(REPO / "sample_meshes" / name)))
    out.append(("bone", *pymeshlab_sample("bone.ply")))
    return out
