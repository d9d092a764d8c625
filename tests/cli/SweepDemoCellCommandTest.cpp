// The registration quality bar on the bundled demo cell (K joint on saddles, two Kinect-like
// sensors): the real workpiece offset by the paper's 200 mm in x (both ways) and by the sweep's
// extremes (600 mm along each axis both ways, but up only; 18 and 180 deg of yaw; 1 m in +x)
// is found from no initial guess to 2 mm and 0.5 deg. Through `weldcell-cli sweep`, as a user runs it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "RunCli.hpp"

namespace weldcell::test {
namespace {

struct Offset {
  const char* name;
  const char* axis;
  const char* max;
};

class SweepDemoCell : public ::testing::TestWithParam<Offset> {};

/// Runs `weldcell-cli sweep` on the demo cell with `args` and checks every row: converged,
/// within 2 mm and 0.5 deg of the truth; `rows` of them.
void expectEveryRowFound(const std::vector<std::string>& args, std::size_t rows) {
  TempDir dir;
  std::vector<std::string> cmd{"sweep", (sourceDir() / "projects/tky-demo/tky-demo.wcell").string()};
  cmd.insert(cmd.end(), args.begin(), args.end());
  cmd.insert(cmd.end(), {"--csv", (dir / "sweep.csv").string(), "--json"});
  const auto r = runCli(cmd);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), rows);
  for (const auto& row : j["rows"]) {
    EXPECT_TRUE(row["converged"].get<bool>()) << row.dump();
    EXPECT_LE(row["translation_error"].get<double>(), 0.002) << row.dump();
    EXPECT_LE(row["rotation_error_deg"].get<double>(), 0.5) << row.dump();
  }
}

TEST_P(SweepDemoCell, FindsTheWorkpieceTo2mmAndHalfADegree) {
  expectEveryRowFound({"--axis", GetParam().axis, "--max", GetParam().max, "--steps", "2"}, 2);
}

TEST(SweepDemoCellNearBasin, ThePartTurnedByNinetyDegreesIsFoundNotTwentyMillimetresBeside) {
  // Seed 7 at -90 deg of yaw: ICP settled in a near basin 22 mm / 2.1 deg off (a turn about the
  // chord) until the final stage also started from the best turned about the part's long axis.
  expectEveryRowFound({"--axis", "yaw", "--max", "-90", "--steps", "4", "--seed", "7"}, 4);
}

TEST(SweepDemoCellTurnedRound, ThePartIsFoundTheRightWayRound) {
  // Seed 99, 600 mm up: every refined pose had the braces swapped (the part turned by 180 deg
  // about the vertical, 73 % inliers) until the final stage also started from the best turned
  // round; seed 5 at -60 and -90 deg of yaw: a pose turned over about a horizontal axis, braces
  // down into the bench, won the coarse ranking until poses tilted from upright were dropped.
  expectEveryRowFound({"--axis", "z", "--max", "0.6", "--steps", "4", "--seed", "99"}, 4);
  expectEveryRowFound({"--axis", "yaw", "--max", "-90", "--steps", "4", "--seed", "5"}, 4);
}

