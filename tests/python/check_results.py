"""The Python package `tsuchi` (share/python/tsuchi) on real output (docs/user-guide.md,
"Output"): a 2-D shear box of rigid walls, a traction, gravity, local damping and the
shear_plane probe; the 2-D rigid disk rolling on an incline in contact (a rigid body, a
contact, a velocity condition); the 3-D rigid ball on a block; and the report's triaxial
element tests. For each: every column that the package gives equals the CSV file's cell
read by the csv module, every field at every output equals the HDF5 dataset fields.xdmf
names (h5py), every rigid outline that of bodies.xdmf, every column has a unit in the CSVW
sidecar (the ones the conditions declare checked by name), and numpy.genfromtxt(names=True)
keeps every column name. Then the errors for folders that are no result, and the package as
`cmake --install` puts it: `import tsuchi` from the prefix, and the installed plot script
of `tsuchi element-test` finding it.
Usage: check_results.py BUILD_DIR SOURCE_DIR WORK_DIR"""
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

import h5py
import numpy as np

build, source, work = (os.path.abspath(a) for a in sys.argv[1:4])
sys.path.insert(0, os.path.join(source, "share", "python"))
import tsuchi  # noqa: E402

tsuchi_app = os.path.join(build, "bin", "tsuchi")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
env = dict(os.environ, OMP_NUM_THREADS="1")


def scenario(name, text_edits, path):
    """A copy of scenario `path` with regular-expression edits, into the work folder."""
    with open(os.path.join(source, path)) as f:
        text = f.read()
    for pattern, replacement in text_edits:
        text, n = re.subn(pattern, replacement, text, flags=re.M)
        assert n, f"{path}: no {pattern!r}"
    out = os.path.join(work, name + ".yaml")
    with open(out, "w") as f:
        f.write(text)
    return out


def run(name, file):
    out = os.path.join(work, name)
    subprocess.run([tsuchi_app, "run", file, "--out", out, "--quiet"], check=True, env=env)
    return out


