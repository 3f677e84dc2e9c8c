# Fuzz harnesses (docs/testing.md): tests/fuzz/fuzz_<target>.cpp, each linked with its layer and
# those below it. Seed inputs: corpus/<target>/; inputs that once broke a promise: regressions/<target>/.
#
# OKR_FUZZ=ON (clang): libFuzzer executables bin/fuzz_<target>, run by scripts/fuzz; ctest
#   replays every corpus and regression input (fuzz_<target>_inputs) and fuzzes each target for
#   OKR_FUZZ_SMOKE_SECONDS (fuzz_<target>_smoke).
# Otherwise: replay executables fuzz_replay_<target> (the same harness, replay_main.cpp as driver),
#   so the normal and sanitizer suites run every corpus and regression input too.

set(_okr_fuzz_targets scene_json:scenes octomap:scenes pcd:scenes steer:dynamics)
set(OKR_FUZZ_SMOKE_SECONDS 20 CACHE STRING "Seconds of fuzzing per target in the ctest smoke run (OKR_FUZZ=ON)")

foreach(_entry ${_okr_fuzz_targets})
  string(REPLACE ":" ";" _pair ${_entry})
  list(GET _pair 0 _target)
  list(GET _pair 1 _layer)
  set(_inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_target})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${_target})
    list(APPEND _inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${_target})
  endif()
  if(OKR_FUZZ)
    set(_exe fuzz_${_target})
    add_executable(${_exe} fuzz_${_target}.cpp)
    target_link_options(${_exe} PRIVATE -fsanitize=fuzzer)
    # -runs=0: run every input of the directories once, no mutation (nothing is written).
    add_test(NAME ${_exe}_inputs COMMAND ${_exe} -runs=0 ${_inputs})
    add_test(NAME ${_exe}_smoke COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz ${_target} ${OKR_FUZZ_SMOKE_SECONDS})
    set_tests_properties(${_exe}_smoke PROPERTIES
      ENVIRONMENT "OKR_FUZZ_BIN=$<TARGET_FILE:${_exe}>;OKR_FUZZ_OUT=${CMAKE_CURRENT_BINARY_DIR}/smoke"
      LABELS fuzz TIMEOUT 300)
    set_tests_properties(${_exe}_inputs PROPERTIES LABELS fuzz)
    list(APPEND _okr_fuzz_exes ${_exe})
  else()
    set(_exe fuzz_replay_${_target})
    add_executable(${_exe} fuzz_${_target}.cpp replay_main.cpp)
    add_test(NAME ${_exe} COMMAND ${_exe} ${_inputs})
    set_tests_properties(${_exe} PROPERTIES LABELS fuzz_replay ${OKR_SANITIZER_TEST_PROPERTIES})
  endif()
  okr_link_layers(${_exe} ${_layer})
  okr_apply_warnings(${_exe})
  set_target_properties(${_exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endforeach()

if(OKR_FUZZ)
  # `cmake --build build-fuzz --target fuzz_targets` builds every fuzz executable.
  add_custom_target(fuzz_targets DEPENDS ${_okr_fuzz_exes})
  # Writes the OctoMap seeds with liboctomap: bin/fuzz_make_octomap_seeds tests/fuzz/corpus/octomap
  add_executable(fuzz_make_octomap_seeds make_octomap_seeds.cpp)
  target_link_libraries(fuzz_make_octomap_seeds PRIVATE octomap)
  okr_apply_warnings(fuzz_make_octomap_seeds)
  set_target_properties(fuzz_make_octomap_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
