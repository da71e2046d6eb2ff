#!/usr/bin/env python3
"""Direct shear: plots of one run, or the whole seven-model study.

  direct_shear.py model RUN_DIR SCENARIO   plots of one run (the study's figures 2.2.1-5 and -6,
                                           dilatancy, shear-band snapshots) and summary.json
  direct_shear.py compare OUT.png LABEL=RUN_DIR=SCENARIO ...
                                           tau / sigma_n against displacement of several runs
  direct_shear.py study [--tsuchi PATH] [--out DIR] [--jobs 2] [--scenarios DIR]
                                           runs the seven models of share/scenarios/direct_shear,
                                           plots each, writes summary.md / summary.csv and a
                                           comparison of tau / sigma_n against displacement
  direct_shear.py variants [--tsuchi PATH] [--out DIR] [--jobs 2]
                                           runs the report's variants of Model 30x20, the
                                           other 30 cm models on finer grids, and Model 30x20
                                           on one and two velocity fields (from generate.py);
                                           writes variants.md and four comparison plots

Shear stress: tau from the box = the x reaction of the held (upper) half's walls divided by
the contact length, nominal (L) or area-corrected (L - delta). sigma_n = the load plus the
soil above the plane, per unit length of the top: the normal stress on the contact length
(the part of the upper soil beyond it rests on the lower half's lip). tau / sigma_n uses the
area-corrected tau.
Band stresses (left, centre, right of the plane) come from the `shear_plane` probe.
"""
import argparse
import json
import os
import subprocess
import sys
import time

import matplotlib
import numpy as np
import yaml
from tsuchi_plots import finish, particle_snapshot, tsuchi

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SIZES = ["30x10", "30x20", "30x30", "60x20", "60x60", "90x30", "90x90"]


def geometry(scenario):
    """Width, height, load and density of the model from its scenario file."""
    with open(scenario) as f:
        s = yaml.safe_load(f)
    conds = {c["name"]: c for c in s["conditions"]}
    for stage in s.get("stages", []):
        conds.update({c["name"]: c for c in stage.get("conditions", [])})
    probe = conds["probe"]
    L = probe["x_max"] - probe["x_min"]
    sand = next(m for m in s["materials"] if m["name"] == "sand")
    soil = [b["box"] for b in s["bodies"] if b["material"] == "sand"]  # one body, or two halves
    box = {"min": [min(b["min"][d] for b in soil) for d in range(2)],
           "max": [max(b["max"][d] for b in soil) for d in range(2)]}
    height = box["max"][1] - box["min"][1]
    g = -conds["gravity"]["acceleration"][1]
    if "pressure" in conds:
        load = -conds["pressure"]["traction"][1] * L
    else:
        plate = next(m for m in s["materials"] if m["name"] == "plate")
        pbox = next(b for b in s["bodies"] if b["name"] == "plate")["box"]
        load = plate["density"] * g * (pbox["max"][1] - pbox["min"][1]) * L
    above = sand["density"] * g * (box["max"][1] - probe["plane_y"]) * L
    return {"L": L, "H": height, "normal_force": load + above, "sigma_n": (load + above) / L,
            "above": above, "constant_volume": "top" in conds}


def shearing_rows(run):
    result = tsuchi.open(run)
    r, s = dict(result.reactions), result.series
    start = s["time"][np.argmax(s["stage"] >= 1)] if np.any(s["stage"] >= 1) else 0.0
    upper = sum(r[k] for k in r if k.startswith("upper_") and k.endswith("_force_x"))
    if "plate_force_x" in r:  # a rigid loading plate held with the upper half (--load
        upper = upper - r["plate_force_x"]  # rigid_plate): the soil's push on it is the half's too
    keep = r["time"] > start
    out = {k: v[keep] for k, v in r.items()}
    out["shear_force"] = -upper[keep]
    out["t"] = out["time"] - start
    return out