def check_table(table, path):
    """The Table equals the file read by csv, cell for cell; its sidecar is CSVW and gives
    every column a unit; genfromtxt keeps the names."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    assert table.names == header, (table.names, header)
    with open(path + "-metadata.json") as f:
        meta = json.load(f)
    assert meta["@context"] == "http://www.w3.org/ns/csvw", meta["@context"]
    assert meta["url"] == os.path.basename(path), meta["url"]
    columns = meta["tableSchema"]["columns"]
    assert [c["name"] for c in columns] == header
    for c in columns:
        assert c["titles"] == c["name"] and c["datatype"] in ("double", "integer"), c
        assert c["schema:unitText"], f"{path}: column {c['name']} has no unit"
        assert c["dc:description"], f"{path}: column {c['name']} has no description"
        assert table.units[c["name"]] == c["schema:unitText"]
    for k, name in enumerate(header):
        integer = columns[k]["datatype"] == "integer"
        raw = np.array([int(r[k]) if integer else float(r[k]) for r in body])
        assert table[name].dtype == (np.int64 if integer else np.float64), (name, table[name].dtype)
        assert np.array_equal(table[name], raw, equal_nan=not integer), f"{path}: {name} differs"
    named = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8")
    assert list(named.dtype.names) == header, (named.dtype.names, header)
    return len(body)


def check_run(out, dimension, expected_units):
    r = tsuchi.open(out)
    assert isinstance(r, tsuchi.Run) and r.dimension == dimension, r
    rows = check_table(r.series, os.path.join(out, "series.csv"))
    rows += check_table(r.reactions, os.path.join(out, "reactions.csv"))
    units = {**r.series.units, **r.reactions.units}
    for column, unit in expected_units.items():
        assert units[column] == unit, (out, column, units[column], unit)
    # the fields: every dataset fields.xdmf names, at every output, as h5py reads it
    root = ElementTree.parse(os.path.join(out, "fields.xdmf")).getroot()
    grids = root.find("Domain").find("Grid").findall("Grid")
    assert len(grids) == len(r.times) > 1, (len(grids), len(r.times))
    arrays = 0
    for k, grid in enumerate(grids):
        file = None
        items = [("position", grid.find("Geometry"))] + [(a.get("Name"), a) for a in grid.findall("Attribute")]
        assert list(r.fields(index=k)) == [n for n, _ in items]
        for name, element in items:
            file, dataset = element.find("DataItem").text.split(":/")
            with h5py.File(os.path.join(out, file), "r") as h5:
                raw, unit = h5[dataset][()], h5[dataset].attrs["units"]
                assert r.times[k] == h5.attrs["time"] and r.steps[k] == h5.attrs["step"]
            assert unit, f"{file}: {dataset} has no unit"
            assert r.fields(index=k)[name] == unit, (name, unit)
            assert np.array_equal(r.field(name, index=k), raw, equal_nan=raw.dtype.kind == "f"), (k, name)
            arrays += 1
        assert np.array_equal(r.field("stress", time=float(r.times[k]) + 1e-12), r.field("stress", index=k))
    assert r.fields()["stress"] == "Pa" and r.fields()["position"] == "m"
    assert np.array_equal(r.field("velocity"), r.field("velocity", index=len(r.times) - 1))
    outlines = 0
    bodies = os.path.join(out, "bodies.xdmf")
    if os.path.exists(bodies):
        for collection in ElementTree.parse(bodies).getroot().find("Domain").findall("Grid"):
            full = collection.get("Name")
            prefix = "rigid body " if full.startswith("rigid body ") else "rigid wall "
            assert full.startswith(prefix), full
            body = r.bodies[full[len(prefix):]]
            assert body.kind == prefix.strip(), (body.kind, full)
            for k, grid in enumerate(collection.findall("Grid")):
                points, cells = body.outline(index=k)
                for got, element in ((points, grid.find("Geometry")), (cells, grid.find("Topology"))):
                    file, dataset = element.find("DataItem").text.split(":/")
                    with h5py.File(os.path.join(out, file), "r") as h5:
                        assert np.array_equal(got, h5[dataset][()]), (body.name, k, dataset)
                outlines += 1
    grids = 0
    if os.path.exists(os.path.join(out, "grid.xdmf")):  # output.grid: the nodal arrays
        for k in range(len(r.times)):
            with h5py.File(os.path.join(out, f"fields_{k:06d}.h5"), "r") as h5:
                for name in ("mass", "velocity", "force", "x", "y"):
                    assert np.array_equal(r.grid(name, index=k), h5["grid_" + name][()]), name
            grids += 1
        try:
            r.grid("pressure")
            raise AssertionError("a grid array that is none was read")
        except KeyError:
            pass
    print(f"{os.path.basename(out)}: {rows} CSV rows, {arrays} field arrays, {outlines} outlines, "
          f"{grids} grids "
          f"as in the files; every column with a unit")


# A 2-D shear box of rigid walls (share/scenarios/examples/shear_box.yaml), 0.01 s of each stage
box = scenario("box", [(r"duration: 0.3$", "duration: 0.01"), (r"min_duration: 0.06", "min_duration: 0"),
                       (r"duration: 0.5$", "duration: 0.01"),
                       (r"^output: .*", "output: {field_interval: 0.005, series_interval: 0.001, "
                                        "grid: true}")],
               "share/scenarios/examples/shear_box.yaml")
check_run(run("box", box), 2, {
    "time": "s", "step": "1", "kinetic_energy": "J/m", "mass": "kg/m", "momentum_x": "kg m/s/m",
    "upper_left_force_x": "N/m", "upper_left_normal": "N/m", "upper_left_displacement_x": "m",
    "gravity_force_y": "N/m", "pressure_force_y": "N/m", "damping_force_x": "N/m",
    "probe_tau_left": "Pa", "probe_sigma_n_plane": "Pa", "probe_displacement": "m",
    "probe_top_displacement": "m", "probe_energy_ratio": "1"})
# the rolling disk (a rigid body in contact with an MPM incline), its first 0.02 s
disk = scenario("disk", [(r"^time: \{duration: [0-9.]+", "time: {duration: 0.02"),
                         (r"^output: \{field_interval: [0-9.]+", "output: {field_interval: 0.005")],
                "share/scenarios/verification/rigid_disk_rolling.yaml")
check_run(run("disk", disk), 2, {
    "base_force_y": "N/m", "disk_force_x": "N/m", "disk_moment_z": "N m/m", "disk_position_x": "m",
    "disk_rotation": "rad", "contact_disk_incline_force_x": "N/m",
    "contact_disk_incline_friction_work": "J/m"})
# the 3-D rigid ball on a block, 0.03 s
ball = scenario("ball", [(r"duration: 0.06", "duration: 0.03")], "tests/scenarios/ball_on_block_3d.yaml")
check_run(run("ball", ball), 3, {
    "kinetic_energy": "J", "mass": "kg", "momentum_z": "kg m/s", "velocity0_force_z": "N",
    "ball_moment_x": "N m", "ball_rotation_z": "rad", "contact_block_ball_friction_work": "J"})

# element tests: the report's triaxial tests, 40 steps each
tests_file = scenario("triaxial", [(r"steps: 400", "steps: 40")], "share/element_tests/report_triaxial.yaml")
tests_out = os.path.join(work, "triaxial")
subprocess.run([tsuchi_app, "element-test", tests_file, "--out", tests_out, "--no-plot"], check=True, env=env)
tests = tsuchi.open(tests_out)
assert isinstance(tests, tsuchi.ElementTests), tests
assert tests.names == ["triaxial_10kPa", "triaxial_20kPa", "triaxial_30kPa"], tests.names
for name, table in tests.items():
    assert check_table(table, os.path.join(tests_out, name + ".csv")) == 41
    assert table.units["stress_yy"] == "Pa" and table.units["q"] == "Pa"
    assert table.units["axial_strain"] == "1" and table.units["equivalent_plastic_strain"] == "1"
print(f"element tests: {len(tests)} tables as in the files, every column with a unit")

# folders that are no result: a clear error saying what is missing
for folder, error, text in ((os.path.join(work, "missing"), FileNotFoundError, "no such folder"),
                            (work, FileNotFoundError, "not a Tsuchi result folder"),
                            (box, NotADirectoryError, "not a Tsuchi result folder")):
    try:
        tsuchi.open(folder)
        raise AssertionError(f"{folder}: no error")
    except error as e:
        assert text in str(e), str(e)
r = tsuchi.open(os.path.join(work, "box"))
for call, error, text in ((lambda: r.field("nothing"), KeyError, "the fields: position, "),
                          (lambda: r.series["nothing"], KeyError, "its columns: time, step"),
                          (lambda: r.field("stress", index=99), IndexError, "outputs (0 to ")):
    try:
        call()
        raise AssertionError("no error")
    except error as e:
        assert text in str(e), str(e)

# installed: `import tsuchi` from the prefix's site directory, and element-test's plots
prefix = os.path.join(work, "prefix")
subprocess.run(["cmake", "--install", build, "--prefix", prefix], check=True, stdout=subprocess.DEVNULL)
# the package's copies: <prefix>/share/tsuchi/python and the site directory (where these differ)
copies = sorted(os.path.relpath(folder, prefix) for folder, _, files in os.walk(prefix)
                if os.path.basename(folder) == "tsuchi" and "__init__.py" in files)
shared = os.path.join("share", "tsuchi", "python", "tsuchi")
assert shared in copies and len(copies) <= 2, copies
site = os.path.dirname(([c for c in copies if c != shared] or copies)[0])
found = subprocess.run([sys.executable, "-c", "import tsuchi; print(tsuchi.__file__)"], check=True,
                       capture_output=True, text=True, cwd=work,
                       env=dict(env, PYTHONPATH=os.path.join(prefix, site))).stdout.strip()
assert found.startswith(os.path.join(prefix, site)), found
plotted = os.path.join(work, "installed_triaxial")
subprocess.run([os.path.join(prefix, "bin", "tsuchi"), "element-test", tests_file, "--out", plotted],
               check=True, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
assert os.path.isfile(os.path.join(plotted, "element_tests.png")), "the installed plot script failed"
print(f"installed: import tsuchi from <prefix>/{site}; the installed element-test plots found it")
print("python package: every output read as the files hold it")
