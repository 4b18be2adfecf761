// The phases of a render, as hosts see them (the values are the C API's
// LTNPhase): every layer that works before the first pixel reports one.
#pragma once

namespace lantern {

enum class Phase : int {
  Idle = 0, Preprocess = 1, Render = 2, Done = 3, Cancelled = 4, Failed = 5,
  Importons = 6, Photons = 7, Build = 8, LightIds = 9
};

inline const char* phase_name(Phase p) {
  switch (p) {
    case Phase::Idle: return "idle";
    case Phase::Preprocess: return "preprocess";
    case Phase::Render: return "render";
    case Phase::Done: return "done";
    case Phase::Cancelled: return "cancelled";
    case Phase::Failed: return "failed";
    case Phase::Importons: return "importons";
    case Phase::Photons: return "photons";
    case Phase::Build: return "build";
    case Phase::LightIds: return "light ids";
  }
  return "?";
}

}  // namespace lantern
