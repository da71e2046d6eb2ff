#!/usr/bin/env python3
"""Runs the verification cases with the `tsuchi` app and draws the figures of
docs/validation.md: the vibrating bar, the elastic column and the colliding disks.
Usage: validation.py [TSUCHI_BINARY] [FIGURE_DIRECTORY]
(defaults: build/bin/tsuchi and docs/figures; work files go to build/validation)."""
import math
import os
import subprocess
import sys

import matplotlib
import numpy as np
import yaml
from tsuchi_plots import finish, tsuchi

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENARIOS = os.path.join(ROOT, "share", "scenarios", "verification")


def run_variant(app, work, name, base, edit):
    with open(os.path.join(SCENARIOS, base)) as f:
        s = yaml.safe_load(f)
    edit(s)
    os.makedirs(work, exist_ok=True)
    path = os.path.join(work, name + ".yaml")
    with open(path, "w") as f:
        yaml.safe_dump(s, f, sort_keys=False)
    out = os.path.join(work, name)
    r = subprocess.run([app, "run", path, "--out", out, "--quiet", "--overwrite"], capture_output=True, text=True)
    return out, r.returncode, r.stderr.strip()


def series(out):
    return tsuchi.open(out).series


def last_fields(out):
    run = tsuchi.open(out)
    return {name: run.field(name, index=-1) for name in run.fields(index=-1)}


def bar(app, work, figures):
    L, E, rho, v0 = 25.0, 100.0, 1.0, 0.1
    w = math.pi / (2 * L) * math.sqrt(E / rho)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4))
    t = np.linspace(0, 10, 400)
    a1.plot(t, 2 * v0 / math.pi * np.cos(w * t), "k", lw=2, label="exact (2 v0/π) cos ωt")
    lines = []
    for cells in (16, 32, 50):
        h = L / cells

        def edit(s, h=h):
            s["grid"]["cell_size"] = h
            s["grid"]["extent"] = [L + 5 * h, h]
            s["bodies"][0]["box"]["max"] = [L, h]

        out, rc, err = run_variant(app, work, f"bar_{cells}", "vibrating_bar.yaml", edit)
        s = series(out)
        v = s["momentum_x"] / s["mass"]
        e = np.abs(v - 2 * v0 / math.pi * np.cos(w * s["time"])) / v0
        a1.plot(s["time"], v, "--", label=f"MUSL, {cells} cells")
        a2.plot(s["time"], e, label=f"{cells} cells: max {e.max():.4f}")
        lines.append(f"| {cells} | {h:.4g} | {e.max():.4f} |")
    a1.set_xlabel("time [s]")
    a1.set_ylabel("centre-of-mass velocity [m/s]")
    a1.legend(fontsize=8)
    a2.axhline(0.02, color="r", lw=1, label="tolerance 0.02 v0")
    a2.set_xlabel("time [s]")
    a2.set_ylabel("|v_cm error| / v0")
    a2.legend(fontsize=8)
    for a in (a1, a2):
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "vibrating_bar.png"), dpi=110)
    return lines


SHAPES = ("linear", "uGIMP", "cpGIMP", "bspline")
H, RHO, G = 1.0, 1000.0, 9.81


def run_column(app, work, shape, cells, ratio):
    """The elastic column (two cells wide) at one resolution and load; returns the reference
    heights, sigma_yy, vertical displacement and the L2 error of sigma_yy / rho0 g H0."""
    h = H / cells
    E = RHO * G * H / ratio
    period = 4 * H / math.sqrt(E / RHO)

    def edit(s):
        s["grid"]["cell_size"] = h
        s["grid"]["extent"] = [2 * h, H + 4 * h]
        s["bodies"][0]["box"]["max"] = [2 * h, H]
        s["materials"][0]["youngs_modulus"] = E
        s["conditions"][3]["amplitude"] = {"half_cosine_ramp": 30 * period}
        s["time"]["duration"] = 31 * period
        s["output"]["field_interval"] = 0
        s["shape_function"] = {"type": "gimp", "variant": shape} if "GIMP" in shape else shape

    out, rc, err = run_variant(app, work, f"column_{shape}_{ratio}_{cells}", "elastic_column.yaml", edit)
    if rc != 0:
        raise RuntimeError(f"column {shape} {cells} {ratio}: {err}")
    f = last_fields(out)
    Y = f["reference_position"][:, 1]
    exact = -RHO * G * (H - Y)
    V0 = f["mass"] / RHO
    l2 = math.sqrt(np.sum(V0 * (f["stress"][:, 1] - exact) ** 2) / np.sum(V0)) / (RHO * G * H)
    return Y, f["stress"][:, 1], f["position"][:, 1] - Y, l2


