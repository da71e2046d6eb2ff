"""meshio (Debian python3-meshio) reads a Tsuchi output folder's fields.xdmf: one vertex cell
per particle, and at every time every point array equal to the HDF5 dataset (h5py). Its
time-series reader keeps the first time's positions, so the positions are checked as a point
array. Usage: check_meshio.py OUTPUT_DIR"""
import os
import sys

import h5py
import meshio
import numpy as np

out = sys.argv[1]
with meshio.xdmf.TimeSeriesReader(os.path.join(out, "fields.xdmf")) as reader:
    points, cells = reader.read_points_cells()
    with h5py.File(os.path.join(out, "fields_000000.h5")) as first:
        count = first["position"].shape[0]
        assert np.array_equal(points, first["position"][()]), "the first positions differ"
    assert [(c.type, len(c.data)) for c in cells] == [("vertex", count)], cells
    for k in range(reader.num_steps):
        t, point_data, _ = reader.read_data(k)
        with h5py.File(os.path.join(out, f"fields_{k:06d}.h5")) as f:
            assert t == f.attrs["time"], (t, f.attrs["time"])
            names = [n for n in f if n not in ("connectivity",) and not n.startswith(("outline_", "grid_"))]
            assert sorted(point_data) == sorted(n for n in names if n != "position"), (
                sorted(point_data), names)
            for name, values in point_data.items():
                assert np.array_equal(np.asarray(values).reshape(f[name].shape), f[name][()],
                                      equal_nan=f[name].dtype.kind == "f"), name
print(f"meshio: {count} vertex cells, {reader.num_steps} times, every array as in the HDF5 files")
