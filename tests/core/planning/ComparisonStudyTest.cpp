#include "planning/ComparisonStudy.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "TestCell.hpp"
#include "planning/ComparisonReport.hpp"

namespace weldcell::planning {
namespace {

TEST(ComparisonStudy, SummarizesMedianAndQuartiles) {
  const auto s = summarizeMetric({5, 1, 3, 2, 4});
  EXPECT_EQ(s.n, 5);
  EXPECT_DOUBLE_EQ(s.median, 3);
  EXPECT_DOUBLE_EQ(s.p25, 2);
  EXPECT_DOUBLE_EQ(s.p75, 4);
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.max, 5);
  EXPECT_EQ(summarizeMetric({}).n, 0);
}

TEST(ComparisonStudy, RunsEveryTrialAndWritesReports) {
  const auto world = test::makeCell();
  ComparisonSpec spec;
  spec.planners = {PlannerType::BiTRRT, PlannerType::RRTConnect, PlannerType::RRTstar};
  spec.transitions = {{"home->g1", test::home(), {test::goal1()}}, {"g1->home", test::goal1(), {test::home()}}};
  spec.trials = 3;
  spec.base.timeLimit = 20;
  spec.base.maxIterations = 100000;
  spec.base.stopAtFirstSolution = true;
  spec.base.settings.range = 1.5;
  const auto r = runComparison(world, test::torchTcp(), spec);
  ASSERT_EQ(r.trials.size(), 3u * 2u * 3u);
  ASSERT_EQ(r.summary.size(), 3u);
  for (const auto& s : r.summary) {
    EXPECT_EQ(s.trials, 6);
    EXPECT_EQ(s.successes, 6) << toString(s.planner);
    EXPECT_GT(s.icPos.median, 0.0);
    EXPECT_LE(s.icPos.p25, s.icPos.median);
    EXPECT_LE(s.icPos.median, s.icPos.p75);
  }
  EXPECT_EQ(r.trials[1].seed, spec.base.seed + 1);
  const auto csv = trialsCsv(r);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 18);
  EXPECT_EQ(csv.rfind("planner,transition,trial,seed,status,success,planning_time_s", 0), 0u);
  EXPECT_NE(summaryCsv(r).find("RRTstar,6,6,1"), std::string::npos) << summaryCsv(r);
  EXPECT_NE(summaryTable(r).find("BiTRRT"), std::string::npos);
  const auto svg = metricsSvg(r);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("ic_orient"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  const auto curves = costCurvesSvg(r);
  EXPECT_EQ(std::count(curves.begin(), curves.end(), 'p') > 0, true);
  EXPECT_NE(curves.find("<polyline"), std::string::npos);
}

}  // namespace
}  // namespace weldcell::planning
