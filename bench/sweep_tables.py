#!/usr/bin/env python3
"""Markdown tables from `dovetail sweep --json` files, for docs/performance.md
and docs/accuracy.md (read as data: nothing is scraped from printed text).

  sweep_tables.py frames RUN.json...   one row per setting: the median over the
                                       runs of each run's median frame time,
                                       its stages, and the error
  sweep_tables.py front RUN.json       every row of one sweep, the Pareto front
                                       marked
  sweep_tables.py accuracy --slab S.json --exact E.json   the accuracy table:
                                       each row against both references

Errors in the files are linear RGB in 0..1; the tables give maxima in /255
and shares in percent.
"""
import argparse
import json
import statistics
import sys

SETTING = ("scene", "width", "height", "slices", "msaa", "order", "attenuation_correction", "preintegration",
           "substeps")


def load(paths):
    rows = []
    for path in paths:
        with open(path) as handle:
            rows.extend(json.load(handle))
    return rows


def key(row):
    return tuple(row.get(field) for field in SETTING)  # files from before pre-integration lack its two


def grouped(rows):
    """Rows of one setting together, in the order the settings first appear."""
    groups = {}
    for row in rows:
        groups.setdefault(key(row), []).append(row)
    return groups


def preintegration(row):
    return f", pre-integrated x{row['substeps']}" if row.get("preintegration") == "on" else ""


def label(row):
    correction = "" if row["attenuation_correction"] == "on" else ", correction off"
    msaa = "MSAA off" if row["msaa"] == 1 else f"MSAA {row['msaa']}"
    return f"{row['width']}x{row['height']}, {row['slices']} slices, {msaa}, {row['order']}{correction}{preintegration(row)}"


def frames_table(rows):
    runs = max(len(group) for group in grouped(rows).values())
    print(f"| setting | frame ms (median of {runs} runs) | frames/s | spread of runs ms | bucketing ms | drawing ms "
          "| drawn / scene triangles | RMSE vs exact | > 4/255 |")
    print("|---|---|---|---|---|---|---|---|---|")
    for group in grouped(rows).values():
        median = statistics.median(row["median_ms"] for row in group)
        low = min(row["median_ms"] for row in group)
        high = max(row["median_ms"] for row in group)
        bucketing = statistics.median(row["bucketing_ms"] for row in group)
        drawing = statistics.median(row["drawing_ms"] for row in group)
        first = group[0]  # the image, so the error, is the same in every run
        print(f"| {label(first)} | {median:.2f} | {1000 / median:.1f} | {low:.2f} to {high:.2f} | {bucketing:.3f} "
              f"| {drawing:.2f} | {first['drawn_ratio']:.2f} | {first['rmse']:.2g} | {100 * first['share_over_4']:.2f}% |")


def front_table(rows):
    costs = {}
    for row in rows:
        costs.setdefault((row["width"], row["height"]), row["reference_s"])
    print("Reference (" + rows[0]["reference"] + ", traced once per size): " +
          ", ".join(f"{w}x{h} {seconds:.3g} s" for (w, h), seconds in costs.items()) + ".")
    print()
    print("| size | slices | MSAA | order | frame ms (median) | min to max ms | RMSE vs exact | max (/255) "
          "| > 1/255 | > 4/255 | on the front |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for row in rows:
        print(f"| {row['width']}x{row['height']} | {row['slices']} | {row['msaa']} | {row['order']}{preintegration(row)} "
              f"| {row['median_ms']:.2f} | {row['min_ms']:.2f} to {row['max_ms']:.2f} | {row['rmse']:.2g} "
              f"| {255 * row['max_error']:.2f} | {100 * row['share_over_1']:.2f}% | {100 * row['share_over_4']:.2f}% "
              f"| {'yes' if row['pareto'] else ''} |")


def accuracy_table(slab_rows, exact_rows):
    exact = {key(row): row for row in exact_rows}
    print("| case | order, correction | GL ms | max vs slab (/255) | RMSE vs slab | > 1/255 vs slab "
          "| max vs exact (/255) | RMSE vs exact | > 1/255 vs exact |")
    print("|---|---|---|---|---|---|---|---|---|")
    for row in slab_rows:
        other = exact.get(key(row))
        if other is None:
            sys.exit(f"sweep_tables.py: no exact row for {label(row)} of {row['scene']}")
        cells = [row["scene"], f"{row['order']}, {row['attenuation_correction']}", f"{other['median_ms']:.1f}"]
        for measured in (row, other):
            cells += [f"{255 * measured['max_error']:.2f}", f"{measured['rmse']:.2g}",
                      f"{100 * measured['share_over_1']:.2f}%"]
        print("| " + " | ".join(cells) + " |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    frames = commands.add_parser("frames")
    frames.add_argument("json", nargs="+")
    front = commands.add_parser("front")
    front.add_argument("json")
    accuracy = commands.add_parser("accuracy")
    accuracy.add_argument("--slab", required=True)
    accuracy.add_argument("--exact", required=True)
    arguments = parser.parse_args()
    if arguments.command == "frames":
        frames_table(load(arguments.json))
    elif arguments.command == "front":
        front_table(load([arguments.json]))
    else:
        accuracy_table(load([arguments.slab]), load([arguments.exact]))


if __name__ == "__main__":
    main()
