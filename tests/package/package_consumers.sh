#!/usr/bin/env bash
# Installs the built tree into a fresh prefix under WORK and links two hosts
# against that prefix only, as a user of the package would:
#  1. capi/examples, configured as its own CMake project with
#     CMAKE_PREFIX_PATH=<prefix> (find_package(Lantern) + Lantern::lantern),
#     its cornell example run with LD_LIBRARY_PATH unset;
#  2. tests/package/version_check.c, compiled by `cc` with pkg-config's
#     flags and nothing else.
# The hosts are built with this build's C compiler and flags, so that the
# sanitizer builds (./test.sh --sanitize) link them too.
#   package_consumers.sh BUILD_DIR SOURCE_DIR WORK LIBDIR VERSION CC "C_FLAGS" "EXE_LINKER_FLAGS"
set -euo pipefail
build=$1 source=$2 work=$3 libdir=$4 version=$5 cc=$6 cflags=$7 ldflags=$8
prefix=$work/prefix
fail() { echo "package_consumers: FAIL: $*" >&2; exit 1; }
step() { echo "package_consumers: $*"; }
# (ldd's output is held in a variable: `ldd | grep -q` fails under pipefail when grep stops reading.)
loads_installed() {
  local loaded
  loaded=$(ldd "$1")
  [[ "$loaded" == *"liblantern.so.${version%%.*} => $prefix/$libdir/"* ]] ||
    fail "$(basename "$1") does not load the installed liblantern:"$'\n'"$loaded"
}
# Every path this test writes is under WORK (inside the build directory).
rm -rf "$work" && mkdir -p "$work"
# DESTDIR would move the install outside WORK.
unset LD_LIBRARY_PATH DESTDIR

step "cmake --install $build --prefix $prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log" 2>&1 ||
  fail "cmake --install failed (the build must be complete):"$'\n'"$(cat "$work/install.log")"

for f in "$libdir/liblantern.so" "$libdir/liblantern.so.${version%%.*}" "$libdir/liblantern.so.$version" \
         include/lantern/lantern.h include/lantern/lantern.hpp \
         "$libdir/cmake/Lantern/LanternConfig.cmake" "$libdir/cmake/Lantern/LanternConfigVersion.cmake" \
         "$libdir/pkgconfig/lantern.pc"; do
  [[ -e "$prefix/$f" ]] || fail "the install has no $f; it has:"$'\n'"$(cd "$prefix" && find . -type f -o -type l | sort)"
done
headers=$(cd "$prefix/include" && find . -type f | sort | tr '\n' ' ')
[[ "$headers" == "./lantern/lantern.h ./lantern/lantern.hpp " ]] ||
  fail "the install's include/ should hold lantern/lantern.h and lantern/lantern.hpp only, it holds: $headers"
[[ $(readlink "$prefix/$libdir/liblantern.so") == "liblantern.so.${version%%.*}" ]] ||
  fail "$libdir/liblantern.so should link to liblantern.so.${version%%.*} (SOVERSION = major)"

# The installed library needs only system libraries, and no path of this build.
lib=$prefix/$libdir/liblantern.so
missing=$(ldd "$lib" | grep "not found" || true)
[[ -z "$missing" ]] || fail "the installed liblantern.so needs libraries the loader cannot find:"$'\n'"$missing"
if objdump -p "$lib" | grep -E "RPATH|RUNPATH"; then fail "the installed liblantern.so keeps an RPATH/RUNPATH (above)"; fi
if grep -rl -e "$source/capi" -e "$source/core" -e "$build" "$prefix/$libdir/cmake"; then
  fail "the installed CMake package names a path of the source or build tree (files above)"
fi
if grep -n "find_dependency" "$prefix/$libdir/cmake/Lantern/"*.cmake; then
  fail "the CMake package looks for dependencies (above); a C API host should need none"
fi

step "capi/examples as a separate project, CMAKE_PREFIX_PATH=$prefix"
cmake -S "$source/capi/examples" -B "$work/examples" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_C_COMPILER="$cc" -DCMAKE_C_FLAGS="$cflags" -DCMAKE_EXE_LINKER_FLAGS="$ldflags" \
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$work/examples-configure.log" 2>&1 ||
  fail "configuring capi/examples against $prefix failed:"$'\n'"$(cat "$work/examples-configure.log")"
found=$(sed -n 's/^Lantern_DIR:PATH=//p' "$work/examples/CMakeCache.txt")
[[ "$found" == "$prefix/$libdir/cmake/Lantern" ]] ||
  fail "capi/examples found Lantern in '$found', not in the fresh install $prefix/$libdir/cmake/Lantern"
cmake --build "$work/examples" >"$work/examples-build.log" 2>&1 ||
  fail "building capi/examples against the install failed:"$'\n'"$(cat "$work/examples-build.log")"
# No LD_LIBRARY_PATH: CMake gives the example a RUNPATH to the imported library's directory.
loads_installed "$work/examples/cornell"
"$work/examples/cornell" "$work/cornell.png" 2 || fail "the cornell example built from the package failed (exit $?)"
[[ -s "$work/cornell.png" ]] || fail "the cornell example wrote no $work/cornell.png"
loads_installed "$work/examples/host"
"$work/examples/host" "$work/host" 2 >"$work/host.log" 2>&1 ||
  fail "the host example built from the package failed (exit $?):"$'\n'"$(cat "$work/host.log")"
grep -q "render 2: cancelled after" "$work/host.log" || fail "the host example did not cancel its second render:"$'\n'"$(cat "$work/host.log")"

step "cc \$(pkg-config --cflags lantern) version_check.c \$(pkg-config --libs lantern), PKG_CONFIG_PATH=$prefix/$libdir/pkgconfig"
export PKG_CONFIG_PATH=$prefix/$libdir/pkgconfig
pc_version=$(pkg-config --modversion lantern) || fail "pkg-config finds no lantern in $PKG_CONFIG_PATH"
[[ "$pc_version" == "$version" ]] || fail "lantern.pc says version $pc_version, the build is $version"
pc_libdir=$(pkg-config --variable=libdir lantern)
[[ "$pc_libdir" == "$prefix/$libdir" ]] || fail "lantern.pc's libdir is $pc_libdir, the library was installed in $prefix/$libdir"
# --libs after the source, as --as-needed linkers want. A .pc file carries
# no RPATH (by convention: the host decides where its libraries are found),
# so this host adds one from the package's libdir rather than setting LD_LIBRARY_PATH.
# shellcheck disable=SC2046,SC2086
"$cc" $cflags -std=c99 -Wall -Werror $(pkg-config --cflags lantern) "$source/tests/package/version_check.c" \
  $ldflags $(pkg-config --libs lantern) -Wl,-rpath,"$pc_libdir" -o "$work/version_check" 2>"$work/pkg-config-build.log" ||
  fail "compiling with pkg-config's flags failed:"$'\n'"$(cat "$work/pkg-config-build.log")"
loads_installed "$work/version_check"
"$work/version_check" || fail "version_check (linked by pkg-config) failed"
step "OK"
