// KinoRRTstar's parameter table drives its OMPL parameters and its range checks.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "../adapters/adapters_test_util.h"
#include "ompl_kino_ro/adapters/kino_setup.h"
#include "ompl_kino_ro/planners/kino_rrt_star.h"

using namespace ompl_kino_ro;

namespace {

std::shared_ptr<planners::KinoRRTstar> makePlanner(std::shared_ptr<adapters::KinoSetup>& ss) {
  ss = adapters::makeSetup(okr_test::emptyWorld(), dynamics::KinoState::atRest({2, 0, 1}),
                           dynamics::KinoState::atRest({12, 1, 2}));
  return std::make_shared<planners::KinoRRTstar>(ss->getSpaceInformation());
}

}  // namespace

TEST(ParameterTable, DeclaredOmplParametersAreExactlyTheTableRowsWithTheirRanges) {
  std::shared_ptr<adapters::KinoSetup> ss;
  const auto p = makePlanner(ss);
  const auto& table = planners::kinoRRTstarParameters();
  std::vector<std::string> declared;
  p->params().getParamNames(declared);
  std::set<std::string> rows;
  for (const auto& row : table.parameters()) {
    rows.insert(row.name);
    ASSERT_TRUE(p->params().hasParam(row.name)) << row.name;
    EXPECT_EQ(p->params()[row.name].getRangeSuggestion(), row.range) << row.name;
    // The declared getter reads the planner's options, as the table does.
    EXPECT_EQ(p->params()[row.name].getValue().empty(), false) << row.name;
  }
  EXPECT_EQ(std::set<std::string>(declared.begin(), declared.end()), rows);
  EXPECT_EQ(rows.size(), table.parameters().size()) << "duplicate parameter names";
}

TEST(ParameterTable, EveryDefaultLiesInsideItsRange) { EXPECT_NO_THROW(planners::KinoRRTstarOptions{}.validate()); }

TEST(ParameterTable, OutOfRangeValuesAreRejectedWithTheRangeInTheMessage) {
  std::shared_ptr<adapters::KinoSetup> ss;
  const auto p = makePlanner(ss);
  try {
    p->setRoPieces(5);
    FAIL() << "ro_pieces = 5 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ro_pieces"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("2 to 4"), std::string::npos) << e.what();
  }
  EXPECT_EQ(p->getRoPieces(), 2);  // unchanged
  // OMPL's ParamSet turns the exception into `false` (and a warning naming the range).
  EXPECT_FALSE(p->params().setParam("near_cost_bound", "7"));
  EXPECT_DOUBLE_EQ(p->getNearCostBound(), 3.0);
  EXPECT_THROW(p->setParameter("uniform_fraction", "-0.1"), std::invalid_argument);
  EXPECT_THROW(p->setParameter("max_tree_size", "12x"), std::invalid_argument);
  planners::KinoRRTstarOptions o;
  o.sampler.frontier_stall_samples = -1;
  EXPECT_THROW(p->setOptions(o), std::invalid_argument);
  // Inside the range, by either route.
  p->setParameter("ro_pieces", "4");
  EXPECT_EQ(p->getRoPieces(), 4);
  EXPECT_TRUE(p->params().setParam("sample_frontier_stall", "0"));
  EXPECT_EQ(p->options().sampler.frontier_stall_samples, 0);
}

TEST(ParameterTable, UnknownNamesListTheValidOnes) {
  const auto& table = planners::kinoRRTstarParameters();
  try {
    table.at("ro_piece");
    FAIL() << "unknown name accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ro_pieces [2:1:4]"), std::string::npos) << e.what();
  }
  EXPECT_EQ(table.find("ro_piece"), nullptr);
  ASSERT_NE(table.find("sample_frontier_stall"), nullptr);
}

// A word-valued parameter accepts exactly the words of its range, whole words only, and keeps its
// value when a bad word is given.
TEST(ParameterTable, WordParametersAcceptOnlyTheirWords) {
  using planners::detail::inList;
  EXPECT_TRUE(inList("work,wall", "work"));
  EXPECT_TRUE(inList("work,wall", "wall"));
  EXPECT_FALSE(inList("work,wall", "wor"));
  EXPECT_FALSE(inList("work,wall", "work,wall"));
  EXPECT_FALSE(inList("work,wall", ""));
  EXPECT_TRUE(inList("", "anything"));
  std::shared_ptr<adapters::KinoSetup> ss;
  const auto p = makePlanner(ss);
  EXPECT_EQ(p->params()["ro_budget_clock"].getValue(), "work");
  p->setParameter("ro_budget_clock", "wall");
  EXPECT_EQ(p->options().regional.budget_clock, "wall");
  EXPECT_THROW(p->setParameter("ro_budget_clock", "cpu"), std::invalid_argument);
  EXPECT_FALSE(p->params().setParam("ro_method", "better"));
  EXPECT_EQ(p->options().regional.budget_clock, "wall");
  EXPECT_EQ(p->options().regional.method, "paper");
}
