"""Where under the install prefix (argv[1]) the Python package `tsuchi` goes, relative to it:
a site directory of this interpreter under the prefix that is on its sys.path (Debian's
python3: lib/python3.11/dist-packages for /usr/local, lib/python3/dist-packages for /usr),
else the standard layout's lib/pythonX.Y/site-packages (to be put on PYTHONPATH)."""
import os
import sys
import sysconfig

prefix = os.path.abspath(sys.argv[1])
under = {"base": prefix, "platbase": prefix}
schemes = [s for s in ("deb_system", "posix_prefix") if s in sysconfig.get_scheme_names()]
candidates = [sysconfig.get_paths()["purelib"]]
candidates += [sysconfig.get_path("purelib", s, vars=under) for s in schemes]
on_path = {os.path.abspath(p) for p in sys.path if p}
chosen = sysconfig.get_path("purelib", "posix_prefix", vars=under)
for c in map(os.path.abspath, candidates):
    if c in on_path and os.path.relpath(c, prefix).startswith("lib" + os.sep):
        chosen = c
        break
print(os.path.relpath(chosen, prefix))
