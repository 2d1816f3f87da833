#!/usr/bin/env python3
"""Per-frame figures of a replayed session (dovetail replay --stats), drawn
like Kreeger & Kaufman 1999, Fig. 11 and 12: frame time, translucent
triangles drawn, and the bucketing and sort times over the frames.

    python3 bench/plot_session.py FRAMES.csv OUT.png [--title TITLE]
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")  # no display: files only
import matplotlib.pyplot as plt


def column(rows, name):
    return [float(row[name]) if row[name] != "" else float("nan") for row in rows]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv")
    parser.add_argument("image")
    parser.add_argument("--title", default="")
    args = parser.parse_args()
    with open(args.csv, newline="") as handle:
        rows = list(csv.DictReader(handle))
    if not rows:
        raise SystemExit(f"{args.csv}: no frames")
    frames = column(rows, "frame")
    figure, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    axes[0].plot(frames, column(rows, "frame_ms"), label="frame")
    axes[0].plot(frames, column(rows, "drawing_ms"), label="drawing", linewidth=0.8)
    axes[0].set_ylabel("time (ms)")
    axes[0].legend(loc="upper right")
    axes[0].set_title("frame time")
    axes[1].plot(frames, column(rows, "triangles_drawn"), color="tab:green")
    axes[1].set_ylabel("triangles drawn")
    axes[1].set_title("translucent triangles drawn (over all slabs)")
    axes[2].plot(frames, column(rows, "bucketing_ms"), label="bucketing")
    axes[2].plot(frames, column(rows, "bsp_build_ms"), label="bsp build")
    axes[2].set_ylabel("time (ms)")
    axes[2].set_xlabel("frame")
    axes[2].legend(loc="upper right")
    axes[2].set_title("bucketing and sort time")
    for axis in axes:
        axis.grid(True, alpha=0.3)
    if args.title:
        figure.suptitle(args.title)
    figure.tight_layout()
    figure.savefig(args.image, format="png", dpi=100)


if __name__ == "__main__":
    main()