def fitted_order(hs, es):
    return np.polyfit(np.log(hs), np.log(es), 1)[0]


def column(app, work, figures):
    results = {}
    for ratio in (0.001, 0.01, 0.2):
        for cells in ((16, 32, 64) if ratio == 0.001 else (32,)):
            results[(ratio, cells)] = run_column(app, work, "linear", cells, ratio)
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    yy = np.linspace(0, H, 50)
    for ax, ratio in zip(axes[:2], (0.001, 0.2)):
        Y, syy, _, l2 = results[(ratio, 32)]
        ax.plot(-(H - yy) / H, yy, "k", label="exact −ρ0 g (H0 − Y)")
        ax.plot(syy / (RHO * G * H), Y, ".", ms=4, label=f"linear, 32 cells (L2 {l2:.3g})")
        ax.set_xlabel("σ_yy / ρ0 g H0")
        ax.set_ylabel("reference height Y [m]")
        ax.set_title(f"ρ0 g H0 / E = {ratio}")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    hs = np.array([1 / 16, 1 / 32, 1 / 64])
    es = np.array([results[(0.001, c)][3] for c in (16, 32, 64)])
    order = fitted_order(hs, es)
    axes[2].loglog(hs, es, "o-", label=f"ρ0gH0/E = 0.001, order {order:.2f}")
    axes[2].loglog(hs, es[0] * hs / hs[0], "k:", label="slope 1")
    axes[2].axhline(0.03, color="r", lw=1, label="3 % (32 cells)")
    axes[2].set_xlabel("cell size h / H0")
    axes[2].set_ylabel("L2 error of σ_yy / ρ0 g H0")
    axes[2].legend(fontsize=8)
    axes[2].grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "elastic_column.png"), dpi=110)
    lines = [f"| {r} | {c} | {results[(r, c)][3]:.4g} |" for (r, c) in results]
    return lines, order


def shape_study(app, work, figures):
    """Convergence of sigma_yy with each shape function at two loads (the GIMP issue)."""
    cells_list = (8, 16, 32, 64, 128)
    hs = np.array([1.0 / c for c in cells_list])
    errors = {}
    for ratio in (0.01, 0.2):
        for shape in SHAPES:
            errors[(shape, ratio)] = np.array([run_column(app, work, shape, c, ratio)[3] for c in cells_list])
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    table = ["| shape | ρ0gH0/E | " + " | ".join(f"{c} cells" for c in cells_list) +
             " | order 16–64 | order 8–128 |", "|" + " --- |" * (len(cells_list) + 4)]
    for ax, ratio in zip(axes, (0.01, 0.2)):
        for shape, style in zip(SHAPES, ("o-", "s-", "^-", "d-")):
            e = errors[(shape, ratio)]
            o_mid = fitted_order(hs[1:4], e[1:4])
            o_all = fitted_order(hs, e)
            ax.loglog(hs, e, style, label=f"{shape} (order {o_mid:.2f} over 16–64)")
            table.append(f"| {shape} | {ratio} | " + " | ".join(f"{x:.3g}" for x in e) +
                         f" | {o_mid:.2f} | {o_all:.2f} |")
        ax.loglog(hs, 0.5 * errors[("uGIMP", ratio)][0] * hs / hs[0], "k:", label="slope 1")
        ax.set_title(f"ρ0 g H0 / E = {ratio}")
        ax.set_xlabel("cell size h / H0")
        ax.set_ylabel("L2 error of σ_yy / ρ0 g H0")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "shape_convergence.png"), dpi=110)

    fig, axes = plt.subplots(1, 4, figsize=(15, 4.2), sharey=True)
    yy = np.linspace(0, H, 50)
    for ax, shape in zip(axes, SHAPES):
        Y, syy, _, l2 = run_column(app, work, shape, 32, 0.2)
        ax.plot(-(H - yy) / H, yy, "k", label="exact")
        ax.plot(syy / (RHO * G * H), Y, ".", ms=4, label=f"{shape}, L2 {l2:.3g}")
        ax.set_title(f"{shape}, 32 cells, ρ0gH0/E = 0.2")
        ax.set_xlabel("σ_yy / ρ0 g H0")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("reference height Y [m]")
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "shape_profiles.png"), dpi=110)

    # Displacements against the small-strain solution u(Y) = -(rho g / E)(H Y - Y^2 / 2)
    # (nu = 0), at rho0 g H0 / E = 1e-4 where it is exact to about 1e-4.
    disp = ["| shape | cells | max \\|u − u_exact\\| / u_top |"]
    for shape in SHAPES:
        for cells in (16, 64):
            Y, _, u, _ = run_column(app, work, shape, cells, 1e-4)
            exact = -(1e-4 / H) * (H * Y - 0.5 * Y * Y)
            disp.append(f"| {shape} | {cells} | {np.max(np.abs(u - exact)) / (0.5e-4 * H):.3g} |")
    return table, disp
