#include "scene/texture_set.h"

#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <mutex>
#include <string>

#include <tbb/parallel_for.h>

#include "util/error.h"

namespace lantern {

namespace {
constexpr int kTile = 64;  // OIIO's tile edge for our pyramids
// OIIO's cache holds copies of the tiles lookups touched; the pyramids are
// in memory anyway, so a modest limit costs re-copies only. All scenes share
// it (see TextureSet::Oiio), so each is charged its share: at most its
// pyramids' size.
constexpr double kCacheMB = 256;
}  // namespace

// One texture's MIP levels, rows top to bottom, `channels` floats per texel
// (RGB, or RGBA where the texture has alpha). Level 0 holds the texels as
// given: still sRGB-encoded for 8-bit colour images, because Cycles filters
// those bilinearly before decoding and a magnified texture's edges show it
// (filtering decoded texels puts textured-floor 2.5% off Cycles). Each
// coarser level halves the size (at least 1) and holds, in linear light, the
// mean of what lookups of the level above return over its area (half_level):
// averaging encoded values would darken a distant black-and-white checker
// from 0.5 to decode(0.5) = 0.21.
//
// Lookups whose footprint is under a texel, and every point lookup, read
// level 0 bilinearly here (full_resolution): they are most lookups, and
// OIIO's general sampler made textured-floor's whole render 30% slower for
// what four texel reads and three lerps do. OIIO's TextureSystem serves the
// filtered lookups: it sees levels 1 and coarser as an image of its own
// (its (s, t) span an image whatever its resolution), `mip`, which its tile
// cache holds and its anisotropic filter reads.
struct TextureSet::Pyramid {
  struct Level {
    int width, height;
    std::vector<float> texels;
  };
  // Reserved for all levels at once, so that building the coarser ones
  // (prepare_mip_levels, while other renders may read level 0) never moves
  // a level.
  std::vector<Level> levels;
  int planned_levels = 1;  // level 0, and the coarser ones once prepared
  int channels = 3;
  bool srgb = false, nearest = false;
  TextureWrap wrap_u = TextureWrap::Repeat, wrap_v = TextureWrap::Repeat;
  Vec3 mean{1.0f};
};

namespace {

using Pyramid = TextureSet::Pyramid;

// Texel index along an axis of n texels under a wrap mode (OIIO's wraps).
int wrap_index(int i, int n, TextureWrap mode) {
  switch (mode) {
    case TextureWrap::Clamp: return std::min(std::max(i, 0), n - 1);
    case TextureWrap::Mirror: {
      int m = ((i % (2 * n)) + 2 * n) % (2 * n);
      return m < n ? m : 2 * n - 1 - m;
    }
    case TextureWrap::Repeat: break;
  }
  return ((i % n) + n) % n;
}

// The next coarser level: each of its texels is the mean, over the area it
// covers, of what lookups of `src` return there (bilinear, decoded after
// filtering where `srgb`: src is level 0, still encoded), so that a coarse
// level agrees with the average a pixel of full-resolution lookups would
// take, Cycles' image included. (The mean of the texels themselves would
// not: between a dark and a bright encoded texel the decoded ramp sags, and
// a black-and-white checker of 8-texel checks would come out 5% bright.)
// Two samples per source texel along each axis (at a quarter and three
// quarters when halving: the mean of a bilinear ramp exactly), more where an
// odd size makes a destination texel span a fraction more.
Pyramid::Level half_level(const Pyramid::Level& src, int channels, bool srgb, TextureWrap wrap_u, TextureWrap wrap_v) {
  Pyramid::Level dst{std::max(1, src.width / 2), std::max(1, src.height / 2), {}};
  dst.texels.assign(size_t(dst.width) * dst.height * channels, 0.0f);
  // Where each sample reads along an axis: its two texels (wrapped) and the
  // weight of the second, the same for every row or column.
  struct Tap {
    int i0, i1;
    float a;
  };
  auto taps = [](int src_n, int dst_n, TextureWrap wrap, int& per_texel) {
    float span = float(src_n) / dst_n;
    per_texel = 2 * int(std::ceil(span - 1e-4f));
    std::vector<Tap> t;
    for (int d = 0; d < dst_n; ++d)
      for (int k = 0; k < per_texel; ++k) {
        float f = (d + (k + 0.5f) / per_texel) * span - 0.5f, f0 = std::floor(f);
        t.push_back({wrap_index(int(f0), src_n, wrap), wrap_index(int(f0) + 1, src_n, wrap), f - f0});
      }
    return t;
  };
  int nx, ny;
  const std::vector<Tap> tx = taps(src.width, dst.width, wrap_u, nx), ty = taps(src.height, dst.height, wrap_v, ny);
  // sRGB decoding through a table: the pow() per sample would be most of a
  // 4096 x 4096 texture's pyramid time; interpolating 4096 entries is
  // accurate to 2e-6.
  static const std::vector<float> decoded = [] {
    std::vector<float> t(4097);
    for (size_t k = 0; k < t.size(); ++k) t[k] = TextureSet::decode_srgb(float(k) / 4096);
    return t;
  }();
  auto decode = [&](float v) {
    float f = std::min(std::max(v, 0.0f), 1.0f) * 4096, f0 = std::floor(std::min(f, 4095.0f));
    size_t k = size_t(f0);
    return decoded[k] + (decoded[k + 1] - decoded[k]) * (f - f0);
  };
  tbb::parallel_for(0, dst.height, [&](int y) {
    float sum[4];
    for (int x = 0; x < dst.width; ++x) {
      std::fill(sum, sum + 4, 0.0f);
      for (int j = 0; j < ny; ++j) {
        const Tap& v = ty[size_t(y) * ny + j];
        const float* row0 = &src.texels[size_t(v.i0) * src.width * channels];
        const float* row1 = &src.texels[size_t(v.i1) * src.width * channels];
        for (int i = 0; i < nx; ++i) {
          const Tap& u = tx[size_t(x) * nx + i];
          for (int c = 0; c < channels; ++c) {
            float top = row0[u.i0 * channels + c] * (1 - u.a) + row0[u.i1 * channels + c] * u.a;
            float bottom = row1[u.i0 * channels + c] * (1 - u.a) + row1[u.i1 * channels + c] * u.a;
            float value = top * (1 - v.a) + bottom * v.a;
            sum[c] += srgb && c < 3 ? decode(value) : value;
          }
        }
      }
      float* out = &dst.texels[(size_t(y) * dst.width + x) * channels];
      for (int c = 0; c < channels; ++c) out[c] = sum[c] / float(nx * ny);
    }
  });
  return dst;
}

// The ImageInput OIIO's cache reads our pyramids through: the cache calls
// it with the configuration TextureSet registered the image with, which
// carries the pyramid's address and the levels this image is (its MIP level
// m is the pyramid's level first + m). Reads copy texels; tiles past the
// image's edge are padded with zeros (OIIO never reads those texels).
class PyramidInput final : public OIIO::ImageInput {
 public:
  static OIIO::ImageInput* create() { return new PyramidInput; }
  const char* format_name() const override { return "lantern-pyramid"; }
  bool open(const std::string&, OIIO::ImageSpec&) override { return false; }  // only with the configuration
  bool open(const std::string&, OIIO::ImageSpec& spec, const OIIO::ImageSpec& config) override {
    const OIIO::ParamValue* p = config.find_attribute("lantern:pyramid", OIIO::TypeDesc::PTR);
    if (!p) return false;
    pyramid_ = *static_cast<const Pyramid* const*>(p->data());
    first_ = config.get_int_attribute("lantern:first_level", 0);
    count_ = config.get_int_attribute("lantern:levels", 1);
    if (!seek_subimage(0, 0)) return false;
    spec = m_spec;
    return true;
  }
  bool close() override { return true; }
  int current_miplevel() const override { return level_; }
  bool seek_subimage(int subimage, int miplevel) override {
    const Pyramid::Level* found = level(subimage, miplevel);
    if (!found) return false;
    level_ = miplevel;
    const Pyramid::Level& l = *found;
    m_spec = OIIO::ImageSpec(l.width, l.height, pyramid_->channels, OIIO::TypeDesc::FLOAT);
    m_spec.tile_width = m_spec.tile_height = kTile;
    m_spec.tile_depth = 1;
    return true;
  }
  bool read_native_scanline(int subimage, int miplevel, int y, int, void* data) override {
    const Pyramid::Level* l = level(subimage, miplevel);
    if (!l || y < 0 || y >= l->height) return false;
    size_t row = size_t(l->width) * pyramid_->channels;
    std::memcpy(data, &l->texels[size_t(y) * row], row * sizeof(float));
    return true;
  }
  bool read_native_tile(int subimage, int miplevel, int x, int y, int, void* data) override {
    const Pyramid::Level* l = level(subimage, miplevel);
    if (!l || x < 0 || y < 0 || x >= l->width || y >= l->height) return false;
    int c = pyramid_->channels;
    float* out = static_cast<float*>(data);
    int w = std::min(kTile, l->width - x);
    if (w < kTile || l->height - y < kTile) std::fill(out, out + size_t(kTile) * kTile * c, 0.0f);  // a partial tile's padding
    for (int ty = 0; ty < std::min(kTile, l->height - y); ++ty)
      std::memcpy(out + size_t(ty) * kTile * c, &l->texels[(size_t(y + ty) * l->width + x) * c], size_t(w) * c * sizeof(float));
    return true;
  }