def band_thickness(run, scenario):
    """Thickness of the shear band at the end [m]: the height over which the equivalent plastic
    strain of the particles in the middle third of the plane exceeds half its peak."""
    with open(scenario) as f:
        s = yaml.safe_load(f)
    probe = next(c for c in s["conditions"] if c["name"] == "probe")
    result = tsuchi.open(run)
    x = result.field("position", index=-1)
    e = np.nan_to_num(result.field("state_equivalent_plastic_strain", index=-1))
    L = probe["x_max"] - probe["x_min"]
    mid = (x[:, 0] > probe["x_min"] + L / 3) & (x[:, 0] < probe["x_max"] - L / 3)
    if not np.any(mid) or e[mid].max() <= 0:
        return float("nan")
    y, ep = x[mid, 1], e[mid]
    inside = y[ep >= 0.5 * ep.max()]
    spacing = np.min(np.diff(np.unique(np.round(y, 6)))) if len(np.unique(np.round(y, 6))) > 1 else 0.0
    return float(inside.max() - inside.min() + spacing)


def analyse(run, scenario):
    geo = geometry(scenario)
    r = shearing_rows(run)
    delta = np.abs(r["probe_displacement"])
    if geo["constant_volume"]:  # the normal stress is what the held top carries
        r["sigma_n"] = (r["top_normal"] + geo["above"]) / geo["L"]
    else:
        r["sigma_n"] = np.full_like(delta, geo["sigma_n"])
    ratio = r["shear_force"] / (geo["L"] - delta) / r["sigma_n"]
    # the box's own friction ratio: shear force over the normal force the contact carries, the
    # load and the soil above less what the lower half's lip holds up (the upper soil resting
    # on it as the halves part)
    lip = r.get("lower_lip_force_y", np.zeros_like(delta))
    smooth = np.convolve(ratio, np.ones(5) / 5, mode="same")
    travel = delta[-1]
    late = delta >= 0.8 * travel
    i = int(np.argmax(smooth))
    return geo, r, {
        "peak_ratio": float(smooth[i]),
        "displacement_at_peak_mm": float(delta[i] * 1e3),
        "residual_ratio": float(np.mean(ratio[late])),
        # ratios of sums over the window, as the tests take them (a mean of ratios would be
        # biased upwards where the lip's force, and so the denominator, fluctuates)
        "residual_ratio_contact": float(np.sum(r["shear_force"][late]) /
                                        np.sum(r["sigma_n"][late] * geo["L"] - lip[late])),
        "lip_share_residual": float(np.mean(lip[late] / (r["sigma_n"][late] * geo["L"]))),
        "plane_ratio_residual": float(np.sum(r["probe_tau_plane"][late]) / np.sum(r["probe_sigma_n_plane"][late])),
        # the residual check as stresses: the box's tau = F / (L - delta) over the particles'
        # mean tau on the contact
        "residual_box_over_plane": float(np.mean(r["shear_force"][late] / (geo["L"] - delta[late])) /
                                         np.mean(r["probe_tau_plane"][late])),
        "dilation_mm": float(r["probe_top_displacement"][-1] * 1e3),
        "travel_mm": float(travel * 1e3),
        "energy_ratio_max": float(np.nanmax(r["probe_energy_ratio"])),
        "sigma_n_kPa": float(r["sigma_n"][-1]) / 1e3,
        "band_thickness_mm": band_thickness(run, scenario) * 1e3,
    }


