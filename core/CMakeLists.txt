# lantern_core: the renderer itself (static, position-independent, hidden
# symbols). Only capi/ links it into liblantern.so; tests may link it directly.
add_library(lantern_core STATIC
  # the layers, lowest first (docs/ARCHITECTURE.md; tools/check_layers.py keeps them)
  util/memory.cpp
  util/number_text.cpp
  sample/distribution.cpp
  sample/pixel_filter.cpp
  scene/camera.cpp
  scene/light.cpp
  scene/material_check.cpp
  scene/scene.cpp
  scene/texture_set.cpp
  shading/bsdf.cpp
  shading/ggx_albedo.cpp
  shading/principled_v2.cpp
  shading/shading_point.cpp
  light/direct_light.cpp
  light/emission.cpp
  light/light_bvh.cpp
  light/light_sampler.cpp
  photon/importance.cpp
  photon/light_id_map.cpp
  photon/photon_tracer.cpp
  photon/radiance_cache.cpp
  photon/disc_coverage.cpp
  photon/radiance_estimate.cpp
  photon/top_view.cpp
  photon/visibility.cpp
  integrator/integrator.cpp
  integrator/path.cpp
  integrator/photon.cpp
  render/border.cpp
  render/film.cpp
  render/passes.cpp
  render/memory_budget.cpp
  render/params.cpp
  render/renderer.cpp
  render/seen_emission.cpp
  render/settings.cpp
  # beside the stack: files in and out
  io/gltf_loader.cpp
  io/gltf_validate.cpp
  io/image_io.cpp
)
target_include_directories(lantern_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The GGX albedo tables Principled v2 reads (shading/ggx_albedo.h), computed
# at build time by a small generator (shading/ggx_albedo_gen.cpp, ~4 s),
# optimised and uninstrumented whatever the build (the fuzz build's flags
# replaced: it is a build tool, not the library).
add_executable(ggx_albedo_gen shading/ggx_albedo_gen.cpp)
set_target_properties(ggx_albedo_gen PROPERTIES COMPILE_OPTIONS "-O2" LINK_OPTIONS "")
set(LANTERN_GGX_TABLES ${CMAKE_CURRENT_BINARY_DIR}/generated/ggx_albedo_tables.inc)
add_custom_command(OUTPUT ${LANTERN_GGX_TABLES}
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
                   COMMAND ggx_albedo_gen ${LANTERN_GGX_TABLES}
                   DEPENDS ggx_albedo_gen
                   COMMENT "Computing the GGX albedo tables (Principled v2)")
target_sources(lantern_core PRIVATE ${LANTERN_GGX_TABLES})
target_include_directories(lantern_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(lantern_core PUBLIC embree TBB::tbb PkgConfig::OIIO)
# stb_image, which tinygltf decodes images with: the loader reads image
# headers with it before decoding (io/gltf_loader.cpp, load_image_checked).
find_library(STB_LIBRARY stb REQUIRED)
target_include_directories(lantern_core SYSTEM PRIVATE /usr/include/stb)
target_link_libraries(lantern_core PUBLIC ${STB_LIBRARY})
if(LANTERN_FUZZ)
  # The fuzz build instruments the glTF parser as well (see io/tinygltf_impl.cpp).
  target_sources(lantern_core PRIVATE io/tinygltf_impl.cpp)
else()
  target_link_libraries(lantern_core PUBLIC TinyGLTF::TinyGLTF)
endif()
