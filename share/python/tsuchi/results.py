"""Reading Tsuchi's output folders: the CSV tables with their CSVW sidecars, the particle
fields through fields.xdmf and the HDF5 files it names, the outlines of rigid bodies and
rigid walls through bodies.xdmf, and the CSV files of element tests."""
import builtins
import csv
import json
import os
import xml.etree.ElementTree as ElementTree
from collections.abc import Mapping

import numpy as np

__all__ = ["open", "read_table", "Run", "ElementTests", "Table", "Outline"]

SIDECAR = "-metadata.json"  # <file>.csv-metadata.json, the W3C CSVW name


class Table(Mapping):
    """One CSV file Tsuchi wrote, by column: ``table["time"]`` is a numpy array (float64;
    int64 for the sidecar's integer columns, such as ``step``), in the file's row order.

    Attributes: ``path``; ``names`` (the columns in the file's order); ``units`` and
    ``descriptions`` (column -> text, from the sidecar ``<path>-metadata.json``: the SI unit,
    "1" for a pure number, "" where none is declared or the file has no sidecar); ``title``;
    ``metadata`` (the sidecar as a dict, None without one). ``nan`` cells read as NaN.
    """

    def __init__(self, path):
        self.path = os.fspath(path)
        if not os.path.isfile(self.path):
            raise FileNotFoundError(f"{self.path}: no such file")
        with builtins.open(self.path, newline="") as f:
            rows = list(csv.reader(f))
        if not rows:
            raise ValueError(f"{self.path}: empty, not a Tsuchi CSV file (it has a header row)")
        self.names = rows[0]
        self.metadata = None
        self.units = {n: "" for n in self.names}
        self.descriptions = {n: "" for n in self.names}
        self.title = ""
        integer = set()
        sidecar = self.path + SIDECAR
        if os.path.isfile(sidecar):
            with builtins.open(sidecar) as f:
                self.metadata = json.load(f)
            columns = self.metadata.get("tableSchema", {}).get("columns", [])
            described = [c.get("name") for c in columns]
            if described != self.names:
                raise ValueError(f"{sidecar} describes the columns {described}, but "
                                 f"{self.path} has {self.names}")
            for c in columns:
                self.units[c["name"]] = c.get("schema:unitText", "")
                self.descriptions[c["name"]] = c.get("dc:description", "")
                if c.get("datatype") == "integer":
                    integer.add(c["name"])
            self.title = self.metadata.get("dc:title", "")
        body = rows[1:]
        for line, row in enumerate(body, start=2):
            if len(row) != len(self.names):
                raise ValueError(f"{self.path}:{line}: {len(row)} cells under a header of "
                                 f"{len(self.names)} columns")
        self._columns = {}
        for k, name in enumerate(self.names):
            cells = [row[k] for row in body]
            if name in integer:
                self._columns[name] = np.array([int(c) for c in cells], dtype=np.int64)
            else:
                self._columns[name] = np.array([float(c) for c in cells], dtype=np.float64)

    def __getitem__(self, name):
        try:
            return self._columns[name]
        except KeyError:
            raise KeyError(f"{self.path} has no column {name!r}; its columns: "
                           f"{', '.join(self.names)}") from None

    def __iter__(self):
        return iter(self.names)

    def __len__(self):
        return len(self.names)

    @property
    def rows(self):
        """The number of rows (below the header)."""
        return len(self._columns[self.names[0]]) if self.names else 0

    def __repr__(self):
        return f"<tsuchi.Table {self.path}: {self.rows} rows x {len(self.names)} columns>"


def read_table(path):
    """The CSV file `path` (series.csv, reactions.csv, an element test's <name>.csv) as a
    Table, with the units of its sidecar `path`-metadata.json where it has one."""
    return Table(path)