def plot_model(run, scenario, name):
    geo, r, summary = analyse(run, scenario)
    L = geo["L"]
    delta = np.abs(r["probe_displacement"])
    tau_nominal = r["shear_force"] / L
    tau_corrected = r["shear_force"] / (L - delta)
    # figure 2.2.1-5: shear stress on the plane against time, left / centre / right
    fig, ax = plt.subplots(figsize=(7, 4))
    for zone, style in (("left", "b-"), ("centre", "k-"), ("right", "r-")):
        ax.plot(r["t"], r[f"probe_tau_{zone}"] / 1e3, style, lw=1, label=zone if zone == "centre" else f"{zone} side")
    ax.plot(r["t"], tau_corrected / 1e3, "g--", lw=1, label="box: reaction / (L - δ)")
    finish(fig, ax, os.path.join(run, "shear_stress_time.png"), "time since shearing began [s]",
           "shear stress [kN/m²]", f"{name}: shear stress on the shear plane (cf. the study's fig. 2.2.1-5)")
    # figure 2.2.1-6: shear stress against horizontal displacement
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(delta * 1e3, tau_nominal / 1e3, "k-", lw=1, label="box: reaction / L")
    ax.plot(delta * 1e3, tau_corrected / 1e3, "g--", lw=1, label="box: reaction / (L - δ)")
    ax.plot(delta * 1e3, r["probe_tau_plane"] / 1e3, "b:", lw=1, label="particles on the plane (mean)")
    finish(fig, ax, os.path.join(run, "shear_stress_displacement.png"), "horizontal displacement δ [mm]",
           "shear stress [kN/m²]", f"{name}: shear stress against displacement (cf. the study's fig. 2.2.1-6)")
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(delta * 1e3, r["probe_top_displacement"] * 1e3, "k-")
    finish(fig, ax, os.path.join(run, "dilatancy.png"), "horizontal displacement δ [mm]",
           "vertical displacement of the top [mm]", f"{name}: dilatancy (up is positive)", legend=False)
    # shear band: particles coloured by equivalent plastic strain
    result = tsuchi.open(run)
    n = len(result.times)
    picks = [n // 3, 2 * n // 3, n - 1] if n >= 3 else list(range(n))
    fig, axes = plt.subplots(1, len(picks), figsize=(4.5 * len(picks), 3.2), squeeze=False)
    for ax, k in zip(axes[0], picks):
        particle_snapshot(fig, ax, result, k, "state_equivalent_plastic_strain", "equivalent plastic strain",
                          "viridis", vmin=0.0, vmax=1.0)
    fig.tight_layout()
    fig.savefig(os.path.join(run, "shear_band.png"), dpi=110)
    plt.close(fig)
    with open(os.path.join(run, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    return geo, r, summary


def env_threads(jobs):
    return os.environ.get("OMP_NUM_THREADS", str(max(1, (os.cpu_count() or 1) // jobs)))


def run_all(app, runs, jobs):
    """Runs [(name, scenario, out_dir)] `jobs` at a time; returns {name: wall seconds}. Each run
    gets its share of the cores (OMP_NUM_THREADS, unless set): more threads than cores make
    OpenMP's barriers spin against each other."""
    pending, running, walls = list(runs), [], {}
    env = dict(os.environ)
    env["OMP_NUM_THREADS"] = env_threads(jobs)
    while pending or running:
        while pending and len(running) < jobs:
            name, scenario, out = pending.pop(0)
            log = open(out.rstrip("/") + ".log", "w")
            p = subprocess.Popen([app, "run", scenario, "--out", out, "--quiet", "--overwrite"], stdout=log,
                                 stderr=subprocess.STDOUT, env=env)
            running.append((name, out, p, time.time()))
        time.sleep(0.2)
        for item in list(running):
            name, out, p, t0 = item
            if p.poll() is not None:
                running.remove(item)
                walls[name] = time.time() - t0
                print(f"{name}: exit {p.returncode} in {walls[name]:.1f} s", flush=True)
                if p.returncode != 0:
                    sys.exit(f"{name} failed: see {out.rstrip('/')}.log")
    return walls


def study(args):
    app = os.path.abspath(args.tsuchi)
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    scen = os.path.abspath(args.scenarios)
    start = time.time()
    run_all(app, [(f"model {m}", os.path.join(scen, f"model_{m}.yaml"), os.path.join(out, f"model_{m}"))
                     for m in SIZES], args.jobs)
    wall = time.time() - start
    rows = []
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for m in SIZES:
        run = os.path.join(out, f"model_{m}")
        geo, r, s = plot_model(run, os.path.join(scen, f"model_{m}.yaml"), f"Model {m}")
        rows.append((m, s))
        d = np.abs(r["probe_displacement"])
        ax.plot(d / geo["L"], r["shear_force"] / (geo["L"] - d) / r["sigma_n"], lw=1, label=f"Model {m}")
    finish(fig, ax, os.path.join(out, "size_comparison.png"), "horizontal displacement / width δ/L",
           "τ / σn (area-corrected τ)", "direct shear, seven specimen sizes")
    keys = ["peak_ratio", "displacement_at_peak_mm", "residual_ratio", "residual_ratio_contact",
            "plane_ratio_residual", "residual_box_over_plane", "lip_share_residual", "dilation_mm", "band_thickness_mm", "energy_ratio_max"]
    with open(os.path.join(out, "summary.csv"), "w") as f:
        f.write("model," + ",".join(keys) + "\n")
        for m, s in rows:
            f.write(m + "," + ",".join(f"{s[k]:.6g}" for k in keys) + "\n")
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write(f"Seven models in {wall:.1f} s of wall time ({args.jobs} at a time, "
                f"{env_threads(args.jobs)} thread(s) each).\n\n")
        f.write(TABLE_HEAD[0].replace("| run |", "| model |") + " band [mm] | max E_kin/E_strain |\n")
        f.write(TABLE_HEAD[1] + " --- | --- |\n")
        for m, s in rows:
            f.write(table_row(m, s, f" {s['band_thickness_mm']:.0f} | {s['energy_ratio_max']:.3g} |") + "\n")
    print(open(os.path.join(out, "summary.md")).read())
    print(f"study: figures and tables in {out}")


TABLE_HEAD = ["| run | peak τ/σn | δ at peak [mm] | residual τ/σn | residual F/N (box, contact) | residual on the plane | residual box τ / plane τ | load on the lip | top [mm] |",
              "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]


def table_row(label, s, extra=""):
    return (f"| {label} | {s['peak_ratio']:.3f} | {s['displacement_at_peak_mm']:.1f} | {s['residual_ratio']:.3f} | "
            f"{s['residual_ratio_contact']:.3f} | {s['plane_ratio_residual']:.3f} | "
            f"{100 * (s['residual_box_over_plane'] - 1):+.1f} % | "
            f"{100 * s['lip_share_residual']:.0f} % | {s['dilation_mm']:.2f} |{extra}")


def compare(out, runs, walls=None):
    """Plots tau / sigma_n against displacement of [(label, run, scenario)] into `out`;
    returns the table's lines (with a wall-time column when `walls` are given)."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    lines = list(TABLE_HEAD)
    if walls:
        lines = [lines[0] + " wall time |", lines[1] + " --- |"]
    for label, run, scenario in runs:
        geo, r, s = analyse(run, scenario)
        d = np.abs(r["probe_displacement"])
        ax.plot(d * 1e3, r["shear_force"] / (geo["L"] - d) / r["sigma_n"], lw=1, label=label)
        lines.append(table_row(label, s, f" {walls[label]:.1f} s |" if walls else ""))
    finish(fig, ax, out, "horizontal displacement δ [mm]", "τ / σn (area-corrected τ)")
    return lines


# The variants of Model 30x20 the report compares (label, generator options), and the other
# 30 cm models on finer grids (the residual check as stresses converges with the grid).
VARIANTS = [
    ("default (plane-strain cone, pressure, h = 0.02 m)", "--model 30x20"),
    ("h = 0.01 m", "--model 30x20 --cell 0.01"),
    ("h = 0.005 m", "--model 30x20 --cell 0.005"),
    ("nodally averaged volumetric strain", "--model 30x20 --volumetric-strain nodal_average"),
    ("compression cone (triaxial calibration taken literally)", "--model 30x20 --cone compression"),
    ("softening, φ 33° → 28° between plastic strains 0.02 and 0.2", "--model 30x20 --softening"),
    ("loading plate (E = 100 MPa)", "--model 30x20 --load plate"),
    ("geostatic start, K0 = 1 − sin φ (`--geostatic`; loads at once)", "--model 30x20 --geostatic"),
    ("constant volume (JGS 0561, `--mode constant_volume`)", "--model 30x20 --mode constant_volume"),
    ("gap 2.5 mm (`--gap 0.0025`; default 5 mm)", "--model 30x20 --gap 0.0025"),
    ("gap 10 mm", "--model 30x20 --gap 0.01"),
    ("gap 15 mm", "--model 30x20 --gap 0.015"),
]
GRID = [(f"{m}, h = {c} m", f"--model {m} --cell {c}") for m in ("30x10", "30x30")
        for c in ("0.02", "0.01", "0.005")]
# Model 30x20 with each half on a velocity field of its own (generate.py --fields two), under
# constant pressure and constant volume, on three grids; and the one-field constant volume.
FIELDS = [(f"{'two fields' if f == 'two' else 'one field'}, {mode.replace('_', ' ')}, h = {c} m",
           f"--model 30x20 --cell {c} --fields {f} --mode {mode}")
          for f, mode in (("two", "constant_pressure"), ("two", "constant_volume"),
                          ("one", "constant_volume"))
          for c in ("0.02", "0.01", "0.005")]

# Model 30x20 on a graded grid: 0.02 m cells, and cells of h_p (generate.py --refine-plane) in
# the coarse cells either side of the plane: one field under constant pressure and constant
# volume at two and three h_p, two fields under constant volume at one.
REFINED = [(f"{'two fields' if f == 'two' else 'one field'}, {mode.replace('_', ' ')}, "
            f"{float(c) * 1e3:g} mm cells at the plane",
            f"--model 30x20 --refine-plane {c} --fields {f} --mode {mode}")
           for f, mode, cells in (("one", "constant_pressure", ("0.0025", "0.00125")),
                                  ("one", "constant_volume", ("0.0025", "0.00125", "0.000625")),
                                  ("two", "constant_volume", ("0.00125",)))
           for c in cells]


def normal_stress_plot(out, runs):
    """sigma_n against displacement of [(label, run, scenario)] (the constant-volume runs), with
    sigma_n when shearing starts: a psi = 0 band has no plastic volume change, so a band thin
    against the specimen cannot change the held specimen's volume, and sigma_n stays (after
    the box's own elastic response at its ends; docs/validation/direct-shear.md)."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for label, run, scenario in runs:
        geo, r, s = analyse(run, scenario)
        ax.plot(np.abs(r["probe_displacement"]) * 1e3, r["sigma_n"] / 1e3, lw=1, label=label)
    start = float(analyse(runs[0][1], runs[0][2])[1]["sigma_n"][0])
    ax.axhline(start / 1e3, color="k", ls="--", lw=0.8,
               label=f"σn when shearing starts, {start / 1e3:.1f} kPa")
    ax.set_yscale("log")
    finish(fig, ax, out, "horizontal displacement δ [mm]", "σn on the contact [kPa]")


def variants(args):
    app = os.path.abspath(args.tsuchi)
    out = os.path.abspath(args.out)
    runs = []
    for k, (label, options) in enumerate(VARIANTS + GRID + FIELDS + REFINED):
        folder = os.path.join(out, f"run_{k}")
        subprocess.run([sys.executable, os.path.join(ROOT, "share", "scenarios", "direct_shear", "generate.py"),
                        *options.split(), "--out", folder], check=True, stdout=subprocess.DEVNULL)
        model = options.split()[1]
        runs.append((label, os.path.join(folder, f"model_{model}.yaml"), os.path.join(folder, "out")))
    first = len(VARIANTS) + len(GRID) + len(FIELDS)  # the graded grids' runs are the longest:
    walls = run_all(app, runs[first:] + runs[:first], args.jobs)  # start them first
    done = [(label, run, scenario) for label, scenario, run in runs]
    lines = compare(os.path.join(out, "variants_30x20.png"), done[:len(VARIANTS)], walls)
    lines += ["", "30 cm models on finer grids (30x20 above):", ""]
    lines += compare(os.path.join(out, "grid_30cm.png"),
                     done[len(VARIANTS):len(VARIANTS) + len(GRID)], walls)
    start = len(VARIANTS) + len(GRID)
    fields = done[start:start + len(FIELDS)]
    refined = done[start + len(FIELDS):]
    lines += ["", "Model 30x20 on one and on two velocity fields:", ""]
    lines += compare(os.path.join(out, "fields_30x20.png"), fields, walls)
    lines += ["", "Model 30x20 on graded grids (finer cells at the plane):", ""]
    lines += compare(os.path.join(out, "refined_30x20.png"), refined, walls)
    volume = [f for f in fields if "constant volume" in f[0]]
    normal_stress_plot(os.path.join(out, "constant_volume_30x20.png"), volume)
    volume_refined = [f for f in refined if "constant volume" in f[0]]
    normal_stress_plot(os.path.join(out, "constant_volume_refined_30x20.png"), volume_refined)
    lines += ["", "σn on the contact under constant volume:", ""]
    for label, run, scenario in volume + volume_refined:
        geo, r, _ = analyse(run, scenario)
        d = np.abs(r["probe_displacement"])
        at = [float(r["sigma_n"][np.argmin(np.abs(d - x))]) / 1e3 for x in (0.002, 0.01, 0.05)]
        lines.append(f"- {label}: {float(r['sigma_n'][0]) / 1e3:.1f} kPa at the start, "
                     f"{at[0]:.1f} at δ = 2 mm, {at[1]:.1f} at 10 mm, {at[2]:.1f} at 50 mm, "
                     f"{float(r['sigma_n'][-1]) / 1e3:.1f} kPa at the end")
    with open(os.path.join(out, "variants.md"), "w") as f:
        f.write("\n".join(lines) + f"\n\n({args.jobs} runs at a time, {env_threads(args.jobs)} thread(s) each.)\n")
    print("\n".join(lines))
    print(f"variants: figures and tables in {out}")


def main():
    ap = argparse.ArgumentParser(description="direct shear plots and study")
    sub = ap.add_subparsers(dest="command", required=True)
    c = sub.add_parser("compare")
    c.add_argument("out")
    c.add_argument("runs", nargs="+")
    a = sub.add_parser("model")
    a.add_argument("run")
    a.add_argument("scenario")
    b = sub.add_parser("study")
    b.add_argument("--tsuchi", default=os.path.join(ROOT, "build", "bin", "tsuchi"))
    b.add_argument("--out", default=os.path.join(ROOT, "results", "direct_shear"))
    b.add_argument("--scenarios", default=os.path.join(ROOT, "share", "scenarios", "direct_shear"))
    b.add_argument("--jobs", type=int, default=2)
    v = sub.add_parser("variants")
    v.add_argument("--tsuchi", default=os.path.join(ROOT, "build", "bin", "tsuchi"))
    v.add_argument("--out", default=os.path.join(ROOT, "results", "direct_shear_variants"))
    v.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    if args.command == "compare":
        print("\n".join(compare(args.out, [item.rsplit("=", 2) for item in args.runs])))
    elif args.command == "variants":
        variants(args)
    elif args.command == "model":
        _, _, s = plot_model(args.run, args.scenario, os.path.basename(os.path.normpath(args.run)))
        print(json.dumps(s, indent=1))
        print(f"direct_shear: figures in {args.run}")
    else:
        study(args)


if __name__ == "__main__":
    main()
