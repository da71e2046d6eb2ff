"""ParaView (Debian paraview, pvpython under xvfb-run) opens a Tsuchi output folder's
fields.xdmf with its default reader: the particles as one vertex cell each, at every time every
array equal to the HDF5 dataset (h5py; the deformation gradient, a non-symmetric tensor, as VTK
keeps 3 x 3 tensors: column-major), the principal stresses that ParaView computes from the
stress tensor (its Python Calculator on VTK's symmetric order XX, YY, ZZ, XY, YZ, XZ) equal to
numpy.linalg.eigvalsh of the stored stresses; and bodies.xdmf, the rigid bodies' outlines,
with the points of the HDF5 files. Usage: pvpython check_paraview.py OUTPUT_DIR"""
import os
import sys

import h5py
import numpy as np
from paraview import servermanager
from paraview.simple import OpenDataFile, PythonCalculator
from vtk.numpy_interface import dataset_adapter as dsa

out = sys.argv[1]
reader = OpenDataFile(os.path.join(out, "fields.xdmf"))
assert reader.GetXMLName().startswith("Xdmf3Reader"), reader.GetXMLName()
times = reader.TimestepValues
times = list(times) if isinstance(times, (list, tuple)) or hasattr(times, '__len__') else [times]
reader.UpdatePipeline(times[-1])
# ParaView names a 6-component array's columns as VTK's symmetric tensor: the order the
# stress and strain datasets are written in (tests/test_output.cpp checks the writing)
for tensor in ("stress", "strain"):
    labels = [reader.PointData[tensor].GetComponentName(k) for k in range(6)]
    assert labels == ["XX", "YY", "ZZ", "XY", "YZ", "XZ"], (tensor, labels)
# principal stresses, in ParaView: the 3 x 3 matrix of the six components in VTK's symmetric
# order (XX, YY, ZZ, XY, YZ, XZ), then VTK's eigenvalue()
matrix = PythonCalculator(Input=reader, ArrayName="stress_matrix", Expression=(
    "numpy.stack([stress[:, 0], stress[:, 3], stress[:, 5], stress[:, 3], stress[:, 1], "
    "stress[:, 4], stress[:, 5], stress[:, 4], stress[:, 2]], axis=1)"))
principal = PythonCalculator(Input=matrix, ArrayName="principal",
                             Expression="eigenvalue(stress_matrix)")
for k, t in enumerate(times):
    reader.UpdatePipeline(t)
    data = servermanager.Fetch(reader)
    blocks = [data] if not data.IsA("vtkMultiBlockDataSet") else [
        data.GetBlock(b) for b in range(data.GetNumberOfBlocks())]
    with h5py.File(os.path.join(out, f"fields_{k:06d}.h5")) as f:
        count = f["position"].shape[0]
        assert abs(t - f.attrs["time"]) <= 1e-12 * max(1.0, abs(t)), (t, f.attrs["time"])
        particles = [b for b in blocks if b.GetNumberOfPoints() == count]
        assert len(particles) == 1, ([b.GetNumberOfPoints() for b in blocks], count)
        p = particles[0]
        assert p.GetNumberOfCells() == count, (p.GetNumberOfCells(), count)
        w = dsa.WrapDataObject(p)
        assert np.array_equal(np.asarray(w.Points), f["position"][()]), "positions"
        shown = sorted(w.PointData.keys())
        stored = sorted(n for n in f if n not in ("position", "connectivity")
                        and not n.startswith(("outline_", "grid_")))
        assert shown == stored, (shown, stored)  # every dataset, as an array
        for name in w.PointData.keys():
            values = np.asarray(w.PointData[name]).reshape(f[name].shape)
            if name == "deformation_gradient":
                values = values.reshape(-1, 3, 3).transpose(0, 2, 1).reshape(f[name].shape)
            assert np.array_equal(values, f[name][()], equal_nan=f[name].dtype.kind == "f"), name
        s = f["stress"][()]
        tensor = np.empty((count, 3, 3))
        for (i, j), c in {(0, 0): 0, (1, 1): 1, (2, 2): 2, (0, 1): 3, (1, 2): 4, (0, 2): 5}.items():
            tensor[:, i, j] = tensor[:, j, i] = s[:, c]
        expected = np.linalg.eigvalsh(tensor)
    principal.UpdatePipeline(t)
    computed = servermanager.Fetch(principal)
    if computed.IsA("vtkMultiBlockDataSet"):
        computed = [computed.GetBlock(b) for b in range(computed.GetNumberOfBlocks())
                    if computed.GetBlock(b).GetNumberOfPoints() == count][0]
    eig = np.sort(np.asarray(dsa.WrapDataObject(computed).PointData["principal"]), axis=1)
    scale = max(1.0, np.abs(expected).max())
    assert np.abs(eig - expected).max() <= 1e-9 * scale, np.abs(eig - expected).max() / scale
    print(f"time {t:.6g}: {count} particles as {count} vertex cells, "
          f"{len(w.PointData.keys())} arrays as in the HDF5 file, principal stresses as numpy's")