def _index(times, time, index, what):
    """The output index of `index` (negative counts from the end) or of the output nearest
    `time`; the last one when neither is given."""
    if len(times) == 0:
        raise ValueError(f"{what} has no outputs")
    if time is not None and index is not None:
        raise ValueError("give either time or index, not both")
    if time is not None:
        return int(np.argmin(np.abs(np.asarray(times) - time)))
    k = -1 if index is None else int(index)
    if not -len(times) <= k < len(times):
        raise IndexError(f"output index {index} of {what}, which has {len(times)} outputs "
                         f"(0 to {len(times) - 1})")
    return k % len(times)


def _data_item(element, folder, xdmf):
    """(HDF5 file, dataset) of an XDMF DataItem `file.h5:/dataset` under `element`."""
    item = element.find("DataItem")
    if item is None or item.get("Format") != "HDF" or ":/" not in (item.text or ""):
        raise ValueError(f"{xdmf}: a {element.tag} without an HDF DataItem 'file.h5:/dataset'")
    file, _, dataset = item.text.strip().partition(":/")
    return os.path.join(folder, file), "/" + dataset


def _read_dataset(file, dataset):
    import h5py

    if not os.path.isfile(file):
        raise FileNotFoundError(f"{file}: named by the XDMF index but missing")
    with h5py.File(file, "r") as h5:
        return h5[dataset][()]


def _temporal_grids(collection):
    """(time, step, uniform grid) of each grid of an XDMF temporal collection."""
    out = []
    for grid in collection.findall("Grid"):
        name = grid.get("Name", "")
        step = int(name[5:]) if name.startswith("step ") and name[5:].isdigit() else -1
        out.append((float(grid.find("Time").get("Value")), step, grid))
    return out


def _parse_xdmf(xdmf):
    root = ElementTree.parse(xdmf).getroot()
    domain = root.find("Domain")
    if domain is None:
        raise ValueError(f"{xdmf}: no Domain, not an XDMF index Tsuchi wrote")
    info = {i.get("Name"): i.get("Value") for i in domain.findall("Information")}
    return info, domain.findall("Grid")


class Outline:
    """A rigid body's or a rigid wall's outline at each field output (bodies.xdmf): ``name``,
    ``kind`` ("rigid body" or "rigid wall"), ``times``, ``steps``, ``topology`` (2-D:
    "Polygon" for a body, "Polyline" for a wall's segment; 3-D: "Hexahedron" or
    "Quadrilateral")."""

    def __init__(self, name, kind, grids, folder, xdmf):
        self.name, self.kind = name, kind
        self._folder, self._xdmf = folder, xdmf
        self._grids = grids
        self.times = np.array([t for t, _, _ in grids])
        self.steps = np.array([s for _, s, _ in grids], dtype=np.int64)
        self.topology = grids[0][2].find("Topology").get("TopologyType") if grids else ""

    def outline(self, time=None, index=None):
        """(points, cells) at the output `index` or nearest `time` (default: the last):
        points [m], one row of x, y, z each (z = 0 in 2-D); cells, one row of point indices
        each (2-D: one polygon, or a wall's segment)."""
        k = _index(self.times, time, index, f"{self.kind} {self.name!r}")
        grid = self._grids[k][2]
        points = _read_dataset(*_data_item(grid.find("Geometry"), self._folder, self._xdmf))
        cells = _read_dataset(*_data_item(grid.find("Topology"), self._folder, self._xdmf))
        return points, cells

    def __repr__(self):
        return f"<tsuchi.Outline {self.kind} {self.name!r}: {len(self.times)} outputs, {self.topology}>"