 private:
  const Pyramid::Level* level(int subimage, int miplevel) const {
    // Only levels that existed when this image was registered: count_.
    if (!pyramid_ || subimage != 0 || miplevel < 0 || miplevel >= count_) return nullptr;
    return &pyramid_->levels[size_t(first_ + miplevel)];
  }
  const Pyramid* pyramid_ = nullptr;
  int first_ = 0, count_ = 1, level_ = 0;
};

OIIO::TextureOpt::Wrap oiio_wrap(TextureWrap w) {
  switch (w) {
    case TextureWrap::Clamp: return OIIO::TextureOpt::WrapClamp;
    case TextureWrap::Mirror: return OIIO::TextureOpt::WrapMirror;
    case TextureWrap::Repeat: break;
  }
  return OIIO::TextureOpt::WrapPeriodic;
}

// How OIIO filters the coarser levels: anisotropically over the footprint,
// bilinear within a level (OIIO's default is bicubic when magnifying).
// Nearest-filtered textures have no coarser levels.
OIIO::TextureOpt mip_options(const Pyramid& p) {
  OIIO::TextureOpt opt;
  opt.swrap = oiio_wrap(p.wrap_u);
  opt.twrap = oiio_wrap(p.wrap_v);
  opt.interpmode = OIIO::TextureOpt::InterpBilinear;
  opt.mipmode = OIIO::TextureOpt::MipModeAniso;
  return opt;
}

// Brings a coordinate into one period (the wrap mode still filters across
// the seam) and a non-finite one (a fuzzer's NaN uv) to 0, so that OIIO's
// float-to-texel conversions only see sane numbers.
float reduce(float x, TextureWrap mode) {
  if (!std::isfinite(x)) return 0;
  switch (mode) {
    case TextureWrap::Clamp: return std::min(std::max(x, -1.0f), 2.0f);
    case TextureWrap::Mirror: return x - 2 * std::floor(0.5f * x);
    case TextureWrap::Repeat: break;
  }
  return x - std::floor(x);
}
// Level 0 at (s, t): bilinear between the four nearest texel centres (or
// the nearest texel), wrapped, channels [first, first + n). What Cycles'
// Linear and Closest read.
void full_resolution(const Pyramid& p, float s, float t, int first, int n, float* out) {
  const Pyramid::Level& l = p.levels[0];
  auto texel = [&](int x, int y) {
    return &l.texels[(size_t(wrap_index(y, l.height, p.wrap_v)) * l.width + wrap_index(x, l.width, p.wrap_u)) * p.channels + first];
  };
  float fx = s * l.width, fy = t * l.height;
  if (p.nearest) {
    const float* v = texel(int(std::floor(fx)), int(std::floor(fy)));
    std::copy(v, v + n, out);
    return;
  }
  fx -= 0.5f;
  fy -= 0.5f;
  float x0 = std::floor(fx), y0 = std::floor(fy), ax = fx - x0, ay = fy - y0;
  int ix = int(x0), iy = int(y0);
  const float *a = texel(ix, iy), *b = texel(ix + 1, iy), *c = texel(ix, iy + 1), *d = texel(ix + 1, iy + 1);
  for (int k = 0; k < n; ++k) out[k] = (a[k] * (1 - ax) + b[k] * ax) * (1 - ay) + (c[k] * (1 - ax) + d[k] * ax) * ay;
}

// A derivative wider than the whole texture reads its coarsest level anyway.
float sane_derivative(float d) { return std::isfinite(d) ? std::min(std::max(d, -1.0f), 1.0f) : 0.0f; }

// OIIO's shared TextureSystem, configured once. Lantern does not create a
// private one per scene: OIIO 2.4's TextureSystem::destroy deletes it through
// a mistyped pointer (AddressSanitizer's new-delete-type-mismatch, inside
// libOpenImageIO), so every sanitizer build would fail. Each scene's images
// get names no other scene uses, and a scene's destruction invalidates them:
// the cache closes their inputs and drops their tiles, and nothing asks for
// those names again.
OIIO::TextureSystem* shared_texture_system() {
  static OIIO::TextureSystem* ts = [] {
    OIIO::TextureSystem* t = OIIO::TextureSystem::create(true);
    t->attribute("max_memory_MB", float(kCacheMB));
    t->attribute("autotile", 0);
    t->attribute("automip", 0);
    t->attribute("deduplicate", 0);
    return t;
  }();
  return ts;
}

}  // namespace


struct TextureSet::Oiio {
  OIIO::TextureSystem* system = nullptr;
  std::vector<OIIO::ustring> names;
  std::string prefix;          // this set's image names
  // Null until prepare_mip_levels: a scene never filtered never starts OIIO.
  std::once_flag mip_once;     // prepare_mip_levels
  std::atomic<bool> mips_ready{false};
  std::vector<OIIO::TextureSystem::TextureHandle*> mip;  // per texture; null: no coarser level
  OIIO::TextureSystem::TextureHandle* add(const Pyramid& p, const std::string& name, int first, int count) {
    OIIO::ImageSpec config;
    const Pyramid* address = &p;
    config.attribute("lantern:pyramid", OIIO::TypeDesc::PTR, &address);
    config.attribute("lantern:first_level", first);
    config.attribute("lantern:levels", count);
    OIIO::ustring file(name);
    names.push_back(file);
    OIIO::TextureSystem::TextureHandle* handle = nullptr;
    if (system->imagecache()->add_file(file, &PyramidInput::create, &config)) handle = system->get_texture_handle(file);
    if (!handle || !system->good(handle))
      throw Error(ErrorCode::Unknown, "OpenImageIO refused texture " + name + ": " + system->geterror());
    return handle;
  }
  ~Oiio() {
    for (OIIO::ustring n : names) system->invalidate(n, true);
  }
};

TextureSet::TextureSet(const std::vector<TextureDesc>& descs) : oiio_(std::make_unique<Oiio>()) {
  for (const TextureDesc& t : descs) {
    if (t.width <= 0 || t.height <= 0 || t.rgb.size() != size_t(t.width) * t.height * 3 ||
        (!t.alpha.empty() && t.alpha.size() != size_t(t.width) * t.height))
      throw Error(ErrorCode::InvalidScene, "texture '" + t.name + "' has inconsistent size");
    if (int(t.wrap_u) > int(TextureWrap::Mirror) || int(t.wrap_v) > int(TextureWrap::Mirror))
      throw Error(ErrorCode::InvalidScene, "texture '" + t.name + "' has an unknown wrap mode");
    auto p = std::make_unique<Pyramid>();
    p->channels = t.alpha.empty() ? 3 : 4;
    p->srgb = t.srgb;
    p->nearest = t.nearest;
    p->wrap_u = t.wrap_u;
    p->wrap_v = t.wrap_v;
    Pyramid::Level top{t.width, t.height, {}};
    size_t n = size_t(t.width) * t.height;
    top.texels.resize(n * p->channels);
    Vec3 sum(0.0f);
    for (size_t i = 0; i < n; ++i) {
      float* out = &top.texels[i * p->channels];
      for (int c = 0; c < 3; ++c) {
        float v = t.rgb[i * 3 + c];
        out[c] = std::isfinite(v) && v > 0 ? v : 0;  // NaN texels would poison every path
      }
      if (p->channels == 4) out[3] = std::isfinite(t.alpha[i]) ? std::min(std::max(t.alpha[i], 0.0f), 1.0f) : 1.0f;
      sum += t.srgb ? Vec3(decode_srgb(out[0]), decode_srgb(out[1]), decode_srgb(out[2])) : Vec3(out[0], out[1], out[2]);
    }
    p->mean = sum / float(n);
    // Nearest filtering (glTF's NEAREST, Blender's Closest) reads full
    // resolution only, as Cycles does: no pyramid; nor where a glTF sampler
    // asks for none.
    planned_bytes_ += top.texels.size() * sizeof(float);
    if (!p->nearest && t.mipmaps)
      for (int w = t.width, h = t.height; w > 1 || h > 1; ++p->planned_levels) {
        w = std::max(1, w / 2);
        h = std::max(1, h / 2);
        planned_bytes_ += size_t(w) * h * p->channels * sizeof(float);
      }
    p->levels.reserve(size_t(p->planned_levels));
    p->levels.push_back(std::move(top));
    textures_.push_back(std::move(p));
  }
  if (textures_.empty()) return;

  cache_bytes_ = std::min(planned_bytes_, size_t(kCacheMB * (1 << 20)));
  static std::atomic<uint64_t> next_set{0};  // names no other scene uses
  oiio_->prefix = "lantern-" + std::to_string(next_set++) + "-texture-";
  oiio_->mip.assign(textures_.size(), nullptr);  // sized now: prepare_mip_levels only fills it
}

void TextureSet::prepare_mip_levels() const {
  std::call_once(oiio_->mip_once, [this] {
    if (!textures_.empty()) oiio_->system = shared_texture_system();
    for (size_t i = 0; i < textures_.size(); ++i) {
      Pyramid& p = *textures_[i];
      while (int(p.levels.size()) < p.planned_levels)
        p.levels.push_back(half_level(p.levels.back(), p.channels, p.srgb && p.levels.size() == 1, p.wrap_u, p.wrap_v));
      if (p.planned_levels > 1) oiio_->mip[i] = oiio_->add(p, oiio_->prefix + std::to_string(i) + "-mip", 1, p.planned_levels - 1);
    }
    oiio_->mips_ready.store(true, std::memory_order_release);
  });
}

TextureSet::~TextureSet() = default;

Vec3 TextureSet::rgb(uint32_t i, const TextureFootprint& at) const {
  const Pyramid& p = *textures_[i];
  const int w = p.levels[0].width, h = p.levels[0].height;
  float s = reduce(at.uv.x, p.wrap_u), t = reduce(at.uv.y, p.wrap_v);
  float dsdx = sane_derivative(at.duvdx.x), dtdx = sane_derivative(at.duvdx.y);
  float dsdy = sane_derivative(at.duvdy.x), dtdy = sane_derivative(at.duvdy.y);
  // The footprint's longer axis in full-resolution texels picks the source:
  // under one texel level 0, over two `mip`, a blend between (no seam where
  // the choice changes).
  float texels = std::sqrt(std::max(dsdx * dsdx * w * w + dtdx * dtdx * h * h, dsdy * dsdy * w * w + dtdy * dtdy * h * h));
  const bool mips = oiio_->mips_ready.load(std::memory_order_acquire) && oiio_->mip[i];
  float to_mip = mips ? std::min(std::max(texels - 1, 0.0f), 1.0f) : 0.0f;
  Vec3 v(0.0f);
  if (to_mip < 1) {  // full resolution, bilinear, decoded after filtering
    float c[3] = {0, 0, 0};
    full_resolution(p, s, t, 0, 3, c);
    v = p.srgb ? Vec3(decode_srgb(c[0]), decode_srgb(c[1]), decode_srgb(c[2])) : Vec3(c[0], c[1], c[2]);
    v *= 1 - to_mip;
  }
  if (to_mip > 0) {  // the linear pyramid, filtered over the footprint (anisotropic)
    float c[3] = {0, 0, 0};
    OIIO::TextureOpt opt = mip_options(p);
    oiio_->system->texture(oiio_->mip[i], nullptr, opt, s, t, dsdx, dtdx, dsdy, dtdy, 3, c);
    v += Vec3(c[0], c[1], c[2]) * to_mip;
  }
  return v;
}

float TextureSet::alpha(uint32_t i, Vec2 uv) const {
  const Pyramid& p = *textures_[i];
  if (p.channels < 4) return 1;
  float a = 1;
  full_resolution(p, reduce(uv.x, p.wrap_u), reduce(uv.y, p.wrap_v), 3, 1, &a);
  return a;
}

Vec3 TextureSet::mean(uint32_t i) const { return textures_[i]->mean; }

size_t TextureSet::bytes() const { return planned_bytes_ + cache_bytes_; }

}  // namespace lantern
