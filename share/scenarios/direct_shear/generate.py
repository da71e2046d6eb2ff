#!/usr/bin/env python3
"""The direct box shear scenarios of a Japanese research report's MPM study, from one template.

Writes model_<W>x<H>.yaml for the study's seven specimen sizes (width x height in cm: 30x10,
30x20, 30x30, 60x20, 60x60, 90x30, 90x90) into this folder, or one model with --model. The
files committed here are this script's output with the defaults (a test checks that).

The box: a lower half (floor, left and right walls, and a lip on the left under the upper
soil) held during a damped consolidation stage, then driven along +x at 0.2 m/s x (W / 30 cm)
for 0.5 s (a travel of W / 3); an upper half (left and right walls, and a lip on the right
over the lower soil) held throughout. The floor and the lips are long enough for the whole
travel. The shear plane lies on a grid line. At the plane, the walls the soil moves away from
(the upper half's left wall, the lower half's right wall) reach it and keep the soil in; the
two that would drag the other half's soil through the shared row of nodes (the lower half's
left wall, the upper half's right wall) end half the gap short of it (the gap between the
halves, --gap, a quarter cell by default; the lips lie half the gap off the plane). With
--fields two the specimen is two bodies, each half on a velocity field of its own, and each
half's walls act on its own soil only (the lips on the other half's): they all reach a cell
past the plane, and the two fields are held apart, in frictionless contact, at the walls'
nodes only (docs/theory.md, "Velocity fields"). The normal load sigma_n = rho g x 1.0 m is a
pressure on the top (default) or the study's loading plate (5 cm thick, density 20 rho): welded
to the soil as an MPM body (--load plate), or a free rigid body (--load rigid_plate: vertical
and rotation free, its horizontal held with the upper half, in Coulomb contact with the soil,
--plate-friction). With
--refine-plane h_p the grid is graded (grid.refine): cells h_p high in the coarse cells either
side of the plane, doubling per coarse cell outside them; what is measured in cells at the
plane (the default gap, the two-field walls' reach past it) is then measured in h_p.

Usage: generate.py [--model 30x20] [--cell 0.02] [--ppc 2] [--load pressure|plate|rigid_plate]
                   [--plate-friction 0.5]
                   [--cone plane_strain|compression] [--softening] [--geostatic]
                   [--mode constant_pressure|constant_volume] [--drive-ramp 0.01]
                   [--volumetric-strain particle|nodal_average] [--gap 0.005]
                   [--fields one|two] [--refine-plane 0.00125] [--out DIR]
"""
import argparse
import math
import os

SIZES = ["30x10", "30x20", "30x30", "60x20", "60x60", "90x30", "90x90"]
HERE = os.path.dirname(os.path.abspath(__file__))

# Soil (the scan gives only phi = 33 deg, c = 0): a medium dense sand at 10-30 kPa.
DENSITY = 1600.0  # kg/m^3
YOUNGS_MODULUS = 10.0e6  # Pa
POISSON_RATIO = 0.3
FRICTION_ANGLE = 33.0  # deg
G = 9.81
NORMAL_STRESS = DENSITY * G * 1.0  # the weight of 1.0 m of soil [Pa]
PLATE_THICKNESS = 0.05  # m
PLATE_DENSITY = 20 * DENSITY  # kg/m^3: 5 cm of it weighs as 1.0 m of soil


def fmt(x):
    return f"{x:.10g}"


OWN = ", behind: front_material"  # holds its own half's soil only


def wall(name, corner, edge, normal, extra=""):
    c = ", ".join(fmt(v) for v in corner)
    e = ", ".join(fmt(v) for v in edge)
    n = ", ".join(fmt(v) for v in normal)
    return f"      - {{name: {name}, type: rigid_wall, corner: [{c}], edge: [{e}], normal: [{n}]{extra}}}\n"


