# Sanitizer and fuzzing builds (docs/testing.md).
#
#   -DOKR_SANITIZE=OFF                 normal build (default)
#   -DOKR_SANITIZE=ON | address        AddressSanitizer + LeakSanitizer + UndefinedBehaviorSanitizer
#   -DOKR_SANITIZE=thread              ThreadSanitizer
#   -DOKR_FUZZ=ON                      libFuzzer targets (tests/fuzz), ASan + UBSan; clang only
#
# Every target of the build is instrumented. OKR_SANITIZER_FLAGS holds the flags, so that
# separate projects built by the tests (the package consumer) can use the same ones. Reports of
# code we cannot instrument (Debian's OMPL) are suppressed only with evidence:
# tests/sanitizers/*.supp.

set(OKR_SANITIZE OFF CACHE STRING "Sanitizers: OFF, ON/address (ASan + UBSan) or thread (TSan)")
set_property(CACHE OKR_SANITIZE PROPERTY STRINGS OFF ON address thread)
option(OKR_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; implies ASan + UBSan)" OFF)

# UBSan: every check of the group, float-to-integer overflow too (GCC leaves it out of
# -fsanitize=undefined), and no recovery, so that a report fails the test that caused it.
set(_okr_ubsan -fsanitize=undefined -fsanitize=float-cast-overflow -fno-sanitize-recover=undefined)

string(TOLOWER "${OKR_SANITIZE}" _okr_sanitize)
set(OKR_SANITIZER_FLAGS "")
# How much longer the tests' wall-clock planner budgets are in this build (tests/support/test_budget.h):
# the instrumented planners run slower (typically ASan + UBSan 2-4x, TSan 5-15x).
set(OKR_TEST_TIME_SCALE 1)
if(OKR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "OKR_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(NOT _okr_sanitize MATCHES "^(off|false|no|0|)$")
    message(FATAL_ERROR "OKR_FUZZ already builds with ASan + UBSan; leave OKR_SANITIZE off")
  endif()
  set(OKR_SANITIZER_FLAGS -fsanitize=address ${_okr_ubsan})
  add_compile_options(-fsanitize=fuzzer-no-link)
elseif(_okr_sanitize MATCHES "^(on|true|yes|1|address)$")
  set(OKR_SANITIZER_FLAGS -fsanitize=address ${_okr_ubsan})
  set(OKR_TEST_TIME_SCALE 4)
elseif(_okr_sanitize STREQUAL "thread")
  set(OKR_SANITIZER_FLAGS -fsanitize=thread)
  set(OKR_TEST_TIME_SCALE 10)
elseif(NOT _okr_sanitize MATCHES "^(off|false|no|0|)$")
  message(FATAL_ERROR "OKR_SANITIZE='${OKR_SANITIZE}': expected OFF, ON, address or thread")
endif()

if(OKR_SANITIZER_FLAGS)
  add_compile_options(${OKR_SANITIZER_FLAGS} -fno-omit-frame-pointer)
  add_link_options(${OKR_SANITIZER_FLAGS})
endif()

# Test properties for the tests of a sanitizer build: the suppression file of the reports that
# belong to OMPL (one variable only: gtest_discover_tests splits list-valued properties).
# Processes the tests start (the CLI) inherit it. Empty in other builds.
#   OKR_SANITIZER_TEST_PROPERTIES         every test
#   OKR_SANITIZER_OMPL_TEST_PROPERTIES    tests that run OMPL's control planners (SST): LeakSanitizer
#     records allocation stacks by the slow unwinder there, because Debian's OMPL has no frame
#     pointers and the fast unwinder stops in it, before the OMPL function the suppression names.
set(OKR_SANITIZER_TEST_PROPERTIES "")
set(OKR_SANITIZER_OMPL_TEST_PROPERTIES "")
set(_okr_supp ${PROJECT_SOURCE_DIR}/tests/sanitizers)
if(OKR_SANITIZER_FLAGS AND NOT _okr_sanitize STREQUAL "thread")
  set(_okr_lsan "LSAN_OPTIONS=suppressions=${_okr_supp}/lsan.supp")
  set(OKR_SANITIZER_TEST_PROPERTIES ENVIRONMENT "${_okr_lsan}")
  set(OKR_SANITIZER_OMPL_TEST_PROPERTIES ENVIRONMENT "${_okr_lsan}:fast_unwind_on_malloc=0")
elseif(_okr_sanitize STREQUAL "thread")
  set(OKR_SANITIZER_TEST_PROPERTIES ENVIRONMENT "TSAN_OPTIONS=suppressions=${_okr_supp}/tsan.supp")
  set(OKR_SANITIZER_OMPL_TEST_PROPERTIES ${OKR_SANITIZER_TEST_PROPERTIES})
endif()
