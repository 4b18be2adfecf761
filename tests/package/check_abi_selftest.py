#!/usr/bin/env python3
"""Shows that tools/check_abi.py catches each kind of ABI change and demands
the right version bump: on copies of lantern.h, each edited once, against a
baseline made from the untouched copy. The library's symbols are faked
(--symbols-file) from the copy's own prototypes, so no build is needed.
  check_abi_selftest.py HEADER WORK_DIR [CC]
"""
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(os.path.dirname(os.path.dirname(HERE)), "tools", "check_abi.py")
sys.dont_write_bytecode = True  # nothing written beside the tool, only under WORK_DIR
sys.path.insert(0, os.path.dirname(TOOL))
import check_abi  # noqa: E402  (its header parser names the fake library's symbols)

header, work = sys.argv[1], sys.argv[2]
cc = sys.argv[3] if len(sys.argv) > 3 else "cc"
failures = []


def write_case(name, edit=None, major=None, minor=None, drop_symbols=(), extra_symbols=()):
    """A copy of the header, edited, with its version set, and the symbol list of a library built from it."""
    folder = os.path.join(work, name)
    os.makedirs(folder)
    with open(header) as f:
        text = f.read()
    if edit:
        edited = edit(text)
        if edited == text:
            raise SystemExit("check_abi_selftest: the edit for case '%s' changed nothing: lantern.h changed; "
                             "update this test's edit" % name)
        text = edited
    if major is not None:
        text = re.sub(r"(#define LANTERN_VERSION_MAJOR )\d+", r"\g<1>%d" % major, text)
    if minor is not None:
        text = re.sub(r"(#define LANTERN_VERSION_MINOR )\d+", r"\g<1>%d" % minor, text)
    path = os.path.join(folder, "lantern.h")
    with open(path, "w") as f:
        f.write(text)
    _, prototypes, _, _, _ = check_abi.parse_header(path)
    symbols = (set(prototypes) - set(drop_symbols)) | set(extra_symbols)
    with open(os.path.join(folder, "symbols.txt"), "w") as f:
        f.write("\n".join(sorted(symbols)) + "\n")
    return folder


def run(folder, baseline, update=False):
    args = [sys.executable, TOOL, "--symbols-file", "--cc", cc, "--baseline", baseline,
            os.path.join(folder, "symbols.txt"), os.path.join(folder, "lantern.h")]
    if update:
        args.insert(2, "--update")
    result = subprocess.run(args, capture_output=True, text=True)
    return result.returncode, result.stdout + result.stderr


def expect(case, folder, baseline, passes, *needles, update=False):
    code, output = run(folder, baseline, update)
    missing = [n for n in needles if n not in output]
    if (code == 0) != passes or missing:
        failures.append("%s: expected check_abi to %s%s; it exited %d and said:\n%s" % (
            case, "pass" if passes else "fail", " saying " + " and ".join(repr(n) for n in missing) if missing else "",
            code, output))
    else:
        print("ok: %s" % case)


if os.path.exists(work):
    shutil.rmtree(work)
os.makedirs(work)
baseline = os.path.join(work, "baseline.abi")
version, _, _, _, _ = check_abi.parse_header(header)
major, minor = version[0], version[1]

untouched = write_case("untouched")
code, output = run(untouched, baseline, update=True)
if code != 0:
    raise SystemExit("check_abi_selftest: --update on the untouched header failed:\n" + output)
expect("the untouched header passes", untouched, baseline, True, "is the baseline's")

# Removing a prototype (and its symbol) breaks hosts that call it: major.
remove = lambda t: re.sub(r"LTN_API LTNError ltnCancel\(LTNRenderer renderer\);\n", "", t)
case = write_case("removed", remove, drop_symbols=["ltnCancel"])
expect("a removed prototype demands a major version", case, baseline, False,
       "LANTERN_VERSION_MAJOR must be bigger", "- function ltnCancel ", "- symbol ltnCancel")
case = write_case("removed_minor", remove, minor=minor + 1, drop_symbols=["ltnCancel"])
expect("... a minor version is not enough", case, baseline, False, "LANTERN_VERSION_MAJOR must be bigger")
case = write_case("removed_update_refused", remove, drop_symbols=["ltnCancel"])
before = open(baseline).read()
expect("... and --update refuses to record it", case, baseline, False, "writes no baseline", update=True)
if open(baseline).read() != before:
    failures.append("--update rewrote the baseline although the version rule failed")
case = write_case("removed_major", remove, major=major + 1, minor=0, drop_symbols=["ltnCancel"])
expect("... with the major bumped, a stale baseline still fails with the command to run", case, baseline, False,
       "baseline is stale: run `", "check_abi.py --update ", "and commit ", os.path.basename(baseline), "- function ltnCancel ")

# A new field changes the struct a host allocates: major.
field = lambda t: t.replace("  uint64_t samples;  /* pixel samples so far */\n} LTNProgress;",
                            "  uint64_t samples;  /* pixel samples so far */\n  int extra;\n} LTNProgress;")
