# Fuzzing (issue 6). Two targets: the glTF loader and the C API driven by the
# input. In every build their corpus (seeds plus each crash ever found,
# corpus/*/) is replayed as ordinary tests; with LANTERN_FUZZ (clang) they are
# also libFuzzer executables that ./test.sh runs for about a minute each.
set(FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

add_executable(fuzz_gltf_replay fuzz_gltf.cpp fuzz_replay.cpp)
target_link_libraries(fuzz_gltf_replay PRIVATE lantern_core)
add_executable(fuzz_capi_replay fuzz_capi.cpp fuzz_replay.cpp)
target_link_libraries(fuzz_capi_replay PRIVATE lantern)
add_test(NAME fuzz_gltf_corpus COMMAND fuzz_gltf_replay ${FUZZ_CORPUS}/gltf)
add_test(NAME fuzz_capi_corpus COMMAND fuzz_capi_replay ${FUZZ_CORPUS}/capi)

if(LANTERN_FUZZ)
  set(FUZZ_SECONDS 60 CACHE STRING "seconds each fuzz target runs in ./test.sh")
  file(STRINGS max_len.txt max_len_lines REGEX "^[a-z]+ [0-9]+$")
  foreach(target gltf capi)
    set(max_len "")
    foreach(line ${max_len_lines})
      if(line MATCHES "^${target} ([0-9]+)$")
        set(max_len ${CMAKE_MATCH_1})
      endif()
    endforeach()
    if(NOT max_len)
      message(FATAL_ERROR "tests/fuzz/max_len.txt has no line for ${target}")
    endif()
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    if(target STREQUAL "gltf")
      target_link_libraries(fuzz_${target} PRIVATE lantern_core)
    else()
      target_link_libraries(fuzz_${target} PRIVATE lantern)
    endif()
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    # New inputs go to a scratch folder; the seed corpus in the source tree is
    # only read. A crash leaves crash-* in the build folder and fails the test.
    add_test(NAME fuzz_${target}_run
             COMMAND sh -c "mkdir -p \"$2\" && cd \"$3\" && \"$1\" -max_total_time=${FUZZ_SECONDS} -timeout=20 -rss_limit_mb=4096 -max_len=${max_len} -print_final_stats=1 \"$2\" \"$4\""
                     sh $<TARGET_FILE:fuzz_${target}> ${CMAKE_CURRENT_BINARY_DIR}/work_${target} ${CMAKE_CURRENT_BINARY_DIR}
                     ${FUZZ_CORPUS}/${target})
    set_tests_properties(fuzz_${target}_run PROPERTIES LABELS fuzz TIMEOUT 600)
  endforeach()
endif()
