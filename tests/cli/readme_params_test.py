#!/usr/bin/env python3
"""README's table of renderer parameters against the library's own table.

  tests/cli/readme_params_test.py LANTERN_CLI README.md

The library's table (core/render/params.cpp) is where a parameter is
declared; `lantern render --help-params` prints it. README.md keeps a table
for readers, with what was measured for each default. This test fails when
the two disagree: a parameter one has and the other lacks, or a default the
README states otherwise.
"""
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


def readme_params(path):
    """name -> default as README's table writes it ('| `a`, `b` | 1, 2 | meaning |')."""
    params = {}
    with open(path) as f:
        for line in f:
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) < 3 or not cells[0].startswith("`"):
                continue
            names = re.findall(r"`([^`]+)`", cells[0])
            defaults = [d.strip().strip("`") for d in cells[1].split(",")]
            if len(defaults) != len(names):
                raise SystemExit("README row %s: %d names but %d defaults" % (cells[0], len(names), len(defaults)))
            params.update(zip(names, defaults))
    return params


def same(a, b):
    try:
        return float(a) == float(b)
    except ValueError:
        return a == b


def main():
    cli, readme = sys.argv[1], sys.argv[2]
    lib, doc = library_params(cli), readme_params(readme)
    if len(lib) < 20:
        raise SystemExit("read only %d parameters from --help-params: its format changed?" % len(lib))
    problems = ["%s: in the library's table, not in README's" % n for n in lib if n not in doc]
    problems += ["%s: in README's table, unknown to the library" % n for n in doc if n not in lib]
    problems += ["%s: README says default %s, the library %s" % (n, doc[n], lib[n])
                 for n in lib if n in doc and not same(doc[n], lib[n])]
    for p in problems:
        print(p)
    print("%d parameters, %d disagreements" % (len(lib), len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
