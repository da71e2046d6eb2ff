"""The JSON Schema that `tsuchi schema --json-schema` exports for editors (docs/user-guide.md,
"Editing scenarios with completion"): a valid draft-07 schema (check_schema) that accepts every
scenario the project ships (share/scenarios, share/examples, tests/scenarios) and rejects
scenarios an editor should mark: an unknown top-level key, a misspelt grid key, an unknown
parameter of a condition, a body with two regions, a time step given twice, a bad time
function, an unknown law, an integer beyond 32 bits. Then `tsuchi schema`'s other forms:
--list, --markdown BLOCK and the errors for an unknown block and for no form.
Files are read as YAML 1.2, the YAML language server's default: 9.81e6 is a number (as yaml-cpp
reads it too) and yes/on are strings, where PyYAML's YAML 1.1 makes a string and booleans.
Usage: check_json_schema.py TSUCHI SOURCE_DIR          every check above
       check_json_schema.py TSUCHI SOURCE_DIR FILE...  these scenarios are valid (plugins by
                                                       TSUCHI_PLUGIN_PATH: test_out_of_tree.sh)"""
import copy
import glob
import json
import os
import re
import subprocess
import sys

import jsonschema
import yaml

tsuchi_app, source = sys.argv[1], os.path.abspath(sys.argv[2])
files = sys.argv[3:]


class Yaml12Loader(yaml.SafeLoader):
    """PyYAML with YAML 1.2's core schema for booleans and reals."""


BOOL, FLOAT = "tag:yaml.org,2002:bool", "tag:yaml.org,2002:float"
Yaml12Loader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag not in (BOOL, FLOAT)]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()}
Yaml12Loader.add_implicit_resolver(BOOL, re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
                                   list("tTfF"))
