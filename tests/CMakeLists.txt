# Tests (ctest). Core unit tests link the core; everything else goes through
# the public C API, as a host would.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(core_tests core/tangent_test.cpp core/sampler_test.cpp core/distribution_test.cpp core/seen_emission_test.cpp core/bsdf_test.cpp core/kdtree_test.cpp core/visibility_shortcut_test.cpp core/disc_coverage_test.cpp
               core/photon_test.cpp core/camera_test.cpp core/light_sampler_test.cpp core/microfacet_test.cpp
               core/texture_test.cpp core/pixel_filter_test.cpp core/border_test.cpp core/exposure_test.cpp core/progress_test.cpp
               core/gltf_validation_test.cpp core/ggx_albedo_test.cpp core/principled_v2_test.cpp)
target_link_libraries(core_tests PRIVATE lantern_core GTest::gtest_main)
target_compile_definitions(core_tests PRIVATE LANTERN_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

add_executable(api_tests api/texture_api_test.cpp api/analytic_test.cpp api/misuse_test.cpp api/render_control_test.cpp api/photon_api_test.cpp
                         api/light_api_test.cpp api/seen_emission_test.cpp api/photon_leak_test.cpp api/parameter_tables_test.cpp
                         api/live_objects_test.cpp api/passes_test.cpp)
target_link_libraries(api_tests PRIVATE lantern GTest::gtest_main)
# GCC 12 misreads vector::insert of initializer lists in test_scenes.h (a known false positive)
target_compile_options(api_tests PRIVATE -Wno-stringop-overflow)
target_compile_definitions(api_tests PRIVATE LANTERN_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
                                              LANTERN_HEADER="${PROJECT_SOURCE_DIR}/capi/include/lantern/lantern.h")
gtest_discover_tests(api_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# lantern.h must compile as strict C99.
add_library(header_c99 OBJECT api/header_c99.c)
target_include_directories(header_c99 PRIVATE ${PROJECT_SOURCE_DIR}/capi/include)
set_target_properties(header_c99 PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(header_c99 PRIVATE -std=c99 -pedantic -Wall -Wextra -Werror)
add_test(NAME header_is_c99 COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target header_c99)

# core/ is a stack of layers, each including only those below it (docs/ARCHITECTURE.md).
add_test(NAME core_layers COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/check_layers.py ${PROJECT_SOURCE_DIR}/core)

# Only ltn* symbols leave liblantern.so.
add_test(NAME exported_symbols_are_ltn_only
         COMMAND sh -c "! nm -D --defined-only $<TARGET_FILE:lantern> | awk '{print $3}' | grep -v '^ltn' | grep ."
)

# README's parameter tables (renderer, material) against the library's own (names and defaults).
add_test(NAME readme_parameters COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/readme_params_test.py $<TARGET_FILE:lantern_cli> ${PROJECT_SOURCE_DIR}/README.md $<TARGET_FILE:lantern>)
# It loads liblantern into Python (ctypes): under AddressSanitizer the ASan runtime must
# come first, so it is preloaded, and Python's own allocations at exit are not leak-checked.
if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  set_tests_properties(readme_parameters PROPERTIES ENVIRONMENT "LD_PRELOAD=${asan_runtime};ASAN_OPTIONS=detect_leaks=0")
endif()
add_test(NAME cli_bad_input COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input_test.sh $<TARGET_FILE:lantern_cli> ${PROJECT_SOURCE_DIR}/scenes)
add_test(NAME bench_bad_input COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench_bad_input_test.sh $<TARGET_FILE_DIR:ray_throughput>)
add_test(NAME c_example_cornell COMMAND cornell_c ${CMAKE_BINARY_DIR}/cornell_c.png 4)
add_test(NAME c_example_host COMMAND host_c ${CMAKE_BINARY_DIR}/host_c 4)
set_tests_properties(c_example_host PROPERTIES PASS_REGULAR_EXPRESSION "render 2: cancelled after [1-9][0-9]* spp, as asked")

# Lantern `path` against Blender Cycles, an independent renderer.
add_test(NAME cycles_crosscheck
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cycles/crosscheck.py
                 --lantern $<TARGET_FILE:lantern_cli> --scenes ${PROJECT_SOURCE_DIR}/scenes
                 --work ${CMAKE_BINARY_DIR}/cycles_crosscheck)
set_tests_properties(cycles_crosscheck PROPERTIES TIMEOUT 900)

# Real glTF files written by others (Khronos samples): none may crash, hang or render NaN.
add_test(NAME gltf_corpus_smoke
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/corpus_smoke_test.py $<TARGET_FILE:lantern_cli>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/gltf-samples ${CMAKE_BINARY_DIR}/corpus_smoke)
set_tests_properties(gltf_corpus_smoke PROPERTIES TIMEOUT 900)
# Node transforms: the arrows of OrientationTest land where quaternions and matrices put them.
add_test(NAME gltf_orientation
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/orientation_test.py $<TARGET_FILE:lantern_cli>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/gltf-samples/OrientationTest/glTF-Binary/OrientationTest.glb
                 ${CMAKE_BINARY_DIR}/orientation)
# ... and seven of them against Cycles through Blender's own glTF importer (issue 8).
add_test(NAME gltf_corpus_cycles
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cycles/corpus_crosscheck.py
                 --lantern $<TARGET_FILE:lantern_cli> --corpus ${CMAKE_CURRENT_SOURCE_DIR}/data/gltf-samples
                 --work ${CMAKE_BINARY_DIR}/corpus_cycles)
set_tests_properties(gltf_corpus_cycles PROPERTIES TIMEOUT 900)

# The Blender add-on, installed from the built zip into a fresh user scripts
# folder, in headless Blender: against Cycles, cancel, warnings, bad setups.
# In Debian's Blender 3.4 and in each PyPI bpy that tools/python_envs.sh made
# (.venv/bpy-*: 4.2 LTS and the newest), each against its own Cycles.
set(ADDON_TEST_ARGS ${CMAKE_CURRENT_SOURCE_DIR}/blender/addon_test.py ${CMAKE_BINARY_DIR}/lantern-blender-addon.zip
    ${PROJECT_SOURCE_DIR}/blender_addon/lantern ${PROJECT_SOURCE_DIR}/scenes ${CMAKE_BINARY_DIR}/lantern-blender-extension.zip)
set(ADDON_TEST_TAIL "-- --zip \"$3\" --source \"$4\" --scenes \"$5\" --extension \"$6\" --work \"$1\"")
add_test(NAME blender_addon
         COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1/scripts\" && BLENDER_USER_SCRIPTS=\"$1/scripts\" blender -b --factory-startup --python \"$2\" ${ADDON_TEST_TAIL}"
                 sh ${CMAKE_BINARY_DIR}/blender_addon_test ${ADDON_TEST_ARGS})
set_tests_properties(blender_addon PROPERTIES TIMEOUT 900)
file(GLOB BPY_VENVS LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/.venv/bpy-*)
foreach(venv ${BPY_VENVS})
  get_filename_component(name ${venv} NAME)
  add_test(NAME blender_addon_${name}
           COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1/scripts\" \"$1/config\" && BLENDER_USER_SCRIPTS=\"$1/scripts\" BLENDER_USER_CONFIG=\"$1/config\" \"$7\" \"$2\" ${ADDON_TEST_TAIL}"
                   sh ${CMAKE_BINARY_DIR}/blender_addon_test_${name} ${ADDON_TEST_ARGS} ${venv}/bin/python)
  set_tests_properties(blender_addon_${name} PROPERTIES TIMEOUT 1200)
endforeach()
add_subdirectory(fuzz)

# The installed package, as hosts use it: find_package(Lantern) builds
# capi/examples, pkg-config builds a C file (tests/package/).
add_test(NAME package_consumers
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/package_consumers.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/package_consumers ${CMAKE_INSTALL_LIBDIR} ${PROJECT_VERSION}
                 ${CMAKE_C_COMPILER} "${CMAKE_C_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}")
set_tests_properties(package_consumers PROPERTIES TIMEOUT 300)

# The C ABI checker (tools/check_abi.py), on deliberately edited copies of lantern.h.
add_test(NAME abi_check_selftest
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/package/check_abi_selftest.py
                 ${PROJECT_SOURCE_DIR}/capi/include/lantern/lantern.h ${CMAKE_BINARY_DIR}/abi_check_selftest ${CMAKE_C_COMPILER})

# The C ABI against the committed baseline capi/abi/lantern.abi: a change
# needs the version bump docs/c-api-versioning.md asks for, then --update.
add_test(NAME abi_baseline
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/check_abi.py --cc ${CMAKE_C_COMPILER}
                 $<TARGET_FILE:lantern> ${PROJECT_SOURCE_DIR}/capi/include/lantern/lantern.h)

# A C type per handle kind: the right kind compiles (in the default build);
# a material where a mesh is wanted must not, in C or in C++.
foreach(lang c cpp)
  add_library(handle_kinds_${lang} OBJECT api/handle_kinds.${lang})
  add_library(handle_kinds_wrong_${lang} OBJECT EXCLUDE_FROM_ALL api/handle_kinds.${lang})
  target_compile_definitions(handle_kinds_wrong_${lang} PRIVATE WRONG_KIND)
  foreach(t handle_kinds_${lang} handle_kinds_wrong_${lang})
    target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/capi/include)
    target_compile_options(${t} PRIVATE $<$<COMPILE_LANGUAGE:C>:-Werror=incompatible-pointer-types>)
  endforeach()
  add_test(NAME wrong_handle_kind_does_not_compile_${lang}
           COMMAND sh -c "! ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target handle_kinds_wrong_${lang} > wrong_kind_${lang}.log 2>&1 && grep -E 'incompatible-pointer-types|cannot convert' wrong_kind_${lang}.log")
endforeach()

# lantern.hpp wraps every C call.
add_test(NAME cpp_wrapper_covers_every_call
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/api/wrapper_coverage_test.py
                 ${PROJECT_SOURCE_DIR}/capi/include/lantern/lantern.h ${PROJECT_SOURCE_DIR}/capi/include/lantern/lantern.hpp)
# ... and so does the add-on's ctypes table (blender_addon/lantern/_lib.py).
add_test(NAME addon_binds_every_call
         COMMAND /usr/bin/python3 -c "import re,sys; h=open(sys.argv[1]).read(); l=open(sys.argv[2]).read(); d=re.findall(r'^LTN_API\\s+[^;(]*?\\b(ltn\\w+)\\s*\\(', h, re.M); m=[n for n in d if '\"%s\"' % n not in l]; print(len(d), 'functions,', 'unbound:', m); sys.exit(1 if m or len(d) < 40 else 0)"
                 ${PROJECT_SOURCE_DIR}/capi/include/lantern/lantern.h ${PROJECT_SOURCE_DIR}/blender_addon/lantern/_lib.py)
