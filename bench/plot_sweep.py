#!/usr/bin/env python3
"""Plots a `dovetail sweep` CSV: median frame time against RMSE, log axes.

usage: plot_sweep.py SWEEP.csv OUT.png [--title TITLE]

One panel per image size (each has its own reference), one curve per method
(the CSV's method column: intra-slab order, MSAA, slab correction,
pre-integration and its substeps) through its slice counts, each point
labelled with its slice count, the whiskers the fastest and slowest frame, the
Pareto front ringed. Dotted lines: an RMSE of 1/255 and 4/255.
"""
import argparse
import csv
import math
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")  # no display: the plot is a file
import matplotlib.pyplot as plt  # noqa: E402

# A zero RMSE (an image identical to its reference) cannot sit on a log axis:
# it is drawn at this floor, named in the axis label.
RMSE_FLOOR = 1e-6


def read_rows(path):
    with open(path, newline="") as handle:
        rows = list(csv.DictReader(handle))
    if not rows:
        sys.exit(f"plot_sweep.py: {path}: no rows")
    for row in rows:
        for field in ("width", "height", "slices", "msaa"):
            row[field] = int(row[field])
        for field in ("median_ms", "min_ms", "max_ms", "rmse"):
            row[field] = float(row[field])
        row["pareto"] = row["pareto"] == "1"
    return rows


def method_name(row, corrections_vary):
    if row.get("method"):  # the sweep names each combination itself
        return row["method"]
    name = f"{row['order']}, MSAA {row['msaa']}"
    if corrections_vary:
        name += f", correction {row.get('attenuation_correction', 'on')}"
    return name


def plot(rows, output, title):
    sizes = sorted({(row["width"], row["height"]) for row in rows}, key=lambda size: size[0] * size[1])
    corrections_vary = len({row.get("attenuation_correction", "on") for row in rows}) > 1
    methods = sorted({method_name(row, corrections_vary) for row in rows})
    colours = {method: plt.get_cmap("tab10")(i % 10) for i, method in enumerate(methods)}
    figure, axes = plt.subplots(1, len(sizes), figsize=(6.4 * len(sizes), 5.2), squeeze=False)
    reference = rows[0].get("reference", "exact")
    for axis, size in zip(axes[0], sizes):
        labelled = set()  # curves that meet at a point label it once
        curves = defaultdict(list)
        for row in rows:
            if (row["width"], row["height"]) == size:
                curves[method_name(row, corrections_vary)].append(row)
        for method, points in sorted(curves.items()):
            points.sort(key=lambda row: row["slices"])
            times = [row["median_ms"] for row in points]
            errors = [max(row["rmse"], RMSE_FLOOR) for row in points]
            whiskers = [[t - row["min_ms"] for t, row in zip(times, points)],
                        [row["max_ms"] - t for t, row in zip(times, points)]]
            axis.errorbar(times, errors, xerr=whiskers, color=colours[method], marker="o", markersize=5,
                          linewidth=1.5, capsize=2, label=method)
            for time, error, row in zip(times, errors, points):
                place = (row["slices"], round(math.log10(time), 1), round(math.log10(error), 1))
                if place in labelled:
                    continue
                labelled.add(place)
                axis.annotate(str(row["slices"]), (time, error), textcoords="offset points", xytext=(5, 4),
                              fontsize=8, color=colours[method])
        front = [row for row in rows if (row["width"], row["height"]) == size and row["pareto"]]
        axis.scatter([row["median_ms"] for row in front], [max(row["rmse"], RMSE_FLOOR) for row in front],
                     s=160, facecolors="none", edgecolors="black", linewidths=1.2, zorder=3, label="Pareto front")
        for level, label in ((1 / 255, "1/255"), (4 / 255, "4/255")):
            axis.axhline(level, color="grey", linestyle=":", linewidth=1)
            axis.annotate(label, (0, level), xycoords=("axes fraction", "data"), xytext=(4, 3),
                          textcoords="offset points", ha="left", fontsize=8, color="grey")
        axis.set_xscale("log")
        axis.set_yscale("log")
        axis.set_xlabel("median frame time (ms); whiskers: fastest and slowest frame")
        axis.set_ylabel(f"RMSE against {reference} (linear RGB, 0..1; 0 drawn at {RMSE_FLOOR:g})")
        axis.set_title(f"{size[0]}x{size[1]}; points labelled with their slice count", fontsize=10)
        axis.grid(True, which="both", linewidth=0.3, alpha=0.6)
        axis.legend(fontsize=8, loc="best")
    if title:
        figure.suptitle(title)
    figure.tight_layout()
    figure.savefig(output, format="png", dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv")
    parser.add_argument("output")
    parser.add_argument("--title", default="")
    arguments = parser.parse_args()
    plot(read_rows(arguments.csv), arguments.output, arguments.title)


if __name__ == "__main__":
    main()
