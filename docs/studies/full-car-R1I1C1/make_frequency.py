#!/usr/bin/env python3
"""Frequency responses of the full-car design study's benchmark and optima (docs/MODEL.md §5.8):
writes frequency.csv, frequency.gp and (with gnuplot) frequency.png next to this file.

Usage: python3 make_frequency.py [path/to/hisnet]   (default build/bin/hisnet, run from the
repository root). The optima are read from design-cross-axle/report.json and
design-per-axle/report.json (the best candidate of each study, on its own layout), so the figure
follows the checked-in studies.
"""
import json
import os
import shutil
import subprocess
import sys

HISNET = sys.argv[1] if len(sys.argv) > 1 else "build/bin/hisnet"
HERE = os.path.dirname(os.path.abspath(__file__))
CHANNELS = [
    ("F_FR/z_rFR", "|F_FR / z_rFR| (N/m)"),
    ("zdd_s/z_rFR", "|zdd_s / z_rFR| (1/s^2)"),
    ("theta/M_x", "|theta / M_x| (rad/(N m))"),
    ("phi/M_y", "|phi / M_y| (rad/(N m))"),
]


def best_of(study):
    with open(os.path.join(HERE, study, "report.json")) as f:
        report = json.load(f)
    best = next(c for c in report["candidates"] if c["id"] == report["best"])
    return best["id"], best["network"], best["values"]


def response(network, values, layout):
    cmd = [HISNET, "full-car", "--json", "--scenario", "frequency", "--layout", layout,
           "--network", network]
    if values:
        cmd += ["--set", ",".join(f"{k}={v!r}" for k, v in values.items())]
    out = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
    return out["f_Hz"], out["layouts"][0]["responses"]


designs = []
for layout, study in (("cross-axle", "design-cross-axle"), ("per-axle", "design-per-axle")):
    designs.append((f"benchmark, {layout}", "benchmark", {}, layout))
    bid, network, values = best_of(study)
    designs.append((f"{bid} {network} (full-car optimum), {layout}", network, values, layout))

columns, frequencies = [], None
for label, network, values, layout in designs:
    f, r = response(network, values, layout)
    frequencies = f
    columns.append((label, r))

with open(os.path.join(HERE, "frequency.csv"), "w") as out:
    header = ["f_Hz"] + [f"{label}: {name}" for label, _ in columns for name, _ in CHANNELS]
    out.write(",".join(f'"{h}"' for h in header) + "\n")
    for k, f in enumerate(frequencies):
        row = [f"{f:.6g}"] + [f"{r[name]['magnitude'][k]:.9g}" for _, r in columns
                              for name, _ in CHANNELS]
        out.write(",".join(row) + "\n")

per_design = len(CHANNELS)
with open(os.path.join(HERE, "frequency.gp"), "w") as gp:
    gp.write("set datafile separator ','\nset terminal pngcairo size 1400,1000 noenhanced\n")
    gp.write("set output 'frequency.png'\nset logscale xy\nset grid\nset key bottom left\n")
    gp.write("set multiplot layout 2,2 title 'Full car: benchmark and full-car optima "
             "(docs/MODEL.md 5.8)'\n")
    for c, (_, title) in enumerate(CHANNELS):
        gp.write(f"set title '{title}'\nset xlabel 'f (Hz)'\n")
        plots = []
        for d, (label, _) in enumerate(columns):
            col = 2 + d * per_design + c
            plots.append(f"'frequency.csv' every ::1 using 1:{col} with lines lw 2 title "
                         f"'{label}'")
        gp.write("plot " + ", \\\n     ".join(plots) + "\n")
    gp.write("unset multiplot\n")

if shutil.which("gnuplot"):
    subprocess.run(["gnuplot", "frequency.gp"], cwd=HERE, check=True)
print("wrote frequency.csv, frequency.gp" + (", frequency.png" if shutil.which("gnuplot") else ""))
