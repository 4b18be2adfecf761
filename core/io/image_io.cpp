#include "io/image_io.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>

#include "util/memory.h"
#include "util/error.h"

namespace lantern {

namespace OIIO_NS = OIIO;

float srgb_to_linear(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }

static std::string lower_extension(const std::string& path) {
  // The file name's, not a directory's: "renders.v2/frame" has none.
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  std::string e = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

namespace {
std::string no_format_message(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext.empty()) return "cannot write '" + path + "': the name has no extension to choose the image format (.exr, .png, ...)";
  return "cannot write '" + path + "': no image format for extension '." + ext + "'";
}
}  // namespace

std::string image_format_problem(const std::string& path) {
  // OpenImageIO finds the writer by the name alone: create() opens no file.
  return OIIO_NS::ImageOutput::create(path) ? "" : no_format_message(path);
}

void write_image(const std::string& path, int width, int height, const float* rgba,
                 const std::vector<std::pair<std::string, std::string>>& metadata) {
  std::string ext = lower_extension(path);
  bool eight_bit = ext == "png" || ext == "jpg" || ext == "jpeg" || ext == "bmp" || ext == "tga";
  auto out = OIIO_NS::ImageOutput::create(path);
  // The name is the problem, not the disk: the code ltnCheckImagePath gives.
  if (!out) throw Error(ErrorCode::InvalidArgument, no_format_message(path));
  int channels = (ext == "jpg" || ext == "jpeg" || ext == "hdr") ? 3 : 4;  // these formats hold no alpha
  OIIO_NS::ImageSpec spec(width, height, channels, eight_bit ? OIIO_NS::TypeDesc::UINT8 : OIIO_NS::TypeDesc::FLOAT);
  for (const auto& [k, v] : metadata) spec.attribute(k, v);
  if (ext == "exr") spec.attribute("compression", "zip");
  spec.attribute("oiio:ColorSpace", eight_bit ? "sRGB" : "Linear");
  std::vector<float> pixels(size_t(width) * height * channels);
  for (size_t i = 0; i < size_t(width) * height; ++i)
    for (int c = 0; c < channels; ++c) {
      float v = rgba[i * 4 + c];
      if (eight_bit && c < 3) {
        v = std::min(std::max(v, 0.0f), 1.0f);
        v = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1 / 2.4f) - 0.055f;
      }
      pixels[i * channels + c] = v;
    }
  if (!out->open(path, spec)) throw Error(ErrorCode::Io, "cannot write '" + path + "': " + out->geterror());
  bool ok = out->write_image(OIIO_NS::TypeDesc::FLOAT, pixels.data());
  std::string err = ok ? "" : out->geterror();
  if (!out->close() || !ok) throw Error(ErrorCode::Io, "cannot write '" + path + "': " + (err.empty() ? out->geterror() : err));
}

namespace {
// An alpha channel that is 1 everywhere is no coverage at all: dropped, so
// the texture costs no memory for it and its material needs no filter.
void drop_opaque_alpha(TextureDesc& t) {
  if (std::all_of(t.alpha.begin(), t.alpha.end(), [](float a) { return a >= 1; })) t.alpha.clear();
}
}  // namespace

// An image file as a texture: RGB, plus alpha where the file has it (grey +
// alpha or RGBA). Colour images stored in 8 or 16 bits are sRGB-encoded and
// decoded here; data images (normal maps) and float files are read as they are.
TextureDesc texture_from_file(const std::string& path, bool color) {
  auto in = OIIO_NS::ImageInput::open(path);
  if (!in) throw Error(ErrorCode::Io, "cannot read image '" + path + "': " + OIIO_NS::geterror());
  const OIIO_NS::ImageSpec& spec = in->spec();
  TextureDesc t;
  t.name = path;
  t.width = spec.width;
  t.height = spec.height;
  int nc = spec.nchannels;
  check_scene_allocation(double(t.width) * t.height * (nc + 4) * 4, "image '" + path + "'", "the image");
  std::vector<float> all(size_t(t.width) * t.height * nc);
  if (!in->read_image(0, 0, 0, nc, OIIO_NS::TypeDesc::FLOAT, all.data()))
    throw Error(ErrorCode::Io, "cannot read image '" + path + "': " + in->geterror());
  bool encoded = color && (spec.format.basetype == OIIO_NS::TypeDesc::UINT8 || spec.format.basetype == OIIO_NS::TypeDesc::UINT16);
  size_t n = size_t(t.width) * t.height;
  t.rgb.resize(n * 3);
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      float v = all[i * nc + (nc <= 2 ? 0 : std::min(c, nc - 1))];
      t.rgb[i * 3 + c] = encoded ? srgb_to_linear(v) : v;
    }
  if (nc == 2 || nc == 4) {
    t.alpha.resize(n);
    for (size_t i = 0; i < n; ++i) t.alpha[i] = all[i * nc + nc - 1];
    drop_opaque_alpha(t);
  }
  return t;
}

TextureDesc texture_from_srgb8(const std::string& name, int width, int height, int components, int bits,
                               const std::vector<unsigned char>& texels, bool srgb) {
  TextureDesc t;
  t.name = name;
  size_t bytes = bits == 16 ? 2 : 1;
  if (width <= 0 || height <= 0 || components <= 0 || texels.size() < size_t(width) * height * components * bytes)
    throw Error(ErrorCode::InvalidScene, "texture '" + name + "' has inconsistent dimensions");
  t.width = width;
  t.height = height;
  t.srgb = srgb;
  t.rgb.resize(size_t(width) * height * 3);
  float scale = bits == 16 ? 1 / 65535.0f : 1 / 255.0f;
  for (size_t i = 0; i < size_t(width) * height; ++i)
    for (int c = 0; c < 3; ++c) {
      size_t k = i * components + (components <= 2 ? 0 : std::min(c, components - 1));  // grey(+alpha): grey in all three
      float v = bits == 16 ? float(texels[2 * k] | (texels[2 * k + 1] << 8)) : float(texels[k]);
      t.rgb[i * 3 + c] = v * scale;
    }
  if (components == 2 || components == 4) {  // grey + alpha, RGBA: alpha is linear coverage
    t.alpha.resize(size_t(width) * height);
    for (size_t i = 0; i < t.alpha.size(); ++i) {
      size_t k = i * components + components - 1;
      float v = bits == 16 ? float(texels[2 * k] | (texels[2 * k + 1] << 8)) : float(texels[k]);
      t.alpha[i] = v * scale;
    }
    drop_opaque_alpha(t);
  }
  return t;
}



}  // namespace lantern
