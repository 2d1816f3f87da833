"""The figures of bench/vtk_peer.py: time against error, and the images side by side."""
import matplotlib

matplotlib.use("Agg")  # no display: the figures are files
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from peer_ratios import pareto_front  # noqa: E402


def plot(rows, path, title):
    """Median frame time against RMSE, log axes: a panel per size, a curve
    for VTK (its sample distances) and one per Dovetail method (its slice
    counts), Dovetail's Pareto front ringed (the one the ratios read)."""
    sizes = sorted({(r["width"], r["height"]) for r in rows}, key=lambda s: s[0] * s[1])
    curves = sorted({(r["renderer"], r["method"]) for r in rows}, key=lambda c: (c[0] != "vtk", c[1]))
    colours = {curve: plt.get_cmap("tab10")(i % 10) for i, curve in enumerate(curves)}
    figure, axes = plt.subplots(1, len(sizes), figsize=(7.2 * len(sizes), 5.6), squeeze=False)
    for axis, size in zip(axes[0], sizes):
        of_size = [r for r in rows if (r["width"], r["height"]) == size]
        for curve in curves:
            points = sorted(((r["median_ms"], r["rmse"], r["label"]) for r in of_size
                             if (r["renderer"], r["method"]) == curve), key=lambda p: p[1])
            if not points:
                continue
            name = "VTK GPU ray caster + dual depth peeling" if curve[0] == "vtk" else f"Dovetail {curve[1]}"
            axis.plot([p[0] for p in points], [p[1] for p in points], marker="s" if curve[0] == "vtk" else "o",
                      color=colours[curve], label=name, linewidth=1.4, markersize=5)
            for ms, rmse, label in points:
                axis.annotate(label, (ms, rmse), textcoords="offset points", xytext=(4, 3), fontsize=7,
                              color=colours[curve])
        front = pareto_front([(r["median_ms"], r["rmse"]) + ("",) for r in of_size if r["renderer"] == "dovetail"])
        axis.scatter([p[0] for p in front], [p[1] for p in front], s=150, facecolors="none", edgecolors="black",
                     linewidths=1.1, zorder=3, label="Dovetail's Pareto front")
        axis.set_xscale("log")
        axis.set_yscale("log")
        axis.set_xlabel("median frame time (ms)")
        axis.set_ylabel("RMSE against Dovetail's exact reference (linear RGB, 0..1)")
        axis.set_title(f"{size[0]}x{size[1]}; points: slices (Dovetail), sample distance (VTK)", fontsize=10)
        axis.grid(True, which="both", alpha=0.3)
        axis.legend(fontsize=7)
    figure.suptitle(title)
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    plt.close(figure)


def side_by_side(pictures, errors, reference, path):
    """Top: the pictures [(label, image)]; bottom: each of `errors` [(label,
    image)] against the reference, the largest channel difference times 8.
    Images are linear RGB, rows bottom up (PFM and VTK read-back)."""
    columns = max(len(pictures), len(errors))
    figure, axes = plt.subplots(2, columns, figsize=(5 * columns, 10.4), squeeze=False)
    for axis in axes.flat:
        axis.axis("off")
    for axis, (label, picture) in zip(axes[0], pictures):
        axis.imshow(np.clip(picture, 0, 1)[::-1], interpolation="nearest")
        axis.set_title(label, fontsize=10)
    for axis, (label, picture) in zip(axes[1], errors):
        difference = np.abs(picture - reference).max(axis=2)
        axis.imshow(np.clip(difference * 8, 0, 1)[::-1], cmap="gray", vmin=0, vmax=1, interpolation="nearest")
        axis.set_title(f"|{label} - exact| x 8", fontsize=10)
    figure.tight_layout()
    figure.savefig(path, dpi=80)
    plt.close(figure)
