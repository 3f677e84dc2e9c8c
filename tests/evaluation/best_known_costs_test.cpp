// The best-known-cost table: the best is the smallest result, results of several sources are
// kept, a file round-trips, and bad files and results get clear errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "ompl_kino_ro/evaluation/best_known_costs.h"

namespace {

namespace fs = std::filesystem;
using ompl_kino_ro::evaluation::BestKnownCosts;
using ompl_kino_ro::evaluation::BestKnownResult;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(OKR_BINARY_DIR) / "evaluation_tmp";
  fs::create_directories(d);
  return d / name;
}

TEST(BestKnownCosts, KeepsEveryResultAndTheSmallestIsTheBest) {
  BestKnownCosts t(50.0);
  EXPECT_FALSE(t.best("forest", "", 1).has_value());
  EXPECT_TRUE(t.add("forest", "", 1, {16.0, "KinoRRTstar 10 s", 10.0}, 50.0));
  EXPECT_FALSE(t.add("forest", "", 1, {17.5, "KinoRRTstar 1 s", 1.0}, 50.0));  // worse: kept, not the best
  EXPECT_TRUE(t.add("forest", "", 1, {14.2, "kinodynamic A*", 3.0}, 50.0));
  EXPECT_TRUE(t.add("forest", "", 2, {20.0, "KinoRRTstar 10 s", 10.0}, 50.0));
  EXPECT_TRUE(t.add("corridor", "gap_width=0.66", 1, {30.0, "KinoRRTstar 10 s", 10.0}, 50.0));
  EXPECT_DOUBLE_EQ(*t.best("forest", "", 1), 14.2);
  EXPECT_DOUBLE_EQ(*t.best("forest", "", 2), 20.0);
  EXPECT_DOUBLE_EQ(*t.best("corridor", "gap_width=0.66", 1), 30.0);
  EXPECT_FALSE(t.best("corridor", "", 1).has_value());  // another variant is another problem
  ASSERT_EQ(t.problems().size(), 3u);
  EXPECT_EQ(t.problems()[0].results.size(), 3u);
}

TEST(BestKnownCosts, FileRoundTrips) {
  BestKnownCosts t(50.0);
  t.add("walls", "", 3, {15.5, "a", 10.0}, 50.0);
  t.add("walls", "", 3, {15.25, "b", 30.0}, 50.0);
  t.add("cave", "", 1, {25.0, "c", 10.0}, 50.0);
  const fs::path f = scratch("roundtrip.json");
  t.save(f.string());
  const BestKnownCosts u = BestKnownCosts::load(f.string());
  EXPECT_DOUBLE_EQ(u.rho(), 50.0);
  ASSERT_EQ(u.problems().size(), 2u);
  EXPECT_EQ(u.problems()[0].scene, "cave");  // sorted
  EXPECT_DOUBLE_EQ(*u.best("walls", "", 3), 15.25);
  EXPECT_EQ(u.problems()[1].results.size(), 2u);
  EXPECT_EQ(u.problems()[1].results[1].source, "b");
  EXPECT_DOUBLE_EQ(u.problems()[1].results[1].time_s, 30.0);
}

TEST(BestKnownCosts, BadResultsAndFilesAreRejectedWithAClearError) {
  BestKnownCosts t(50.0);
  EXPECT_THROW(t.add("forest", "", 1, {-1.0, "x", 1.0}, 50.0), std::invalid_argument);
  EXPECT_THROW(t.add("forest", "", 1, {std::nan(""), "x", 1.0}, 50.0), std::invalid_argument);
  EXPECT_THROW(t.add("forest", "", 1, {15.0, "x", 1.0}, 40.0), std::invalid_argument);  // another ρ
  EXPECT_THROW(BestKnownCosts(0.0), std::invalid_argument);
  EXPECT_FALSE(BestKnownCosts::loadOrEmpty(scratch("none.json").string(), 50.0).best("forest", "", 1));

  const auto expectLoadError = [](const std::string& name, const std::string& text, const std::string& needle) {
    const fs::path f = scratch(name);
    std::ofstream(f) << text;
    try {
      BestKnownCosts::load(f.string());
      ADD_FAILURE() << name << " loaded";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectLoadError("not_json.json", "{", "not JSON");
  expectLoadError("format.json", R"({"format":"x","version":1,"rho":50,"problems":[]})", "format");
  expectLoadError("cost.json",
                  R"({"format":"ompl_kino_ro best-known costs","version":1,"rho":50,
                      "problems":[{"scene":"forest","seed":1,"results":[{"cost_over_rho":0}]}]})",
                  "cost_over_rho");
  expectLoadError("twice.json",
                  R"({"format":"ompl_kino_ro best-known costs","version":1,"rho":50,
                      "problems":[{"scene":"forest","seed":1,"results":[]},{"scene":"forest","seed":1,"results":[]}]})",
                  "twice");
  expectLoadError("missing.json", R"({"format":"ompl_kino_ro best-known costs","version":1,"problems":[]})",
                  "malformed");
  EXPECT_THROW(BestKnownCosts::load(scratch("does_not_exist.json").string()), std::runtime_error);
}

TEST(BestKnownCosts, VariantTextIsCanonical) {
  using ompl_kino_ro::evaluation::variantText;
  EXPECT_EQ(variantText({}), "");
  EXPECT_EQ(variantText({{"gap_width", 0.66}, {"count", 3}}), "count=3,gap_width=0.66");
}

}  // namespace
