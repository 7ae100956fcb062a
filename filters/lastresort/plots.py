"""Before/after pictures with matplotlib: the surface with its missing faces, and quality histograms."""
from __future__ import annotations

import numpy as np

from .io import atomic_output

__all__ = ["plot_recovery"]


def plot_recovery(path, points, surface, missing_before, quality_before, quality_after,
                  missing_after=(), measure: str = "volume_ratio", title: str | None = None,
                  labels=("before", "after")) -> None:
    """Writes a PNG: the surface with the faces missing before recovery highlighted
    (red; any still missing after in black), and the quality histograms before and after.

    Parameters
    ----------
    path : str or Path
    points : (n, 3) float array
    surface : (f, 3) int array
    missing_before, missing_after : int arrays of indices into ``surface``
    quality_before, quality_after : float arrays, one value per tet
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    points, surface = np.asarray(points), np.asarray(surface)
    colours = np.tile([0.78, 0.82, 0.88, 1.0], (len(surface), 1))
    colours[np.asarray(missing_before, dtype=int)] = [0.85, 0.1, 0.1, 1.0]
    colours[np.asarray(missing_after, dtype=int)] = [0.0, 0.0, 0.0, 1.0]
    # Shade by the facing of each triangle to a light so the folds read as 3D.
    normals = np.cross(points[surface[:, 1]] - points[surface[:, 0]],
                       points[surface[:, 2]] - points[surface[:, 0]])
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-300)
    light = np.array([0.4, -0.5, 0.75]) / np.linalg.norm([0.4, -0.5, 0.75])
    shade = 0.45 + 0.55 * np.clip(normals @ light, 0, 1)
    colours[:, :3] *= shade[:, None]

    fig = plt.figure(figsize=(12, 5.2))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    ax.add_collection3d(Poly3DCollection(points[surface], facecolors=colours, edgecolors="none"))
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre, radius = (lo + hi) / 2, (hi - lo).max() / 2
    for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
        setter(c - radius, c + radius)
    ax.set_box_aspect((1, 1, 1), zoom=1.45)
    ax.view_init(elev=20, azim=-60)
    ax.set_axis_off()
    ax.set_title(f"{len(missing_before)} of {len(surface)} surface triangles missing before "
                 f"(red); {len(missing_after)} after (black)", fontsize=10)

    ax = fig.add_subplot(1, 2, 2)
    bins = np.linspace(0, 1, 41)
    ax.hist(np.clip(quality_before, 0, 1), bins=bins, alpha=0.55,
            label=f"{labels[0]} ({len(quality_before)} tets)", color="tab:red")
    ax.hist(np.clip(quality_after, 0, 1), bins=bins, alpha=0.55,
            label=f"{labels[1]} ({len(quality_after)} tets)", color="tab:blue")
    ax.set_yscale("log")
    ax.set_xlabel(measure.replace("_", " "))
    ax.set_ylabel("tetrahedra")
    for q, colour, name in ((quality_before, "tab:red", labels[0]), (quality_after, "tab:blue", labels[1])):
        if len(q):
            ax.axvline(np.min(q), color=colour, linestyle="--", linewidth=1,
                       label=f"worst {name}: {np.min(q):.3f}")
    ax.legend(fontsize=9)
    ax.set_title("element quality", fontsize=10)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    with atomic_output(path) as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)