print(f"ParaView {reader.GetXMLName()}: {len(times)} times")

bodies = os.path.join(out, "bodies.xdmf")
if os.path.exists(bodies):
    outlines = OpenDataFile(bodies)
    body_times = outlines.TimestepValues
    body_times = list(body_times) if hasattr(body_times, "__len__") else [body_times]
    assert body_times == times, (body_times, times)
    for k, t in enumerate(body_times):
        outlines.UpdatePipeline(t)
        data = servermanager.Fetch(outlines)
        # one outline: a dataset; several: a multiblock, one block per outline, in file order
        def leaves(d):
            if d.IsA("vtkMultiBlockDataSet"):
                return [x for b in range(d.GetNumberOfBlocks()) for x in leaves(d.GetBlock(b))]
            if d.IsA("vtkMultiPieceDataSet"):
                return [x for b in range(d.GetNumberOfPieces()) for x in leaves(d.GetPiece(b))]
            return [d]
        blocks = leaves(data)
        with h5py.File(os.path.join(out, f"fields_{k:06d}.h5")) as f:
            stored = [f[n][()] for n in sorted(f) if n.startswith("outline_") and n.endswith("_points")]
            cells = [f[n][()] for n in sorted(f) if n.startswith("outline_") and n.endswith("_cells")]
        assert len(blocks) == len(stored), (len(blocks), len(stored))
        for block, points, cell in zip(blocks, stored, cells):
            assert np.array_equal(np.asarray(dsa.WrapDataObject(block).Points), points), t
            assert block.GetNumberOfCells() == cell.shape[0], (block.GetNumberOfCells(), cell.shape)
    print(f"ParaView: bodies.xdmf, {len(blocks)} outlines at {len(body_times)} times as in the HDF5 "
          f"files")

# grid.xdmf (output.grid: true): the background grid as a rectilinear grid, its nodes the
# product of grid_x, grid_y(, grid_z), its arrays the HDF5 datasets, and the nodal masses
# summing to the particles' mass once a step has mapped them (P2G keeps the mass). (Fetch
# garbles a vtkRectilinearGrid in this ParaView; the reader's own output is read instead.)
grid_index = os.path.join(out, "grid.xdmf")
if os.path.exists(grid_index):
    grid = OpenDataFile(grid_index)
    grid_times = list(grid.TimestepValues)
    assert grid_times == times, (grid_times, times)
    for k, t in enumerate(grid_times):
        grid.UpdatePipeline(t)
        data = grid.GetClientSideObject().GetOutputDataObject(0)
        assert data.IsA("vtkRectilinearGrid"), data.GetClassName()
        w = dsa.WrapDataObject(data)
        with h5py.File(os.path.join(out, f"fields_{k:06d}.h5")) as f:
            axes = [f[f"grid_{a}"][()] for a in "xyz" if f"grid_{a}" in f]
            for name in ("mass", "velocity", "force"):
                assert np.array_equal(np.asarray(w.PointData["nodal_" + name]), f["grid_" + name][()]), name
            nodes = np.prod([len(a) for a in axes])
            assert data.GetNumberOfPoints() == nodes, (data.GetNumberOfPoints(), nodes)
            last = data.GetPoint(int(nodes) - 1)
            assert all(last[d] == axes[d][-1] for d in range(len(axes))), last
            if k > 0:
                particles = f["mass"][()].sum()
                assert abs(f["grid_mass"][()].sum() - particles) <= 1e-12 * particles
    print(f"ParaView: grid.xdmf, {data.GetNumberOfPoints()} nodes at {len(grid_times)} times as in "
          f"the HDF5 files, the nodal masses summing to the particles'")