def scenario(model, cell, ppc, load, cone, softening, geostatic=False, mode="constant_pressure",
             drive_ramp=0.01, volumetric_strain="particle", gap=None, fields="one",
             refine_plane=None, plate_friction=0.5):
    w_cm, h_cm = (int(v) for v in model.split("x"))
    W, H = w_cm / 100.0, h_cm / 100.0
    h = cell
    # the cell height at the plane: h, or the finer cells of a graded grid around it
    h_p = h if refine_plane is None else refine_plane
    if refine_plane is not None:
        k = round(math.log2(h / refine_plane)) if refine_plane > 0 else 0
        if k < 1 or abs(h / 2 ** k - refine_plane) > 1e-9 * h:
            raise SystemExit(f"--refine-plane {refine_plane} m: must be the cell size {h} m "
                             "halved a whole number of times")
    speed = 0.2 * W / 0.30
    shear_time = 0.5
    travel = speed * shear_time
    gap = 0.25 * h_p if gap is None else gap  # between the halves' walls at the plane [m]
    if fields == "two" and not 0.0 <= gap < h_p:
        raise SystemExit(f"--gap {gap} m: must lie between 0 and the cell height at the plane "
                         f"{h_p} m")
    if fields == "one" and not 0.0 < gap < h_p:  # the walls claim whole node rows
        raise SystemExit(f"--gap {gap} m: must lie between 0 and the cell height at the plane "
                         f"{h_p} m (with 0 the walls of both halves hold the plane's node row "
                         "and the box's force doubles; every gap below a cell gives the same "
                         "result)")
    x_l = 2 * h  # left wall of both halves at t = 0
    x_r = x_l + W
    # The shear plane lies on a grid line (the walls of the two halves end just short of it,
    # so that no node row is claimed by both); the floor and the top may then fall between
    # grid lines (when H / 2 is not a whole number of cells).
    y_s = math.ceil((2 * h + H / 2) / h - 1e-9) * h
    y_b = y_s - H / 2  # floor
    y_t = y_s + H / 2  # top of the soil
    plated = load in ("plate", "rigid_plate")
    top = y_t + (PLATE_THICKNESS if plated else 0.0)
    extent_x = x_r + travel + 3 * h
    extent_y = top + 4 * h
    n_cells = round(extent_x / h), round(extent_y / h)
    extent_x, extent_y = n_cells[0] * h, n_cells[1] * h
    refine = ""
    top_cell = h  # the height of the cells in the soil's top row
    if refine_plane is not None:  # the coarse cells either side of the plane, graded outside
        refine = (f"  refine:\n    - {{axis: y, from: {fmt(y_s - h)}, to: {fmt(y_s + h)}, "
                  f"cell_size: {fmt(refine_plane)}}}\n")
        # the grid's rule: k halvings in the band, one fewer per coarse cell beyond it
        away = math.floor((y_t - 1e-9) / h) - round((y_s + h) / h) + 1
        top_cell = h / 2 ** max(0, k - away)
    ramp = 0.0 if geostatic else 0.05  # with geostatic stresses the loads act at once
    drive = f", velocity: [{{time: [0, {fmt(drive_ramp)}], value: [0, {fmt(speed)}]}}, 0]"
    law = (f"    law: drucker_prager\n    density: {fmt(DENSITY)}\n"
           f"    youngs_modulus: {fmt(YOUNGS_MODULUS)}\n    poisson_ratio: {fmt(POISSON_RATIO)}\n"
           f"    friction_angle: {fmt(FRICTION_ANGLE)}\n    dilatancy_angle: 0\n    cohesion: 0\n"
           f"    cone: {cone}\n")
    if softening:
        law += ("    residual_friction_angle: 28\n    softening_start: 0.02\n"
                "    softening_end: 0.2\n    band_width: 0.02\n")
    s = f"""# Direct shear, Model {model} (width x height {w_cm} x {h_cm} cm), written by generate.py
# (edit the template there, not this file). Load: {load}; cone: {cone}; softening: {'on' if softening else 'off'};
# cell {fmt(h)} m, {ppc} x {ppc} particles per cell. Lower half driven at {fmt(speed)} m/s for {fmt(shear_time)} s.
tsuchi: 1
title: direct shear Model {model}
dimension: 2
grid:
  origin: [0, 0]
  extent: [{fmt(extent_x)}, {fmt(extent_y)}]
  cell_size: {fmt(h)}
{refine}shape_function: {{type: gimp, variant: uGIMP}}
{"volumetric_strain: nodal_average" + chr(10) if volumetric_strain == "nodal_average" else ""}materials:
  - name: sand
{law}"""
    if plated:
        s += (f"  - {{name: plate, law: linear_elastic, density: {fmt(PLATE_DENSITY)}, "
              f"youngs_modulus: 1.0e8, poisson_ratio: 0.2}}\n")
    initial = ""
    if geostatic:  # K0 = 1 - sin(phi), the default of initial_stress
        initial = (f",\n     initial_stress: {{type: geostatic, surface: {fmt(y_t)}, "
                   f"surcharge: {fmt(NORMAL_STRESS)}, gravity: {fmt(G)}}}")
    lower_box = f"box: {{min: [{fmt(x_l)}, {fmt(y_b)}], max: [{fmt(x_r)}, {fmt(y_s)}]}}"
    upper_box = f"box: {{min: [{fmt(x_l)}, {fmt(y_s)}], max: [{fmt(x_r)}, {fmt(y_t)}]}}"
    if fields == "two":  # each half of the specimen on a velocity field of its own
        s += f"""bodies:
  - {{name: lower_soil, material: sand, particles_per_cell: {ppc}, velocity_field: lower, {lower_box}{initial}}}
  - {{name: upper_soil, material: sand, particles_per_cell: {ppc}, velocity_field: upper, {upper_box}{initial}}}
"""
    else:
        s += f"""bodies:
  - {{name: specimen, material: sand, particles_per_cell: {ppc}, box: {{min: [{fmt(x_l)}, {fmt(y_b)}], max: [{fmt(x_r)}, {fmt(y_t)}]}}{initial}}}
"""
    if plated and mode == "constant_volume":
        raise SystemExit("--mode constant_volume holds the top with a wall: use --load pressure")
    if plated and geostatic:
        raise SystemExit("--geostatic is for --load pressure (the plate has no initial stress)")
    if load == "plate":
        s += (f"  - {{name: plate, material: plate, particles_per_cell: {ppc}, "
              + ("velocity_field: upper, " if fields == "two" else "")
              + f"box: {{min: [{fmt(x_l)}, {fmt(y_t)}], max: [{fmt(x_r)}, {fmt(top)}]}}}}\n")
    if load == "rigid_plate":  # held in x with the upper half; the walls do not act on it
        s += (f"  - {{name: plate, material: plate, particles_per_cell: {ppc}, "
              f"box: {{min: [{fmt(x_l)}, {fmt(y_t)}], max: [{fmt(x_r)}, {fmt(top)}]}},\n"
              f"     rigid: {{hold: [x]}}}}\n")
        s += ("contact:\n"
              f"  - {{bodies: [plate, {'upper_soil' if fields == 'two' else 'specimen'}], "
              f"friction: {fmt(plate_friction)}}}\n")
    upper = ", velocity_field: upper" if fields == "two" else ""
    lower = ", velocity_field: lower" if fields == "two" else ""
    s += "conditions:  # in both stages: the upper half, the load, the probe\n"
    if fields == "two":
        # Each half's walls act on its own half's soil and reach a cell past the plane (its
        # soil maps to the node row beyond the plane too); each lip holds the other half's soil
        # (the upper soil over the lower half's lip on the left, the lower soil under the upper
        # half's lip on the right), half the gap off the plane.
        s += wall("upper_left", [x_l, y_s - h_p], [0, extent_y - y_s + h_p], [1, 0], upper)[4:]
        s += wall("upper_right", [x_r, y_s - h_p], [0, extent_y - y_s + h_p], [-1, 0], upper)[4:]
    else:
        # Where the soil moves away from a wall at the plane, that wall reaches the plane and
        # keeps the soil in; where it would drag the other half's soil, it ends gap / 2 short.
        # The upper right one holds only its own half's soil: not the band material the lower
        # half drags past its end (the lower left one has none: the upper soil does not move).
        s += wall("upper_left", [x_l, y_s], [0, extent_y - y_s], [1, 0])[4:]
        s += wall("upper_right", [x_r, y_s + gap / 2], [0, extent_y - y_s - gap / 2], [-1, 0],
                  OWN)[4:]
    # The lips start half a cell beyond the specimen's ends, so that at rest they hold no node
    # of the specimen's corners (the soil there rests on soil, not on the box).
    s += wall("upper_lip", [x_r + h / 2, y_s + gap / 2], [travel + 2 * h, 0], [0, -1], lower)[4:]
    s += (f"  - {{name: gravity, type: gravity, acceleration: [0, {fmt(-G)}], "
          f"amplitude: {{half_cosine_ramp: {fmt(ramp)}}}}}\n")
    pressure = ""
    if load == "pressure":
        pressure = (f"  - {{name: pressure, type: traction, traction: [0, {fmt(-NORMAL_STRESS)}], surface: y_max,\n"
                    f"     box_min: [{fmt(x_l)}, {fmt(y_t - top_cell / ppc)}], box_max: [{fmt(x_r)}, {fmt(y_t)}], "
                    f"amplitude: {{half_cosine_ramp: {fmt(ramp)}}}}}\n")
    if mode == "constant_pressure":
        s += pressure
    s += (f"  - {{name: probe, type: shear_plane, plane_y: {fmt(y_s)}, x_min: {fmt(x_l)}, "
          f"x_max: {fmt(x_r)}}}\n")
    lower_wall = H / 2 + h_p if fields == "two" else H / 2 - gap / 2
    floor_corner = [x_l - 2 * h, y_b]
    floor_edge = [W + travel + 4 * h, 0]
    lip_corner = [x_l - travel - 2 * h, y_s - gap / 2]
    lip_edge = [travel + 1.5 * h, 0]
    s += f"""stages:
  - name: consolidation  # the lower half held, damped, until at rest
    duration: 0.5
    min_duration: {fmt(max(2 * ramp, 0.05))}
    energy_ratio: 1.0e-4
    conditions:
"""
    s += wall("held_floor", floor_corner, floor_edge, [0, 1], ", contact: no_slip" + lower)
    s += wall("held_left", [x_l, y_b], [0, lower_wall], [1, 0], lower)
    s += wall("held_right", [x_r, y_b], [0, lower_wall if fields == "two" else H / 2], [-1, 0], lower)
    s += wall("held_lip", lip_corner, lip_edge, [0, 1], upper)
    s += "      - {name: damping, type: local_damping, coefficient: 0.7}\n"
    if mode == "constant_volume":  # the load acts while consolidating only
        s += "".join("    " + line + "\n" for line in pressure.splitlines())
    s += f"""  - name: shearing  # the lower half driven, undamped
    duration: {fmt(shear_time)}
    conditions:
"""
    s += wall("lower_floor", floor_corner, floor_edge, [0, 1], ", contact: no_slip" + lower + drive)
    s += wall("lower_left", [x_l, y_b], [0, lower_wall], [1, 0], lower + drive)
    s += wall("lower_right", [x_r, y_b], [0, lower_wall if fields == "two" else H / 2], [-1, 0],
              lower + drive)
    s += wall("lower_lip", lip_corner, lip_edge, [0, 1], upper + drive)
    if mode == "constant_volume":  # JGS 0561: the top held at its consolidated height
        s += wall("top", [x_l, y_t + h], [W, 0], [0, -1], ", place: on_contact" + upper)
    s += f"""time: {{courant: 0.5}}
output: {{field_interval: 0.05, series_interval: 0.002}}
"""
    return s


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", choices=SIZES, help="one model (default: all seven)")
    ap.add_argument("--cell", type=float, default=0.02, help="cell size [m]")
    ap.add_argument("--ppc", type=int, default=2, help="particles per cell per direction")
    ap.add_argument("--load", choices=["pressure", "plate", "rigid_plate"], default="pressure")
    ap.add_argument("--plate-friction", type=float, default=0.5,
                    help="Coulomb coefficient between a rigid plate and the soil")
    ap.add_argument("--cone", choices=["plane_strain", "compression"], default="plane_strain")
    ap.add_argument("--softening", action="store_true", help="peak-to-residual softening")
    ap.add_argument("--mode", choices=["constant_pressure", "constant_volume"],
                    default="constant_pressure",
                    help="JGS 0560 (the load stays) or JGS 0561 (the top's height is held)")
    ap.add_argument("--drive-ramp", type=float, default=0.01,
                    help="time over which the drive reaches its speed [s]")
    ap.add_argument("--geostatic", action="store_true",
                    help="start from geostatic stresses with K0 = 1 - sin(phi) (loads at once)")
    ap.add_argument("--volumetric-strain", choices=["particle", "nodal_average"], default="particle",
                    help="nodal_average: the core's anti-locking option")
    ap.add_argument("--gap", type=float, default=None,
                    help="gap between the halves at the plane [m] (default: a quarter cell)")
    ap.add_argument("--fields", choices=["one", "two"], default="one",
                    help="one: one velocity field, the walls that would drag the other half's "
                         "soil ending short of the plane (default); two: each half of the "
                         "specimen on a velocity field of its own, each half's walls acting on "
                         "its own soil only and reaching past the plane")
    ap.add_argument("--refine-plane", type=float, default=None,
                    help="cells of this height [m] (the cell size halved a whole number of "
                         "times) in the coarse cells either side of the shear plane, graded "
                         "outside them (grid.refine); the default gap is a quarter of it")
    ap.add_argument("--out", default=HERE, help="folder to write into")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    for model in [a.model] if a.model else SIZES:
        path = os.path.join(a.out, f"model_{model}.yaml")
        with open(path, "w") as f:
            f.write(scenario(model, a.cell, a.ppc, a.load, a.cone, a.softening, a.geostatic,
                             a.mode, a.drive_ramp, a.volumetric_strain, a.gap,
                             a.fields, a.refine_plane, a.plate_friction))
        print(path)


if __name__ == "__main__":
    main()
