# libFuzzer harnesses (tests/fuzz/README.md). Two ways they are built:
# - TRAS_BUILD_FUZZERS=ON with clang (a separate build dir): fuzz_<target> executables with
#   -fsanitize=fuzzer (the project's libraries are instrumented from the top-level
#   CMakeLists.txt), and a ctest fuzz_<target>_short per harness: 10 s from the seed corpus.
# - The normal suite (any compiler): fuzz_replay_<target> runs each harness over its seed corpus,
#   every truncation of each seed and the regressions (crashes found, kept as files).
set(TRAS_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(S ${PROJECT_SOURCE_DIR}/scenarios)
# Seed corpus of each loader: the shipped files of its kind.
set(TRAS_SEEDS_gain_file ${TRAS_FUZZ_DIR}/seeds/gain_file)
set(TRAS_SEEDS_model ${S}/models)
set(TRAS_SEEDS_design ${S}/designs)
file(GLOB TRAS_SEEDS_scenario ${S}/*.yaml)
set(TRAS_SEEDS_campaign ${S}/campaigns)
set(TRAS_SEEDS_controller ${S}/controllers)
file(GLOB TRAS_SEEDS_identify ${S}/identify/*.yaml)
file(GLOB TRAS_SEEDS_excite ${S}/excite/*.yaml)
file(GLOB TRAS_SEEDS_csv ${S}/data/*.csv ${S}/identify/*.csv ${PROJECT_SOURCE_DIR}/tests/identify/fixtures/*.csv)
set(TRAS_FUZZ_LOADERS gain_file model design scenario campaign controller identify csv excite)

function(tras_fuzz_harness exe target)
  target_compile_definitions(${exe} PRIVATE TRAS_FUZZ_TARGET_${target}=1
                                            TRAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  if(target STREQUAL "gain_file")
    # The runtime sources directly, as C++17 (the rig's loader is C++17; clang 14 with
    # libstdc++ 12 rejects runtime/json.hpp's recursive Value in C++20: constexpr vector).
    target_sources(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/src/runtime/gain_file.cpp
                                  ${PROJECT_SOURCE_DIR}/src/runtime/json.cpp
                                  ${PROJECT_SOURCE_DIR}/src/runtime/sha256.cpp)
    set_target_properties(${exe} PROPERTIES CXX_STANDARD 17)
    target_link_libraries(${exe} PRIVATE tras_runtime_c)  # the stability check the loader uses
  elseif(target STREQUAL "identify")
    target_link_libraries(${exe} PRIVATE tras_identify)
  elseif(target STREQUAL "excite")
    target_link_libraries(${exe} PRIVATE tras_excite)
  else()
    target_link_libraries(${exe} PRIVATE tras_config)
  endif()
endfunction()

if(TRAS_BUILD_FUZZERS AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(TRAS_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1)
  add_executable(fuzz_mat_v5 fuzz_mat_v5.cpp ${PROJECT_SOURCE_DIR}/src/config/mat_v5.cpp)
  target_include_directories(fuzz_mat_v5 PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(fuzz_mat_v5 PRIVATE ${TRAS_FUZZ_FLAGS})
  target_link_options(fuzz_mat_v5 PRIVATE ${TRAS_FUZZ_FLAGS})
  target_link_libraries(fuzz_mat_v5 PRIVATE ZLIB::ZLIB)
  enable_testing()
  foreach(t ${TRAS_FUZZ_LOADERS})
    add_executable(fuzz_${t} fuzz_loaders.cpp)
    tras_fuzz_harness(fuzz_${t} ${t})
    target_compile_options(fuzz_${t} PRIVATE ${TRAS_FUZZ_FLAGS})
    target_link_options(fuzz_${t} PRIVATE ${TRAS_FUZZ_FLAGS})
    # libFuzzer wants corpus folders: the seeds are copied into one per harness.
    set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${t})
    file(MAKE_DIRECTORY ${corpus})
    foreach(seed ${TRAS_SEEDS_${t}})
      if(IS_DIRECTORY ${seed})
        file(GLOB seedfiles ${seed}/*)
        file(COPY ${seedfiles} DESTINATION ${corpus})
      else()
        file(COPY ${seed} DESTINATION ${corpus})
      endif()
    endforeach()
    if(EXISTS ${TRAS_FUZZ_DIR}/regressions/${t})
      file(COPY ${TRAS_FUZZ_DIR}/regressions/${t}/ DESTINATION ${corpus})
    endif()
    add_test(NAME fuzz_${t}_short
             COMMAND fuzz_${t} ${corpus} -max_total_time=10 -rss_limit_mb=2048 -timeout=10
                     -print_final_stats=1)
  endforeach()
elseif(TRAS_BUILD_TESTS)
  foreach(t ${TRAS_FUZZ_LOADERS})
    add_executable(fuzz_replay_${t} fuzz_loaders.cpp replay_main.cpp)
    tras_fuzz_harness(fuzz_replay_${t} ${t})
    target_link_libraries(fuzz_replay_${t} PRIVATE tras_warnings)
    add_test(NAME fuzz_replay_${t}
             COMMAND fuzz_replay_${t} ${TRAS_SEEDS_${t}} ${TRAS_FUZZ_DIR}/regressions/${t})
  endforeach()
endif()