class Run:
    """The output folder of `tsuchi run`.

    ``series`` and ``reactions`` are Tables (series.csv, reactions.csv; ``reactions`` is None
    where no condition reports values); ``times`` and ``steps`` those of the field outputs;
    ``fields()`` the field names with their units; ``field(name, time=..., index=...)`` one
    field at one output as a numpy array (one row per particle); ``bodies`` the rigid bodies
    by name; ``info`` what fields.xdmf says of the run (``scenario``, ``dimension``,
    ``conventions``, ``units``), ``title`` and ``dimension`` from it.
    """

    def __init__(self, folder):
        self.path = os.fspath(folder)
        self._series = self._reactions = None
        self._snapshots = []  # (time, step, {field: (file, dataset)})
        self.info = {}
        xdmf = os.path.join(self.path, "fields.xdmf")
        if os.path.isfile(xdmf):
            self.info, grids = _parse_xdmf(xdmf)
            particles = [g for g in grids if g.get("Name") == "particles"]
            if not particles:
                raise ValueError(f"{xdmf}: no grid 'particles', not an index Tsuchi wrote")
            for time, step, grid in _temporal_grids(particles[0]):
                data = {"position": _data_item(grid.find("Geometry"), self.path, xdmf)}
                for a in grid.findall("Attribute"):
                    data[a.get("Name")] = _data_item(a, self.path, xdmf)
                self._snapshots.append((time, step, data))
        elif not os.path.isfile(os.path.join(self.path, "series.csv")):
            raise FileNotFoundError(f"{self.path}: neither fields.xdmf nor series.csv, not the "
                                    "output folder of a Tsuchi run")
        self.times = np.array([t for t, _, _ in self._snapshots])
        self.steps = np.array([s for _, s, _ in self._snapshots], dtype=np.int64)
        self.title = self.info.get("scenario", "")
        self.dimension = int(self.info["dimension"]) if "dimension" in self.info else None
        self._bodies = None

    @property
    def series(self):
        """series.csv as a Table: time, step, dt, energies, mass, momentum, stage."""
        if self._series is None:
            self._series = Table(os.path.join(self.path, "series.csv"))
        return self._series

    @property
    def reactions(self):
        """reactions.csv as a Table (columns <condition>_<value>), or None where the run has
        none (no condition reports values)."""
        path = os.path.join(self.path, "reactions.csv")
        if self._reactions is None and os.path.isfile(path):
            self._reactions = Table(path)
        return self._reactions

    def _snapshot(self, time, index):
        return self._snapshots[_index(self.times, time, index, f"{self.path}/fields.xdmf")]

    def fields(self, time=None, index=None):
        """{field name: unit} of the fields at the output `index` or nearest `time` (default:
        the last), as fields.xdmf names them (``position`` first); the units are the HDF5
        datasets' ``units`` attributes ("" where none is declared)."""
        import h5py

        _, _, data = self._snapshot(time, index)
        out = {}
        for name, (file, dataset) in data.items():
            if not os.path.isfile(file):
                raise FileNotFoundError(f"{file}: named by fields.xdmf but missing")
            with h5py.File(file, "r") as h5:
                unit = h5[dataset].attrs.get("units", "")
            out[name] = unit.decode() if isinstance(unit, bytes) else str(unit)
        return out

    def field(self, name, time=None, index=None):
        """Field `name` at the output `index` (0 the first, -1 the last) or at the output
        nearest `time` [s] (default: the last) as a numpy array, one row per particle:
        vectors with 3 columns (z = 0 in 2-D), stress and strain with 6 (xx, yy, zz, xy, yz,
        xz), deformation_gradient with 9 (row-major F_ij)."""
        t, _, data = self._snapshot(time, index)
        if name not in data:
            raise KeyError(f"no field {name!r} at t = {t:g} s in {self.path}/fields.xdmf; the "
                           f"fields: {', '.join(data)}")
        return _read_dataset(*data[name])

    def grid(self, name, time=None, index=None):
        """The background grid at the output `index` or nearest `time` (output.grid: true;
        grid.xdmf): ``name`` "mass" (one value per node [kg; kg/m in 2-D]), "velocity" or
        "force" (3 columns, z = 0 in 2-D), nodes x fastest; or "x", "y", "z": the node
        coordinates along that axis [m]."""
        _, _, data = self._snapshot(time, index)
        file = next(iter(data.values()))[0]  # the output's HDF5 file
        import h5py

        with h5py.File(file, "r") as h5:
            if "grid_" + name not in h5:
                raise KeyError(f"no grid {name!r} in {file}: the run wrote no grid (output.grid: "
                               f"true writes it) or there is no such array (mass, velocity, force, "
                               f"x, y, z)")
            return h5["grid_" + name][()]

    @property
    def bodies(self):
        """{name: Outline} of bodies.xdmf, the rigid bodies and rigid walls (empty where the run
        has neither)."""
        if self._bodies is None:
            self._bodies = {}
            xdmf = os.path.join(self.path, "bodies.xdmf")
            if os.path.isfile(xdmf):
                _, grids = _parse_xdmf(xdmf)
                for g in grids:
                    name, kind = g.get("Name", ""), ""
                    for prefix in ("rigid body ", "rigid wall "):
                        if name.startswith(prefix):
                            name, kind = name[len(prefix):], prefix.strip()
                            break
                    self._bodies[name] = Outline(name, kind, _temporal_grids(g), self.path, xdmf)
        return self._bodies

    def __repr__(self):
        return (f"<tsuchi.Run {self.path}: {self.title!r}, {len(self.times)} field outputs, "
                f"{self.series.rows} series rows>")


