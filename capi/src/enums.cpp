// The C API's enums are the core's, value for value: the entry points pass
// them across by casting, so a value added or moved on one side only must
// stop the build rather than change what a host's code means.
#include "lantern/lantern.h"
#include "render/params.h"
#include "scene/scene_desc.h"
#include "util/error.h"
#include "util/phase.h"

namespace lantern {

#define LTN_SAME(c_value, core_value) static_assert(int(c_value) == int(core_value), #c_value " differs from " #core_value)

LTN_SAME(LTN_ERROR_NONE, ErrorCode::None);
LTN_SAME(LTN_ERROR_UNKNOWN, ErrorCode::Unknown);
LTN_SAME(LTN_ERROR_INVALID_ARGUMENT, ErrorCode::InvalidArgument);
LTN_SAME(LTN_ERROR_INVALID_OPERATION, ErrorCode::InvalidOperation);
LTN_SAME(LTN_ERROR_OUT_OF_MEMORY, ErrorCode::OutOfMemory);
LTN_SAME(LTN_ERROR_UNSUPPORTED_FEATURE, ErrorCode::UnsupportedFeature);
LTN_SAME(LTN_ERROR_IO, ErrorCode::Io);
LTN_SAME(LTN_ERROR_INVALID_SCENE, ErrorCode::InvalidScene);
LTN_SAME(LTN_ERROR_CANCELLED, ErrorCode::Cancelled);
LTN_SAME(LTN_ERROR_UNKNOWN_PARAMETER, ErrorCode::UnknownParameter);

LTN_SAME(LTN_PHASE_IDLE, Phase::Idle);
LTN_SAME(LTN_PHASE_PREPROCESS, Phase::Preprocess);
LTN_SAME(LTN_PHASE_RENDER, Phase::Render);
LTN_SAME(LTN_PHASE_DONE, Phase::Done);
LTN_SAME(LTN_PHASE_CANCELLED, Phase::Cancelled);
LTN_SAME(LTN_PHASE_FAILED, Phase::Failed);
LTN_SAME(LTN_PHASE_IMPORTONS, Phase::Importons);
LTN_SAME(LTN_PHASE_PHOTONS, Phase::Photons);
LTN_SAME(LTN_PHASE_BUILD, Phase::Build);
LTN_SAME(LTN_PHASE_LIGHT_IDS, Phase::LightIds);

LTN_SAME(LTN_LIGHT_MESH, LightKind::Mesh);
LTN_SAME(LTN_LIGHT_POINT, LightKind::Point);
LTN_SAME(LTN_LIGHT_SPOT, LightKind::Spot);
LTN_SAME(LTN_LIGHT_RECT, LightKind::Rect);
LTN_SAME(LTN_LIGHT_DISK, LightKind::Disk);
LTN_SAME(LTN_LIGHT_SUN, LightKind::Sun);

LTN_SAME(LTN_TYPE_INT, ParamType::Int);
LTN_SAME(LTN_TYPE_FLOAT, ParamType::Float);
LTN_SAME(LTN_TYPE_STRING, ParamType::String);
LTN_SAME(LTN_TYPE_BOOL, ParamType::Bool);

#undef LTN_SAME

}  // namespace lantern