case = write_case("field", field)
expect("a new struct field demands a major version", case, baseline, False,
       "LANTERN_VERSION_MAJOR must be bigger", "+ field LTNProgress.extra offset 40 size 4 type int",
       "- struct LTNProgress size 40 align 8")
# ... even when it fits in padding and the size stays: an old host leaves it unset.
padding = lambda t: t.replace("  LTNPhase phase;\n  double fraction;", "  LTNPhase phase;\n  int32_t flags;\n  double fraction;")
case = write_case("field_in_padding", padding)
expect("a new field in a struct's padding demands a major version", case, baseline, False,
       "LANTERN_VERSION_MAJOR must be bigger", "+ field LTNProgress.flags offset 4 size 4 type int32_t")
case = write_case("field_minor", field, minor=minor + 1)
expect("... a minor version is not enough", case, baseline, False, "LANTERN_VERSION_MAJOR must be bigger")

# A changed enum value, or a field's changed type: major.
case = write_case("enum_value", lambda t: t.replace("LTN_ERROR_IO = 6,", "LTN_ERROR_IO = 60,"), minor=minor + 1)
expect("a changed enum value demands a major version", case, baseline, False,
       "LANTERN_VERSION_MAJOR must be bigger", "+ enum LTNError.LTN_ERROR_IO = 60")
case = write_case("field_type", lambda t: t.replace("  float area;", "  uint32_t area;"), minor=minor + 1)
expect("a field's changed type demands a major version", case, baseline, False,
       "LANTERN_VERSION_MAJOR must be bigger", "type uint32_t")

# A new function (and symbol): minor.
add = lambda t: t.replace("LTN_API LTNError ltnCancel(LTNRenderer renderer);",
                          "LTN_API LTNError ltnCancel(LTNRenderer renderer);\n"
                          "LTN_API LTNError ltnPause(LTNRenderer renderer, int paused);")
case = write_case("added", add)
expect("a new prototype demands a minor version", case, baseline, False,
       "LANTERN_VERSION_MINOR must be bigger", "+ function ltnPause LTNError ltnPause(LTNRenderer renderer, int paused);",
       "+ symbol ltnPause")
case = write_case("added_minor", add, minor=minor + 1)
expect("... with the minor bumped, the stale baseline fails with the command to run", case, baseline, False,
       "baseline is stale: run `", "check_abi.py --update ", "+ function ltnPause")
case = write_case("added_major", add, major=major + 1, minor=0)
expect("... a major bump is enough too", case, baseline, False, "baseline is stale")

# A new struct, a new enum constant: minor.
struct = lambda t: t.replace("typedef struct LTNSceneInfo {", "typedef struct LTNTileInfo {\n  int x, y;\n"
                             "  float weight[2];\n} LTNTileInfo;\ntypedef struct LTNSceneInfo {")
case = write_case("struct", struct)
expect("a new struct demands a minor version", case, baseline, False,
       "LANTERN_VERSION_MINOR must be bigger", "+ struct LTNTileInfo size 16 align 4",
       "+ field LTNTileInfo.y offset 4 size 4 type int", "+ field LTNTileInfo.weight offset 8 size 8 type float[2]")
constant = lambda t: t.replace("LTN_ERROR_UNKNOWN_PARAMETER = 9", "LTN_ERROR_UNKNOWN_PARAMETER = 9,\n  LTN_ERROR_BUSY = 10")
case = write_case("enum_constant", constant)
expect("a new enum constant demands a minor version", case, baseline, False,
       "LANTERN_VERSION_MINOR must be bigger", "+ enum LTNError.LTN_ERROR_BUSY = 10")

# A renamed parameter changes no binary: no bump, only the baseline.
case = write_case("renamed", lambda t: t.replace("ltnCancel(LTNRenderer renderer)", "ltnCancel(LTNRenderer job)"))
expect("a renamed parameter needs no bump, only --update", case, baseline, False,
       "baseline is stale", "changed in spelling only")

# The header and the library must agree.
case = write_case("unexported", add, minor=minor + 1, drop_symbols=["ltnPause"])
expect("a prototype the library does not export fails", case, baseline, False,
       "ltnPause is declared LTN_API but not exported")
case = write_case("undeclared", extra_symbols=["ltnSecret"])
expect("a symbol the header does not declare fails", case, baseline, False,
       "ltnSecret is exported but not declared LTN_API")

# The update path: one command, then the check passes.
case = write_case("updated", add, minor=minor + 1)
expect("--update records a correctly versioned addition", case, baseline, True, "wrote", update=True)
expect("... after which the check passes", case, baseline, True, "is the baseline's")
expect("... and the old header, now missing ltnPause, demands a major version", untouched, baseline, False,
       "LANTERN_VERSION_MAJOR must be bigger", "- function ltnPause")

if failures:
    print("check_abi_selftest: %d case(s) FAILED:\n\n%s" % (len(failures), "\n\n".join(failures)), file=sys.stderr)
    sys.exit(1)
print("check_abi_selftest: all cases behave")