class ElementTests(Mapping):
    """The output folder of `tsuchi element-test`: test name -> Table of its <name>.csv
    (step, strains, stresses, p, q, s, t, axial and volumetric strain, state variables).
    The tests are those with a sidecar <name>.csv-metadata.json, by name."""

    def __init__(self, folder):
        self.path = os.fspath(folder)
        self._tables = {}
        for entry in sorted(os.listdir(self.path)):
            if not entry.endswith(".csv" + SIDECAR):
                continue
            with builtins.open(os.path.join(self.path, entry)) as f:
                csv_name = json.load(f).get("url", entry[:-len(SIDECAR)])
            if os.path.isfile(os.path.join(self.path, csv_name)):
                self._tables[csv_name[:-len(".csv")]] = None  # read when asked for
        if not self._tables:
            raise FileNotFoundError(f"{self.path}: no <test>.csv with a <test>.csv{SIDECAR}, "
                                    "not the output folder of Tsuchi element tests")

    @property
    def names(self):
        """The tests' names."""
        return list(self._tables)

    def __getitem__(self, name):
        if name not in self._tables:
            raise KeyError(f"no element test {name!r} in {self.path}; the tests: "
                           f"{', '.join(self._tables)}")
        if self._tables[name] is None:
            self._tables[name] = Table(os.path.join(self.path, name + ".csv"))
        return self._tables[name]

    def __iter__(self):
        return iter(self._tables)

    def __len__(self):
        return len(self._tables)

    def __repr__(self):
        return f"<tsuchi.ElementTests {self.path}: {', '.join(self._tables)}>"


def open(folder):
    """The Tsuchi result folder `folder`: a Run for the output of `tsuchi run` (it has
    fields.xdmf or series.csv), ElementTests for that of `tsuchi element-test` (<test>.csv
    files with their sidecars). FileNotFoundError where the folder is missing or holds
    neither; NotADirectoryError for a file."""
    folder = os.fspath(folder)
    if not os.path.exists(folder):
        raise FileNotFoundError(f"{folder}: no such folder")
    if not os.path.isdir(folder):
        raise NotADirectoryError(f"{folder}: a file, not a Tsuchi result folder")
    if any(os.path.isfile(os.path.join(folder, f)) for f in ("fields.xdmf", "series.csv")):
        return Run(folder)
    try:
        return ElementTests(folder)
    except FileNotFoundError:
        raise FileNotFoundError(
            f"{folder} is not a Tsuchi result folder: it has neither fields.xdmf nor series.csv "
            f"(what `tsuchi run` writes) nor <test>.csv with <test>.csv{SIDECAR} (what "
            "`tsuchi element-test` writes)") from None