Yaml12Loader.add_implicit_resolver(  # after the integers: 12 stays an int
    FLOAT, re.compile(r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
                      r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$"), list("-+0123456789."))


def load(path):
    with open(path) as f:
        return yaml.load(f, Loader=Yaml12Loader)


def tsuchi(*args, code=0):
    r = subprocess.run([tsuchi_app, "schema", *args], capture_output=True, text=True)
    assert r.returncode == code, (args, r.returncode, r.stdout[-2000:], r.stderr)
    return r


def problems(validator, scenario):
    return [f"{'/'.join(str(p) for p in e.absolute_path) or '(top)'}: {e.message[:300]}"
            for e in sorted(validator.iter_errors(scenario), key=lambda e: list(e.absolute_path))]


exported = tsuchi("--json-schema").stdout
schema = json.loads(exported)
jsonschema.Draft7Validator.check_schema(schema)
validator = jsonschema.Draft7Validator(schema)

if files:
    wrong = {f: problems(validator, load(f)) for f in files}
    wrong = {f: p for f, p in wrong.items() if p}
    for f, p in wrong.items():
        print(f"INVALID {f}:\n  " + "\n  ".join(p))
    assert not wrong, f"{len(wrong)} of {len(files)} scenarios fail the JSON Schema"
    print(f"json schema: {len(files)} scenarios valid")
    sys.exit(0)

assert exported == tsuchi("--json-schema").stdout, "the export differs between two runs"

# What the fast tests cannot validate here, and why.
OUT_OF_TREE = {  # their plugins are not in the build's plugin directory
    "share/examples/undrained_clay/slope.yaml":
        "its law undrained_clay is the out-of-tree example plugin (tests/test_out_of_tree.sh "
        "builds it and validates this file)",
}
shipped = sorted(glob.glob(f"{source}/share/scenarios/**/*.yaml", recursive=True) +
                 glob.glob(f"{source}/share/examples/**/*.yaml", recursive=True) +
                 glob.glob(f"{source}/tests/scenarios/*.yaml") +
                 glob.glob(f"{source}/share/element_tests/**/*.yaml", recursive=True))
checked, skipped, wrong = [], [], {}
for path in shipped:
    name = os.path.relpath(path, source)
    scenario = load(path)
    if name in OUT_OF_TREE:
        skipped.append(f"{name}: {OUT_OF_TREE[name]}")
        continue
    if isinstance(scenario, dict) and "material" in scenario and "grid" not in scenario:
        skipped.append(f"{name}: element tests (tsuchi element-test), no scenario")
        continue
    checked.append(name)
    if p := problems(validator, scenario):
        wrong[name] = p
for name, p in wrong.items():
    print(f"INVALID {name}:\n  " + "\n  ".join(p))
for s in skipped:
    print(f"skipped {s}")
assert not wrong, f"{len(wrong)} of {len(checked)} shipped scenarios fail the JSON Schema"
assert len(checked) >= 25, checked

# Scenarios an editor must mark, each one edit of a valid one.
base = load(f"{source}/share/scenarios/verification/elastic_column.yaml")
assert not problems(validator, base)


def gravity(s):
    return next(c for c in s["conditions"] if c["type"] == "gravity")


def edit(change):
    s = copy.deepcopy(base)
    change(s)
    return s


# what: (the edit, a fragment of the error that must be among the schema's)
invalid = {
    "an unknown top-level key": (lambda s: s.update(solver="explicit"), "'solver' was unexpected"),
    "a misspelt grid key": (lambda s: s["grid"].update(cell_szie=s["grid"].pop("cell_size")),
                            "grid: Additional properties are not allowed ('cell_szie'"),
    "gravity with acceleratoin":
        (lambda s: gravity(s).update(acceleratoin=gravity(s).pop("acceleration")),
         "conditions/3: Additional properties are not allowed ('acceleratoin'"),
    "a body with two regions":
        (lambda s: s["bodies"][0].update(circle={"centre": [0.03, 0.5], "radius": 0.01}),
         "bodies/0: {'name': 'column'"),
    "time with both dt and courant": (lambda s: s["time"].update(dt=1.0e-5),
                                      "['dt', 'courant']"),
    "a time function with neither time nor half_cosine_ramp":
        (lambda s: gravity(s).update(amplitude={"value": 1}),
         "conditions/3/amplitude: {'value': 1} is not valid"),
    "an unknown law": (lambda s: s["materials"][0].update(law="linear_elstic"),
                       "materials/0/law: 'linear_elstic' is not one of"),
    "a law's parameter out of range": (lambda s: s["materials"][0].update(poisson_ratio=0.5),
                                       "materials/0/poisson_ratio: 0.5 is greater than"),
    "a material without a density": (lambda s: s["materials"][0].pop("density"),
                                     "materials/0: 'density' is a required property"),
    "a name with a comma": (lambda s: s["bodies"][0].update(name="column, left"),
                            "bodies/0/name: 'column, left' does not match"),
}
missed = []
for what, (change, fragment) in invalid.items():
    found = problems(validator, edit(change))
    print(f"rejected {what}: {found}")
    if not any(fragment in p for p in found):
        missed.append(f"{what}: no error with {fragment!r}")
assert not missed, missed
umat = load(f"{source}/share/examples/umat/sand_collapse.yaml")
umat["materials"][0]["ntens"] = 2**31  # an integer without a range: the reader's 32 bits
assert "materials/0/ntens: 2147483648 is greater than the maximum of 2147483647" in problems(
    validator, umat), problems(validator, umat)

# The other forms of `tsuchi schema`.
paths = tsuchi("--list").stdout.split()
assert {"grid", "grid.refine", "bodies", "bodies.rigid", "bodies.rigid.drive", "time"} <= set(
    paths), paths
assert "| `cell_size` |" in tsuchi("--markdown", "grid").stdout
assert "| `tsuchi` |" in tsuchi("--markdown").stdout
error = tsuchi("--markdown", "gird", code=2).stderr
assert all(f in error for f in ("no block 'gird'", "did you mean 'grid'", "bodies.rigid")), error
assert "one of --json-schema" in tsuchi(code=2).stderr
print(f"json schema: {len(checked)} shipped scenarios valid, {len(skipped)} files skipped, "
      f"{len(invalid)} invalid ones rejected; {len(exported)} bytes")