TEST(SweepDemoCellVerdict, APoseFoundTiltedIsNotConverged) {
  // Seed 7, 400 mm up (the part cut by the crop): the pose found fits 77 % of the points turned
  // by 29 deg about the chord. The sweep once called it converged (its settings lacked the
  // cell's 10-deg verdict tilt, which register and demo apply); every converged row is right.
  TempDir dir;
  const auto r = runCli({"sweep", (sourceDir() / "projects/tky-demo/tky-demo.wcell").string(), "--axis", "z", "--max", "0.6",
                         "--steps", "4", "--seed", "7", "--csv", (dir / "sweep.csv").string(), "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 4u);
  for (const auto& row : j["rows"]) {
    const bool right = row["translation_error"].get<double>() <= 0.002 && row["rotation_error_deg"].get<double>() <= 0.5;
    EXPECT_TRUE(right || !row["converged"].get<bool>()) << "a wrong pose passed as found: " << row.dump();
    if (!right) {
      EXPECT_NE(row["message"].get<std::string>().find("tilt: the pose is tilted by"), std::string::npos) << row.dump();
    }
  }
}

/// The labels of the SVG's tick texts of `cls` ("xtick" or "ytick"), in file order.
std::vector<std::string> tickLabels(const std::string& svg, const std::string& cls) {
  std::vector<std::string> labels;
  const std::regex re("<text class='" + cls + "'[^>]*>([^<]*)</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
    labels.push_back((*it)[1].str());
  return labels;
}

/// True when `step` is 1, 2 or 5 x 10^k.
bool isNiceStep(double step) {
  if (!(step > 0)) return false;
  const double mag = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const double m = step / mag;
  return std::abs(m - 1) < 1e-6 || std::abs(m - 2) < 1e-6 || std::abs(m - 5) < 1e-6;
}

/// Every panel's ticks (a panel starts again at its lowest value) are multiples of one nice
/// step, evenly spaced, and printed without round-off digits.
void expectNiceTicks(const std::vector<std::string>& labels) {
  ASSERT_GE(labels.size(), 2u);
  std::vector<std::vector<double>> panels(1);
  for (const auto& l : labels) {
    EXPECT_LE(l.size(), 7u) << "label '" << l << "' carries round-off digits";
    const double v = std::stod(l);
    if (!panels.back().empty() && v <= panels.back().back()) panels.emplace_back();
    panels.back().push_back(v);
  }
  for (const auto& ticks : panels) {
    ASSERT_GE(ticks.size(), 2u);
    const double step = ticks[1] - ticks[0];
    EXPECT_TRUE(isNiceStep(step)) << "step " << step;
    for (std::size_t i = 0; i < ticks.size(); ++i) {
      EXPECT_NEAR(ticks[i], ticks[0] + step * static_cast<double>(i), 1e-9 * std::max(1.0, std::abs(ticks[i])));
      EXPECT_NEAR(ticks[i] / step, std::round(ticks[i] / step), 1e-6) << ticks[i] << " is not a multiple of " << step;
    }
  }
}

TEST(SweepPlot, TickLabelsAreNiceNumbers) {
  // the paper's ICP (quick) on three offsets up to 0.25 m: axes 0..250 mm and errors of any size
  TempDir dir;
  const auto svg = dir / "sweep.svg";
  const auto r = runCli({"sweep", (sourceDir() / "projects/tky-demo/tky-demo.wcell").string(), "--method", "icp",
                         "--axis", "x", "--max", "0.25", "--steps", "3", "--csv", (dir / "sweep.csv").string(),
                         "--plot", svg.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream in(svg);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const auto x = tickLabels(text, "xtick");
  const auto y = tickLabels(text, "ytick");
  expectNiceTicks(x);
  expectNiceTicks(y);
  // the offsets 0, 125, 250 mm: ticks from 0 to 250 in a nice step
  ASSERT_FALSE(x.empty());
  EXPECT_EQ(x.front(), "0");
  EXPECT_NE(std::find(x.begin(), x.end(), "250"), x.end());
}

TEST(SweepCompare, DrawsThePapersIcpBesideThePipelineOnTheSameAxes) {
  // two offsets, both methods on the same captures: the paper's Fig. 4 and ours as one picture
  TempDir dir;
  const auto csv = dir / "sweep.csv", svg = dir / "sweep.svg";
  const auto r = runCli({"sweep", (sourceDir() / "projects/tky-demo/tky-demo.wcell").string(), "--axis", "x", "--max",
                         "0.2", "--steps", "2", "--compare", "icp", "--csv", csv.string(), "--plot", svg.string(), "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["method"], "global-icp");
  ASSERT_EQ(j["rows"].size(), 2u);
  EXPECT_EQ(j["compare"]["method"], "icp");
  ASSERT_EQ(j["compare"]["rows"].size(), 2u);
  // at no offset the paper's ICP starts on the truth and stays there
  const auto& icp0 = j["compare"]["rows"][0];
  EXPECT_DOUBLE_EQ(icp0["offset"].get<double>(), 0.0);
  EXPECT_TRUE(icp0["converged"].get<bool>()) << icp0.dump();
  EXPECT_LE(icp0["translation_error"].get<double>(), 0.005) << icp0.dump();
  // the pipeline finds the part at 200 mm
  EXPECT_LE(j["rows"][1]["translation_error"].get<double>(), 0.002) << j["rows"][1].dump();

  const auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  std::istringstream lines(slurp(csv));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("method,offset_mm,converged,", 0), 0u) << line;
  std::map<std::string, int> perMethod;
  while (std::getline(lines, line)) ++perMethod[line.substr(0, line.find(','))];
  EXPECT_EQ(perMethod["global-icp"], 2);
  EXPECT_EQ(perMethod["icp"], 2);

  const std::string plot = slurp(svg);
  // three panels, each with one line per method, and a legend naming both
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (auto at = plot.find(what); at != std::string::npos; at = plot.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<polyline class='series' data-method='global-icp'"), 3u);
  EXPECT_EQ(count("<polyline class='series' data-method='icp'"), 3u);
  EXPECT_EQ(count("<g class='legend'>"), 2u);
  expectNiceTicks(tickLabels(plot, "xtick"));
}

INSTANTIATE_TEST_SUITE_P(
    Extremes, SweepDemoCell,
    ::testing::Values(Offset{"x200mm", "x", "0.2"}, Offset{"xMinus200mm", "x", "-0.2"}, Offset{"x600mm", "x", "0.6"},
                      // -600 mm in x puts the part beside the robot's pedestal, which the sensors see
                      // (21 mm / 2.3 deg off before the upright check and the half-turn start)
                      Offset{"xMinus600mm", "x", "-0.6"}, Offset{"y600mm", "y", "0.6"},
                      Offset{"yMinus600mm", "y", "-0.6"}, Offset{"z600mm", "z", "0.6"}, Offset{"yaw18deg", "yaw", "18"},
                      Offset{"yaw180deg", "yaw", "180"},
                      // and further, 1 m off the bench's centre in +x, where both sensors still see it
                      // within 2.1 m. At y -1 m (off the bench's end) the demo part with its 0.65 m
                      // brace stubs is found 0.3 mm off for seed 3 but 0.54 m off along the chord,
                      // turned round, for seeds 1 and 2 (58 % inliers, reported converged): the wrong
                      // answer called right of the tracker's registration issue, said in the README.
                      // At y +1 m and x -1 m one sensor is 2.8 m away (noise sigma ~10 mm there).
                      Offset{"x1m", "x", "1.0"}),
    [](const ::testing::TestParamInfo<Offset>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace weldcell::test
