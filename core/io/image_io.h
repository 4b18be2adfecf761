// Images in and out, all through OpenImageIO. Buffers stay linear; only 8-bit
// outputs (PNG, JPEG) get the sRGB transfer function.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "scene/scene_desc.h"

namespace lantern {

// Writes RGBA float32 pixels (rows top to bottom). The format follows the
// extension: .exr (linear half/float), .png/.jpg (sRGB 8-bit), .hdr, .pfm, ...
// `metadata` goes into the file's attributes. Throws Error on failure.
void write_image(const std::string& path, int width, int height, const float* rgba,
                 const std::vector<std::pair<std::string, std::string>>& metadata);
// Why write_image could not write `path`'s format ("" if it can): the check a
// host makes before an hour's render rather than at its end. Only the name is
// read; nothing is created.
std::string image_format_problem(const std::string& path);

// A texture from decoded 8/16-bit texels (tinygltf's output): colours are
// sRGB-encoded, data (roughness/metallic, normals) is linear.
TextureDesc texture_from_srgb8(const std::string& name, int width, int height, int components, int bits,
                               const std::vector<unsigned char>& texels, bool srgb = true);
// A texture from an image file (the C API's textures): `color` images in 8
// or 16 bits are decoded from sRGB; data (normal maps) is read as stored.
// Alpha is kept where the file has it.
TextureDesc texture_from_file(const std::string& path, bool color = true);

float srgb_to_linear(float v);

}  // namespace lantern
