cmake_minimum_required(VERSION 3.22)
project(ompl_kino_ro VERSION 0.1.0 LANGUAGES CXX)

# Global kinodynamic planning for multirotors: triple-integrator steer, kRRT* with regional
# optimization, refiner, baselines; an OMPL 1.5 plugin. See README.md and docs/.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Reuse compiled objects across builds and checkouts when ccache is installed (optional).
find_program(OKR_CCACHE ccache)
if(OKR_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${OKR_CCACHE})
endif()

option(OKR_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(OKR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OKR_BUILD_BENCHMARKS "Build the Google Benchmark and OMPL Benchmark programs" ON)
include(cmake/sanitizers.cmake)  # OKR_SANITIZE=ON|thread, OKR_FUZZ=ON

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(ompl 1.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl 0.7 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.71 REQUIRED COMPONENTS serialization filesystem system)
find_package(Threads REQUIRED)
# NLopt (Base 3's L-BFGS). Debian ships two builds that both install an "NLoptConfig.cmake"
# (nlopt, nlopt_cxx), so find_package(NLopt) is ambiguous: pkg-config names the C++ build exactly.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)
include(cmake/ompl_kino_ro_ompl_target.cmake)
include(cmake/layers.cmake)

# Layers, lowest first (docs/architecture.md). Only collision/ sees FCL; only adapters/ and planners/ see OMPL.
okr_add_layer(NAME core         LIBS Eigen3::Eigen)
okr_add_layer(NAME dynamics     DEPENDS core)
okr_add_layer(NAME sim          DEPENDS core)
okr_add_layer(NAME collision    DEPENDS core LIBS fcl)
okr_add_layer(NAME scenes       DEPENDS core collision LIBS nlohmann_json::nlohmann_json)
okr_add_layer(NAME optimization DEPENDS core dynamics collision LIBS PkgConfig::NLOPT)
okr_add_layer(NAME evaluation   DEPENDS core dynamics collision LIBS nlohmann_json::nlohmann_json)
okr_add_layer(NAME adapters     DEPENDS core dynamics collision scenes optimization evaluation LIBS ompl::ompl Boost::serialization Threads::Threads)
okr_add_layer(NAME planners     DEPENDS core dynamics collision scenes optimization evaluation adapters)

# The installed library: every layer's objects in one shared library.
get_property(_all_layers GLOBAL PROPERTY OKR_ALL_LAYERS)
add_library(ompl_kino_ro SHARED)
add_library(ompl_kino_ro::ompl_kino_ro ALIAS ompl_kino_ro)
foreach(_l ${_all_layers})
  target_sources(ompl_kino_ro PRIVATE $<TARGET_OBJECTS:okr_${_l}>)
endforeach()
target_include_directories(ompl_kino_ro PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ompl_kino_ro PUBLIC ompl::ompl Eigen3::Eigen Boost::serialization Threads::Threads
                                   PRIVATE fcl nlohmann_json::nlohmann_json PkgConfig::NLOPT)
target_compile_features(ompl_kino_ro PUBLIC cxx_std_17)
set_target_properties(ompl_kino_ro PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

# The command-line tool: one file per subcommand, each registers itself (ompl_kino_ro/command.h).
file(GLOB _cli_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ompl_kino_ro/*.cpp)
add_executable(ompl_kino_ro_cli ${_cli_srcs})
set_target_properties(ompl_kino_ro_cli PROPERTIES OUTPUT_NAME ompl_kino_ro
                                                  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(ompl_kino_ro_cli PRIVATE ompl_kino_ro nlohmann_json::nlohmann_json)
target_compile_definitions(ompl_kino_ro_cli PRIVATE OKR_VERSION="${PROJECT_VERSION}")
okr_apply_warnings(ompl_kino_ro_cli)
# The viewer page's own script and style (ompl_kino_ro/viewer/), compiled into the tool.
set(_viewer_assets capture_errors.js voxel_map.js viewer.js viewer.css)
set(_viewer_asset_names kCaptureErrorsJs kVoxelMapJs kViewerJs kViewerCss)
list(TRANSFORM _viewer_assets PREPEND ${PROJECT_SOURCE_DIR}/ompl_kino_ro/viewer/)
set(_viewer_assets_cpp ${PROJECT_BINARY_DIR}/generated/viewer_assets.cpp)
string(REPLACE ";" "|" _files_arg "${_viewer_assets}")
string(REPLACE ";" "|" _names_arg "${_viewer_asset_names}")
add_custom_command(OUTPUT ${_viewer_assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${_viewer_assets_cpp} -DNAMESPACE=ompl_kino_ro::cli::assets
          -DFILES=${_files_arg} -DNAMES=${_names_arg} -P ${PROJECT_SOURCE_DIR}/cmake/embed_text_files.cmake
  DEPENDS ${_viewer_assets} ${PROJECT_SOURCE_DIR}/cmake/embed_text_files.cmake
  COMMENT "Embedding the viewer page's script and style" VERBATIM)
target_sources(ompl_kino_ro_cli PRIVATE ${_viewer_assets_cpp})

# Demos, numbered in reading order; each is built and run by the tests.
file(GLOB _demo_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/demos/*.cpp)
foreach(_src ${_demo_srcs})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(demo_${_name} ${_src})
  set_target_properties(demo_${_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_link_libraries(demo_${_name} PRIVATE ompl_kino_ro)
  okr_apply_warnings(demo_${_name})
  list(APPEND OKR_DEMOS demo_${_name})
endforeach()

install(TARGETS ompl_kino_ro EXPORT ompl_kino_roTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS ompl_kino_ro_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT ompl_kino_roTargets NAMESPACE ompl_kino_ro:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_kino_ro)
configure_package_config_file(cmake/ompl_kino_roConfig.cmake.in
  ${PROJECT_BINARY_DIR}/ompl_kino_roConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_kino_ro)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ompl_kino_roConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ompl_kino_roConfig.cmake ${PROJECT_BINARY_DIR}/ompl_kino_roConfigVersion.cmake
              cmake/ompl_kino_ro_ompl_target.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_kino_ro)

if(OKR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OKR_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
