find_package(benchmark REQUIRED)
find_package(octomap REQUIRED)

# Micro benchmarks (Google Benchmark): benchmarks/micro/<layer>_<what>.cpp links <layer> and below,
# plus the scenes layer that generates their inputs.
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/micro/*.cpp)
foreach(_src ${_srcs})
  get_filename_component(_name ${_src} NAME_WE)
  string(REGEX MATCH "^[a-z]+" _layer ${_name})
  add_executable(bench_${_name} ${_src})
  set_target_properties(bench_${_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  okr_link_layers(bench_${_name} ${_layer})
  okr_link_layers(bench_${_name} scenes)
  target_link_libraries(bench_${_name} PRIVATE benchmark::benchmark)
  if(_name STREQUAL "scenes_build")
    target_link_libraries(bench_${_name} PRIVATE octomap)  # writes the OctoMap files it loads
  endif()
  okr_apply_warnings(bench_${_name})
endforeach()

# Evaluation programs (success rates, iterations, paper-style comparisons; not unit tests):
# benchmarks/eval/<layer>_<what>.cpp links <layer> and below, plus the scenes layer (their inputs).
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/eval/*.cpp)
foreach(_src ${_srcs})
  get_filename_component(_name ${_src} NAME_WE)
  string(REGEX MATCH "^[a-z]+" _layer ${_name})
  add_executable(eval_${_name} ${_src})
  set_target_properties(eval_${_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  okr_link_layers(eval_${_name} ${_layer})
  okr_link_layers(eval_${_name} scenes)
  target_link_libraries(eval_${_name} PRIVATE nlohmann_json::nlohmann_json)
  if(_name STREQUAL "scenes_scan_like_map")
    target_link_libraries(eval_${_name} PRIVATE octomap)  # writes the OctoMap file it generates
  endif()
  okr_apply_warnings(eval_${_name})
endforeach()

# The flight study plans (planners/) and flies (sim/): it needs both layers.
okr_link_layers(eval_sim_flight_study planners)
if(OKR_BUILD_TESTS)
  # A short version (one trial per scene, 0.3 s first plans, seed 7: a corridor that once had no exact
  # plan) that checks an exact plan in every scene, the tracking targets and no contact.
  add_test(NAME eval_sim_flight_study_short COMMAND eval_sim_flight_study --trials 1 --first-seed 7 --time 0.3 --check)
  set_tests_properties(eval_sim_flight_study_short PROPERTIES LABELS eval TIMEOUT 300)
endif()