def disks(app, work, figures):
    fig, ax = plt.subplots(figsize=(7, 4))
    lines = []
    for scheme, style in (("musl", "k-"), ("usf", "b--"), ("usl", "r:")):
        def edit(s, scheme=scheme):
            s["scheme"] = scheme

        out, rc, err = run_variant(app, work, f"disks_{scheme}", "colliding_disks.yaml", edit)
        s = series(out)
        e0 = s["total_energy"][0]
        ax.plot(s["time"], s["total_energy"] / e0, style, label=f"{scheme.upper()} total")
        if scheme == "musl":
            ax.plot(s["time"], s["kinetic_energy"] / e0, "g-", lw=0.8, label="MUSL kinetic")
            ax.plot(s["time"], s["internal_energy"] / e0, "m-", lw=0.8, label="MUSL strain")
        end = s["total_energy"][-1] / e0 - 1
        note = "completed" if rc == 0 else f"stopped at t = {s['time'][-1]:.3g} s (exit {rc})"
        lines.append(f"| {scheme.upper()} | {100 * end:+.2f} % at t = {s['time'][-1]:.3g} s | {note} |")
    ax.set_ylim(0, 2)
    finish(fig, ax, os.path.join(figures, "colliding_disks.png"), "time [s]", "energy / initial total energy")
    return lines


