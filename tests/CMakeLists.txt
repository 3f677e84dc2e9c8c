# Fuzz harnesses: libFuzzer targets (OKR_FUZZ=ON, which builds nothing else here) or replay tests.
add_subdirectory(fuzz)
if(OKR_FUZZ)
  return()
endif()

find_package(GTest REQUIRED)
# The scene tests write OctoMap files with liboctomap to check our own decoder against it.
find_package(octomap REQUIRED)
include(GoogleTest)

# One test executable per layer: tests/<layer>/*.cpp, linked with that layer and those below it; the
# layers above collision also link scenes (their tests plan in generated scenes).
foreach(_layer core dynamics sim collision scenes optimization evaluation adapters planners)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${_layer}/*.cpp)
  if(_srcs)
    add_executable(test_${_layer} ${_srcs})
    okr_link_layers(test_${_layer} ${_layer})
    target_link_libraries(test_${_layer} PRIVATE GTest::gtest GTest::gtest_main)
    target_compile_definitions(test_${_layer} PRIVATE
      OKR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" OKR_BINARY_DIR="${PROJECT_BINARY_DIR}"
      OKR_TEST_TIME_SCALE=${OKR_TEST_TIME_SCALE})
    okr_apply_warnings(test_${_layer})
    if(_layer MATCHES "^(optimization|evaluation)$")
      okr_link_layers(test_${_layer} scenes)
    endif()
    if(_layer STREQUAL "scenes")
      target_link_libraries(test_scenes PRIVATE octomap)
    endif()
    set(_props ${OKR_SANITIZER_TEST_PROPERTIES})
    if(_layer STREQUAL "planners")  # runs OMPL's control::SST next to kRRT*
      set(_props ${OKR_SANITIZER_OMPL_TEST_PROPERTIES})
    endif()
    gtest_discover_tests(test_${_layer} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS ${_layer} ${_props})
  endif()
endforeach()

# The independent test oracle (tests/oracle/): headers that share no code with the library, and
# their own tests against hand-computed cases.
add_executable(test_oracle ${CMAKE_CURRENT_SOURCE_DIR}/oracle/oracle_test.cpp)
target_link_libraries(test_oracle PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(test_oracle PRIVATE OKR_BINARY_DIR="${PROJECT_BINARY_DIR}")
okr_apply_warnings(test_oracle)
gtest_discover_tests(test_oracle DISCOVERY_TIMEOUT 120 PROPERTIES LABELS oracle)

# Integration tests: the full library, the command-line tool and the demos.
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/integration/*.cpp)
if(_srcs)
  add_executable(test_integration ${_srcs})
  find_package(ZLIB REQUIRED)  # the browser test reads its PNG screenshots
  target_link_libraries(test_integration PRIVATE ompl_kino_ro nlohmann_json::nlohmann_json ZLIB::ZLIB GTest::gtest
                                                 GTest::gtest_main)
  target_compile_definitions(test_integration PRIVATE
    OKR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" OKR_BINARY_DIR="${PROJECT_BINARY_DIR}"
    OKR_CLI="$<TARGET_FILE:ompl_kino_ro_cli>" OKR_VERSION="${PROJECT_VERSION}"
    OKR_TEST_TIME_SCALE=${OKR_TEST_TIME_SCALE})
  add_dependencies(test_integration ompl_kino_ro_cli ${OKR_DEMOS})
  okr_apply_warnings(test_integration)
  # GCC 12 reports libstdc++'s own <regex> code (a std::function in _NFA::_M_insert_subexpr_end) as
  # maybe uninitialized when it is built instrumented at -O1: a false positive, an error under
  # OKR_WERROR. Only this file includes <regex>; the normal build keeps the warning.
  if(OKR_SANITIZER_FLAGS AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/integration/cli_outputs_test.cpp
                                PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
  endif()
  gtest_discover_tests(test_integration DISCOVERY_TIMEOUT 120 PROPERTIES LABELS integration
                       ${OKR_SANITIZER_OMPL_TEST_PROPERTIES})  # `bench` runs control::SST
endif()

# Every demo runs and exits 0 (each exits non-zero when its plan fails).
foreach(_demo ${OKR_DEMOS})
  add_test(NAME ${_demo} COMMAND ${_demo} WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(${_demo} PROPERTIES LABELS demo TIMEOUT 300 ${OKR_SANITIZER_TEST_PROPERTIES})
endforeach()
# Demo 05 benchmarks OMPL's control::SST beside our planners: its leak reports need the slow
# unwinder to reach the OMPL function the suppression names (cmake/sanitizers.cmake).
if(TARGET demo_05_benchmark_vs_ompl AND OKR_SANITIZER_OMPL_TEST_PROPERTIES)
  set_tests_properties(demo_05_benchmark_vs_ompl PROPERTIES ${OKR_SANITIZER_OMPL_TEST_PROPERTIES})
endif()
# Demo 06's result folder opens in the viewer.
if(TARGET demo_06_plan_and_fly)
  set_tests_properties(demo_06_plan_and_fly PROPERTIES FIXTURES_SETUP demo_06_out)
  add_test(NAME demo_06_view COMMAND ompl_kino_ro_cli view demo_06_out WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(demo_06_view PROPERTIES LABELS demo FIXTURES_REQUIRED demo_06_out
                                             ${OKR_SANITIZER_TEST_PROPERTIES})
endif()

# The installed package works for a separate project: install into a temporary prefix, then
# configure, build and run tests/package/consumer against it (with this build's sanitizer flags:
# a sanitized library needs its runtime in the executable).
string(REPLACE ";" " " _okr_consumer_flags "${OKR_SANITIZER_FLAGS}")
add_test(NAME package_consumer
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
          "-DSANITIZER_FLAGS=${_okr_consumer_flags}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer.cmake)
set_tests_properties(package_consumer PROPERTIES LABELS package TIMEOUT 600 ${OKR_SANITIZER_TEST_PROPERTIES})

# The code stays formatted with the repository's .clang-format.
find_program(OKR_CLANG_FORMAT clang-format)
if(OKR_CLANG_FORMAT)
  add_test(NAME clang_format COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${OKR_CLANG_FORMAT} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                                     -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
  set_tests_properties(clang_format PROPERTIES LABELS format)
endif()

# docs/planner.md's parameter table is the planner's parameter table (generated, never edited by hand).
add_test(NAME planner_params_doc
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:ompl_kino_ro_cli> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_params_doc.cmake)
set_tests_properties(planner_params_doc PROPERTIES LABELS docs)

# The README's five-minute tour, run from the README's own text (needs octomap-tools' graph2tree).
find_program(OKR_GRAPH2TREE graph2tree)
if(OKR_GRAPH2TREE)
  add_test(NAME readme_tour COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tour/run_readme_tour.sh ${PROJECT_SOURCE_DIR}/README.md
                                    $<TARGET_FILE_DIR:ompl_kino_ro_cli> ${PROJECT_BINARY_DIR}/readme_tour)
  set_tests_properties(readme_tour PROPERTIES LABELS integration TIMEOUT 600
                                   ${OKR_SANITIZER_OMPL_TEST_PROPERTIES})  # the tour runs `bench`
else()
  message(STATUS "graph2tree (octomap-tools) not found: the readme_tour test is not built")
endif()
