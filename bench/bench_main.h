// The door every bench program shares: CLI11 parses the arguments (--help,
// typed and range-checked values, unknown options refused), and an error
// from the scene, the C API or the run itself is printed as one line naming
// the program, exit status 1. Before, a missing scene or `--help` taken for
// a path ended in std::terminate's abort, and a bad number went in as 0.
#pragma once
#include <CLI/CLI.hpp>
#include <embree3/rtcore.h>

#include <cstdio>
#include <exception>
#include <memory>

namespace lantern_bench {

// Parses argv into `app`, then returns body()'s exit status.
template <class Body>
int run(CLI::App& app, int argc, char** argv, Body body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);  // --help: the usage, status 0; a bad argument: the reason, non-zero
  }
  try {
    return body();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", app.get_name().c_str(), e.what());
    return 1;
  }
}

// An Embree device of the bench's own (for raw Embree or core objects),
// released when it goes out of scope: an error that run() reports leaks nothing.
using EmbreeDevice = std::unique_ptr<RTCDeviceTy, void (*)(RTCDevice)>;
inline EmbreeDevice new_embree_device() { return EmbreeDevice(rtcNewDevice("verbose=0"), rtcReleaseDevice); }

}  // namespace lantern_bench
