#!/usr/bin/env python3
"""Strip footing on weightless Tresca soil: bearing pressure against settlement, and the jumps
of the footing's force as it claims node rows (docs/validation.md, "Strip footing").

  footing.py [--cells 5 10 20] [--shape linear] [--volumetric-strain particle nodal_average]
             [--tsuchi PATH] [--out DIR]

runs share/scenarios/verification/strip_footing.yaml with each cell count (cells across the
footing's half-width b) and volumetric strain, and writes footing.png (q / c_u against s / B,
Prandtl's 2 + pi) and footing.md: per run, q / c_u in windows of 0.02 B of settlement from
s / B = 0.02 to 0.10, the largest change between consecutive windows over q_u (the conditions
issue asks for at most 2 %), and the largest kinetic energy against that of the whole soil
moving at the footing's speed.
"""
import argparse
import math
import os
import subprocess

import matplotlib
import numpy as np
import yaml
from tsuchi_plots import finish, tsuchi

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SHAPES = {"linear": "linear", "uGIMP": {"type": "gimp", "variant": "uGIMP"},
          "cpGIMP": {"type": "gimp", "variant": "cpGIMP"}, "bspline": "bspline"}
PRANDTL = 2.0 + math.pi


def run(app, out, cells, shape, volumetric):
    with open(os.path.join(ROOT, "share", "scenarios", "verification", "strip_footing.yaml")) as f:
        s = yaml.safe_load(f)
    half_width = s["conditions"][3]["edge"][0]
    cohesion = s["materials"][0]["cohesion"]
    speed = -s["conditions"][3]["velocity"][1]["value"][-1]
    density = s["materials"][0]["density"]
    box = s["bodies"][0]["box"]
    soil_mass = density * (box["max"][0] - box["min"][0]) * (box["max"][1] - box["min"][1])
    s["grid"]["cell_size"] = half_width / cells
    s["shape_function"] = SHAPES[shape]
    s["volumetric_strain"] = volumetric
    s["output"] = {"field_interval": 0, "series_interval": 0}
    name = f"footing_{cells}_{shape}_{volumetric}"
    os.makedirs(out, exist_ok=True)
    scenario = os.path.join(out, name + ".yaml")
    with open(scenario, "w") as f:
        yaml.safe_dump(s, f)
    folder = os.path.join(out, name)
    done = subprocess.run([app, "run", scenario, "--out", folder, "--quiet", "--overwrite"],
                          capture_output=True, text=True)
    result = tsuchi.open(folder)
    r, series = result.reactions, result.series
    B = 2 * half_width
    settlement = -r["footing_displacement_y"] / B
    q = -r["footing_force_y"] / half_width / cohesion
    window = 0.02
    means = [float(np.mean(q[(settlement >= a) & (settlement < a + window)]))
             for a in np.arange(0.02, 0.1 - 1e-12, window)]
    return {"label": f"{cells} cells, {shape}, {volumetric}", "s": settlement, "q": q,
            "windows": means, "jump": float(np.max(np.abs(np.diff(means)))) / PRANDTL,
            "kinetic": float(np.max(series["kinetic_energy"])),
            "bound": 0.5 * soil_mass * speed**2,
            "failed": done.stderr.strip().splitlines()[-1] if done.returncode else ""}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cells", type=int, nargs="+", default=[5, 10, 20])
    ap.add_argument("--shape", choices=sorted(SHAPES), default="linear")
    ap.add_argument("--volumetric-strain", nargs="+", default=["particle", "nodal_average"])
    ap.add_argument("--tsuchi", default=os.path.join(ROOT, "build", "bin", "tsuchi"))
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "footing"))
    a = ap.parse_args()
    runs = [run(os.path.abspath(a.tsuchi), os.path.abspath(a.out), c, a.shape, v)
            for c in a.cells for v in a.volumetric_strain]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for r in runs:
        ax.plot(r["s"], r["q"], lw=0.6, label=r["label"])
    ax.axhline(PRANDTL, color="k", ls="--", lw=0.8, label="Prandtl, 2 + π")
    ax.set_ylim(0, 1.5 * PRANDTL)
    finish(fig, ax, os.path.join(a.out, "footing.png"), "settlement s / B", "q / c_u")
    lines = ["| run | q / c_u in windows of 0.02 B from s/B = 0.02 | largest jump / q_u | "
             "max kinetic energy / (M v² / 2) |", "| --- | --- | --- | --- |"]
    for r in runs:
        windows = ", ".join(f"{w:.3f}" for w in r["windows"])
        lines.append(f"| {r['label']} | {windows} | {100 * r['jump']:.1f} % | "
                     f"{r['kinetic'] / r['bound']:.2f} {r['failed']} |")
    with open(os.path.join(a.out, "footing.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    print(f"footing: figure and table in {a.out}")


if __name__ == "__main__":
    main()
