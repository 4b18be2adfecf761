#!/usr/bin/env python3
"""README's parameter tables against the library's own tables.

  tests/cli/readme_params_test.py LANTERN_CLI README.md [LIBLANTERN]

The library's tables are where a parameter is declared: the renderer's in
core/render/params.cpp (`lantern render --help-params` prints it), each
scene object's in capi/src/objects.cpp (ltnGetObjectParameterInfo). README.md
keeps a table for readers under "## Renderer parameters", with what was
measured for each default, and one under "## Material parameters". This
test fails when a README table and the library's disagree: a parameter one
has and the other lacks, or a default the README states otherwise. The
material table is read through liblantern itself (ctypes), when its path
is given.
"""
import ctypes
import re
import subprocess
import sys


def library_params(cli):
    out = subprocess.run([cli, "render", "--help-params"], stdout=subprocess.PIPE, text=True, check=True).stdout
    params = {}
    for line in out.splitlines():
        m = re.match(r"\s+(\S+)\s+(int|float|string|on\|off)\s+default (\S+)", line)
        if m:
            name, kind, default = m.groups()
            if kind == "on|off":
                default = "on" if default == "1" else "off"
            params[name] = default
    return params


class ParameterInfo(ctypes.Structure):
    _fields_ = [("name", ctypes.c_char_p), ("type", ctypes.c_int), ("default_value", ctypes.c_char_p),
                ("min", ctypes.c_double), ("max", ctypes.c_double), ("choices", ctypes.c_char_p),
                ("description", ctypes.c_char_p)]


def object_params(library, kind):
    """name -> default of an object kind's table, as ltnGetObjectParameterInfo reports it."""
    lib = ctypes.CDLL(library)
    lib.ltnGetObjectParameterInfo.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.POINTER(ParameterInfo)]
    lib.ltnGetObjectParameterInfo.restype = ctypes.c_int
    params, info, i = {}, ParameterInfo(), 0
    while lib.ltnGetObjectParameterInfo(kind.encode(), i, ctypes.byref(info)):
        params[info.name.decode()] = info.default_value.decode()
        i += 1
    return params


def readme_params(path, section):
    """name -> default as the README's table under `section` writes it ('| `a`, `b` | 1, 2 | meaning |')."""
    params, inside = {}, False
    with open(path) as f:
        for line in f:
            if line.startswith("## "):
                inside = line.strip() == "## " + section
                continue
            if not inside:
                continue
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) < 3 or not cells[0].startswith("`"):
                continue
            names = re.findall(r"`([^`]+)`", cells[0])
            defaults = [d.strip().strip("`") for d in cells[1].split(",")]
            defaults = ["" if d == '""' else d for d in defaults]
            if len(defaults) != len(names):
                raise SystemExit("README row %s: %d names but %d defaults" % (cells[0], len(names), len(defaults)))
            params.update(zip(names, defaults))
    return params


def same(a, b):
    a, b = a.split(), b.split()  # float3 defaults are three numbers
    if len(a) != len(b):
        return False
    for x, y in zip(a, b):
        try:
            if float(x) != float(y):
                return False
        except ValueError:
            if x != y:
                return False
    return True


def compare(what, lib, doc):
    problems = ["%s %s: in the library's table, not in README's" % (what, n) for n in lib if n not in doc]
    problems += ["%s %s: in README's table, unknown to the library" % (what, n) for n in doc if n not in lib]
    problems += ["%s %s: README says default %r, the library %r" % (what, n, doc[n], lib[n])
                 for n in lib if n in doc and not same(doc[n], lib[n])]
    return problems


def main():
    cli, readme = sys.argv[1], sys.argv[2]
    lib = library_params(cli)
    if len(lib) < 20:
        raise SystemExit("read only %d parameters from --help-params: its format changed?" % len(lib))
    problems = compare("renderer parameter", lib, readme_params(readme, "Renderer parameters"))
    counts = "%d renderer parameters" % len(lib)
    if len(sys.argv) > 3:
        materials = object_params(sys.argv[3], "material")
        if len(materials) < 20:
            raise SystemExit("read only %d material parameters from the library" % len(materials))
        problems += compare("material parameter", materials, readme_params(readme, "Material parameters"))
        counts += ", %d material parameters" % len(materials)
    for p in problems:
        print(p)
    print("%s, %d disagreements" % (counts, len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
