// Wall-clock budgets of tests that run a planner for a fixed time (`solve(seconds)`, `plan --time`).
//
// A sanitizer build runs the planners several times slower (AddressSanitizer typically 2-4x,
// ThreadSanitizer 5-15x), so the same wall-clock budget buys far fewer iterations and a test that
// checks *what* a planner finds would fail for want of time, not for a wrong answer. The sanitizer
// builds therefore compile the tests with OKR_TEST_TIME_SCALE > 1 (cmake/sanitizers.cmake); the
// normal build keeps 1, so every normal test runs with exactly the budget it names.
//
// Tests that check that a planner *returns within* its budget scale the budget and the allowance
// together, so the promise they check is the same one in a scaled run.
#pragma once

#include <cstdio>
#include <string>

#ifndef OKR_TEST_TIME_SCALE
#define OKR_TEST_TIME_SCALE 1.0
#endif

namespace okr_test {

/// How much longer than `seconds` a test may run its planner in this build (1 in a normal build).
constexpr double kTimeScale = OKR_TEST_TIME_SCALE;

/// The wall-clock budget a test gives its planner: `seconds`, scaled in a sanitizer build.
constexpr double budgetS(double seconds) { return seconds * kTimeScale; }

/// The same budget as a command-line value (`plan --time`, `bench --kastar-time`, ...).
inline std::string budgetArg(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", budgetS(seconds));
  return text;
}

}  // namespace okr_test
