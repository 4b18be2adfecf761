#!/usr/bin/env python3
"""Fails on any include in core/ that runs up the layer stack.

  tools/check_layers.py [CORE_DIR]

core/ is a stack: each folder includes only the folders below it (and
itself), so a change to a layer can break only the layers above it. The
stack, lowest first (docs/ARCHITECTURE.md draws it):

  util, math -> sample -> scene -> shading -> light -> photon -> integrator -> render

io/ stands beside the stack: it turns files into scene data and images, so
it may include util, math, sample and scene, and nothing in the stack may
include it (only capi/ and the hosts do). Every offending include is printed
as FILE:LINE with the rule it breaks; the exit status is 1 if there is one.
"""
import os
import re
import sys

STACK = ["util", "math", "sample", "scene", "shading", "light", "photon", "integrator", "render"]
# util and math share the lowest level: small helpers, neither including the other.
LEVEL = {name: max(0, i - 1) for i, name in enumerate(STACK)}
BESIDE = {"io": {"util", "math", "sample", "scene", "io"}}


def allowed(folder):
    """The folders `folder`'s files may include: those of lower levels, and itself."""
    if folder in BESIDE:
        return BESIDE[folder]
    return {f for f in STACK if LEVEL[f] < LEVEL[folder]} | {folder}


def main():
    core = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "core"))
    include = re.compile(r'^\s*#\s*include\s+"([^"/]+)/[^"]+"')
    problems, files = [], 0
    for folder in sorted(os.listdir(core)):
        path = os.path.join(core, folder)
        if not os.path.isdir(path):
            continue
        if folder not in LEVEL and folder not in BESIDE:
            problems.append("%s/: a folder the layer stack does not name (add it to tools/check_layers.py and "
                            "docs/ARCHITECTURE.md)" % os.path.relpath(path))
            continue
        ok = allowed(folder)
        for name in sorted(os.listdir(path)):
            if not name.endswith((".h", ".cpp")):
                continue
            files += 1
            with open(os.path.join(path, name)) as f:
                for number, line in enumerate(f, 1):
                    m = include.match(line)
                    if m and m.group(1) not in ok:
                        target = m.group(1)
                        why = ("io/ stands beside the stack: only capi/ and hosts include it" if target == "io" else
                               "%s/ lies above %s/" % (target, folder) if target in LEVEL else
                               "%s/ is no folder of core/" % target)
                        problems.append("core/%s/%s:%d: includes %s: %s; %s/ may include %s" % (
                            folder, name, number, line.strip()[len("#include "):], why, folder, ", ".join(
                                f for f in STACK + ["io"] if f in ok)))
    for p in problems:
        print(p)
    print("check_layers: %d files, %d problems" % (files, len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