def walls(app, work, figures):
    """Rigid walls: the sliding block (Coulomb and frictionless) and the driven wall."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    mu, g, v0 = 0.3, 9.81, 1.0
    lines = []
    for contact, style in (("coulomb", "k-"), ("frictionless", "b--")):
        def edit(s, contact=contact):
            s["conditions"][0]["contact"] = contact
            if contact == "frictionless":
                del s["conditions"][0]["friction_coefficient"]
                s["time"]["duration"] = 0.3

        out, rc, err = run_variant(app, work, f"sliding_{contact}", "sliding_block.yaml", edit)
        s = series(out)
        a.plot(s["time"], s["momentum_x"] / s["mass"], style, label=f"Tsuchi, {contact}")
    t = np.linspace(0, 0.5, 200)
    a.plot(t, np.maximum(v0 - mu * g * t, 0), "r:", lw=2, label="v0 - mu g t")
    a.set_xlabel("time [s]")
    a.set_ylabel("block velocity (centre of mass) [m/s]")
    a.set_title("block on a floor, mu = 0.3")
    a.legend(fontsize=8)
    a.grid(alpha=0.3)
    out, rc, err = run_variant(app, work, "wall_compression", "wall_compression.yaml", lambda s: None)
    r = tsuchi.open(out).reactions
    delta = -r["driven_wall_displacement_x"]
    E, nu, L, H = 1.0e6, 0.3, 0.2, 0.1
    b.plot(delta * 1e3, r["driven_wall_normal"], "k-", lw=0.8, label="driven wall")
    b.plot(delta * 1e3, r["fixed_wall_normal"], "b--", lw=0.8, label="fixed wall")
    b.plot(delta * 1e3, E / (1 - nu**2) * delta / L * H, "r:", lw=2, label="E/(1-nu^2) delta/L H")
    finish(fig, b, os.path.join(figures, "rigid_walls.png"), "wall displacement [mm]", "normal reaction [N/m]",
           "elastic block squeezed by a driven wall")
    end = r["driven_wall_normal"][-1] / (E / (1 - nu**2) * delta[-1] / L * H) - 1
    lines.append(f"| driven wall | reaction at delta = {delta[-1] * 1e3:.2f} mm | {100 * end:+.2f} % of theory |")
    return lines


def contact(app, work, figures):
    """Contact between MPM bodies: the block on the incline, mu = 0.3 (slides) and 0.7 (sticks)."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    g, theta = 9.81, math.radians(30)
    lines = []
    for mu, ramp, style in ((0.3, 0.0, "k-"), (0.7, 0.2, "b-")):
        def edit(s, mu=mu, ramp=ramp):
            s["contact"][0]["friction"] = mu
            s["conditions"][1]["amplitude"] = {"half_cosine_ramp": ramp}
            s["time"]["duration"] = 0.5
            s["output"] = {"field_interval": 0.01, "series_interval": 0.002}

        out, rc, err = run_variant(app, work, f"incline_mu{mu}", "block_on_incline.yaml", edit)
        run = tsuchi.open(out)
        t, v = run.times, []
        for k in range(len(t)):
            block = run.field("reference_position", index=k)[:, 1] > 0.1
            m = run.field("mass", index=k)[block]
            v.append(np.sum(m * run.field("velocity", index=k)[:, 0][block]) / np.sum(m))
        a.plot(t, v, style + "o", ms=3, label=f"Tsuchi, mu = {mu}")
        r = run.reactions
        keep = r["time"] > 0.05
        ratio = -r["contact_block_incline_force_x"][keep] / r["contact_block_incline_force_y"][keep]
        b.plot(r["time"][keep], ratio, style, lw=0.8, label=f"mu = {mu}")
        lines.append(f"| mu = {mu} | v at 0.5 s {v[-1]:.4f} m/s | F_t/F_n {np.median(ratio):.4f} (median) |")
    tt = np.linspace(0, 0.5, 100)
    a.plot(tt, g * (math.sin(theta) - 0.3 * math.cos(theta)) * tt, "r:", lw=2, label="g (sin θ - μ cos θ) t")
    a.set_xlabel("time [s]")
    a.set_ylabel("block velocity down the slope [m/s]")
    a.set_title("MPM block on an MPM incline, θ = 30°")
    a.legend(fontsize=8)
    a.grid(alpha=0.3)
    b.axhline(math.tan(theta), color="r", ls=":", label="tan θ (what sticking needs)")
    b.axhline(0.3, color="k", ls=":", lw=0.8)
    finish(fig, b, os.path.join(figures, "contact_incline.png"), "time [s]", "contact F_t / F_n",
           "friction the incline gives the block")
    return lines


def main():
    app = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "bin", "tsuchi"))
    figures = os.path.abspath(sys.argv[2] if len(sys.argv) > 2 else os.path.join(ROOT, "docs", "figures"))
    work = os.path.join(ROOT, "build", "validation")
    os.makedirs(figures, exist_ok=True)
    print("vibrating bar: | cells | h | max error / v0 |")
    print("\n".join(bar(app, work, figures)))
    lines, order = column(app, work, figures)
    print(f"elastic column: | rho0gH0/E | cells | L2 error / rho0gH0 |  (order {order:.3f})")
    print("\n".join(lines))
    table, disp = shape_study(app, work, figures)
    print("shape study: L2 error of sigma_yy / rho0 g H0")
    print("\n".join(table))
    print("displacements at rho0 g H0 / E = 1e-4:")
    print("\n".join(disp))
    print("colliding disks: | scheme | total energy change | run |")
    print("\n".join(disks(app, work, figures)))
    print("rigid walls:")
    print("\n".join(walls(app, work, figures)))
    print("contact between bodies:")
    print("\n".join(contact(app, work, figures)))
    print(f"figures in {figures}")


if __name__ == "__main__":
    main()
