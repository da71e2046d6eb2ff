"""Tsuchi's results in Python (numpy and h5py).

    import tsuchi
    r = tsuchi.open("results/direct_shear_30x20")       # a `tsuchi run` output folder
    r.series["kinetic_energy"], r.series.units["kinetic_energy"]   # numpy array, "J/m"
    r.reactions["probe_tau_plane"]                      # a condition's column
    r.times                                             # the field outputs' times [s]
    r.fields()                                          # {"position": "m", "stress": "Pa", ...}
    r.field("stress", time=0.5)                         # at the output nearest t = 0.5 s
    r.field("state_equivalent_plastic_strain", index=-1)  # at the last output
    r.bodies["pile"].outline(index=-1)                  # a rigid body's or wall's (points, cells)
    tests = tsuchi.open("results/report_triaxial")      # a `tsuchi element-test` folder
    tests["triaxial_10kPa"]["q"]

Columns come with the units and descriptions of their CSVW sidecars (`<file>-metadata.json`,
written beside every CSV file); fields are read from the HDF5 files that `fields.xdmf` names,
with their units from each dataset's `units` attribute. docs/user-guide.md, "Output",
describes the files.
"""
from .results import ElementTests, Outline, Run, Table, open, read_table

__all__ = ["open", "read_table", "Run", "ElementTests", "Table", "Outline"]
