// The glTF 2.0 specification's MUST rules that decide what a file draws,
// checked on the parsed document before anything is loaded from it: every
// index into the document's arrays, every byte range and its alignment, the
// accessor types each attribute semantic allows (KHR_mesh_quantization's
// extra ones where the file declares it), and extensionsRequired. The policy
// (docs/bad-inputs.md, "glTF files that break the specification"): a rule
// whose breach leaves the author's picture ambiguous is an Error
// (InvalidScene) whose message starts with the JSON path of the value, e.g.
// "accessors[3].componentType: ..."; one Lantern can still read as the author
// meant is a warning with the same path. The first error found is thrown.
#pragma once
#include <functional>
#include <string>

namespace tinygltf {
class Model;
}

namespace lantern {

using GltfWarn = std::function<void(const std::string&)>;

void validate_gltf(const tinygltf::Model& model, const GltfWarn& warn);

// For a file tinygltf refused: the JSON path and reason of the refusals it
// reports without one (a primitive's `indices` or an image's `bufferView`
// past the end of its array), read from the raw .gltf or .glb bytes; "" when
// neither is the cause. Runs only after a refusal, so costs a valid file
// nothing.
std::string gltf_refusal_path(const unsigned char* data, size_t size);

}  // namespace lantern
