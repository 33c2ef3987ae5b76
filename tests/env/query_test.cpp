// Queries: drawn reproducibly from a randomised scene, written and read
// back exactly, refused when they are not the scene's.
#include "uavbench/env/query.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "uavbench/core/error.hpp"
#include "uavbench/env/replay.hpp"
#include "uavbench/env/scene_file.hpp"

namespace uavbench {
namespace {

TEST(QueryTest, TheSameSeedDrawsTheSameQueriesAndALongerSetStartsWithTheShorterOne) {
  const Scene scene = load_scene("env1-random");
  const std::vector<Query> a = draw_queries(scene, 50, 7);
  EXPECT_EQ(a, draw_queries(scene, 50, 7));
  const std::vector<Query> longer = draw_queries(scene, 80, 7);
  EXPECT_EQ(a, std::vector<Query>(longer.begin(), longer.begin() + 50));
  const std::vector<Query> other = draw_queries(scene, 50, 8);
  int same = 0;
  for (int i = 0; i < 50; ++i) same += a[static_cast<std::size_t>(i)].start == other[static_cast<std::size_t>(i)].start;
  EXPECT_EQ(same, 0);
}

TEST(QueryTest, TheDrawIsFixedByTheGeneratorAloneNotTheStandardLibrary) {
  // mt19937_64's outputs are fixed by the C++ standard; the draw turns the
  // first one into x by hand, so this number is the same with any library.
  const Scene scene = load_scene("env1-random");
  std::mt19937_64 rng(3);
  const double unit = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  const Query q = draw_queries(scene, 1, 3).front();
  EXPECT_EQ(q.start.x, scene.start.x.lo + (scene.start.x.hi - scene.start.x.lo) * unit);
  EXPECT_EQ(q.start.z, 10.0);  // fixed coordinates stay fixed
  EXPECT_EQ(q.start.psi_dot, 0.0);
}

TEST(QueryTest, QueriesFillTheScenesRangesAndPassItsCheck) {
  for (const char* name : {"env1-random", "env2-random"}) {
    const Scene scene = load_scene(name);
    const std::vector<Query> queries = draw_queries(scene, 400, 1);
    EXPECT_NO_THROW(check_queries_for_scene(queries, scene, name));
    double lo_x = 1e9, hi_x = -1e9, lo_psi = 1e9, hi_psi = -1e9, lo_gx = 1e9, hi_gx = -1e9;
    for (const Query& q : queries) {
      lo_x = std::min(lo_x, q.start.x), hi_x = std::max(hi_x, q.start.x);
      lo_psi = std::min(lo_psi, q.start.psi), hi_psi = std::max(hi_psi, q.start.psi);
      lo_gx = std::min(lo_gx, q.goal.x), hi_gx = std::max(hi_gx, q.goal.x);
    }
    // 400 uniform draws come within 2% of each end of every range.
    auto near = [](double value, double end, const Range& r) { return std::abs(value - end) < 0.02 * (r.hi - r.lo); };
    EXPECT_TRUE(near(lo_x, scene.start.x.lo, scene.start.x) && near(hi_x, scene.start.x.hi, scene.start.x)) << name;
    EXPECT_TRUE(near(lo_psi, scene.start.psi.lo, scene.start.psi) && near(hi_psi, scene.start.psi.hi, scene.start.psi)) << name;
    EXPECT_TRUE(near(lo_gx, scene.goal.x.lo, scene.goal.x) && near(hi_gx, scene.goal.x.hi, scene.goal.x)) << name;
  }
}

TEST(QueryTest, EveryQueryOfTheBuiltInRandomScenesIsWithinOneDescentsFlight) {
  // z falls at v2 from the start altitude: the flight lasts z / v2 and covers
  // v1 z / v2 in the plane. The farthest start-goal pair must be well inside
  // it, with room to turn from any heading.
  for (const char* name : {"env1-random", "env2-random"}) {
    const Scene s = load_scene(name);
    const double reach = s.kinematics.v1 * s.start.z.hi / s.kinematics.v2;
    const double farthest = std::hypot(s.start.x.hi - s.goal.x.lo, s.start.y.hi - s.goal.y.lo);
    EXPECT_LT(farthest + 8.0, reach) << name;
  }
}

TEST(QueryTest, TheCsvReadsBackToTheSameQueries) {
  const Scene scene = load_scene("env2-random");
  const std::vector<Query> queries = draw_queries(scene, 20, 11);
  const std::string text = queries_csv(queries);
  EXPECT_EQ(text.substr(0, text.find('\n')), "query,x,y,z,psi,psi_dot,goal_x,goal_y");
  EXPECT_EQ(parse_queries_csv(text, "q.csv"), queries);
}

TEST(QueryTest, AFixedSceneHasNoQueriesToDraw) {
  try {
    draw_queries(load_scene("env1"), 10, 0);
    FAIL() << "env1 drew queries";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("one start and one goal"), std::string::npos) << e.what();
  }
  EXPECT_THROW(draw_queries(load_scene("env1-random"), 0, 0), InputError);
}

TEST(QueryTest, BadQueryFilesAreRefusedWithTheLineAndTheReason) {
  const std::string header = "query,x,y,z,psi,psi_dot,goal_x,goal_y\n";
  auto message = [](const std::string& text) {
    try {
      parse_queries_csv(text, "q.csv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(message("query,x,y,z,psi,psi_dot,goal_x\n0,1,2,3,4,5,6\n").find("missing column 'goal_y'"), std::string::npos);
  EXPECT_NE(message(header).find("no queries"), std::string::npos);
  EXPECT_NE(message(header + "1,15,15,10,0,0,1,1\n").find("q.csv:2: column 'query' is 1, expected 0"), std::string::npos);
  EXPECT_NE(message(header + "0,15,nan,10,0,0,1,1\n").find("q.csv:2"), std::string::npos);
}

TEST(QueryTest, QueriesOfAnotherSceneAreRefusedNamingTheFirstOneOutside) {
  const Scene random1 = load_scene("env1-random");
  const Scene random2 = load_scene("env2-random");
  // env1-random starts from x, y in [12, 20]; env2-random only from [16.5, 20].
  std::vector<Query> queries = draw_queries(random1, 200, 5);
  try {
    check_queries_for_scene(queries, random2, "q.csv");
    FAIL() << "env1-random's queries passed as env2-random's";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("q.csv: query "), std::string::npos) << what;
    EXPECT_NE(what.find("of scene 'env2-random'"), std::string::npos) << what;
  }
  EXPECT_THROW(check_queries_for_scene(queries, load_scene("env1"), "q.csv"), InputError);
}

TEST(QueryTest, TheQuerysSceneFliesFromItsStartTowardsItsGoal) {
  const Scene scene = load_scene("env2-random");
  const Query q = draw_queries(scene, 3, 2)[2];
  const Scene fixed = scene_for_query(scene, q);
  EXPECT_FALSE(is_randomised(fixed));
  EXPECT_EQ(fixed.start.nominal(), q.start);
  EXPECT_EQ(fixed.goal.nominal(), q.goal);
  EXPECT_EQ(fixed.obstacles, scene.obstacles);
  const std::vector<double> torques(60, 0.3);
  const Flight a = fly(fixed, torques);
  const Flight b = fly(scene, q.start, q.goal, torques);
  EXPECT_EQ(a.total_return, b.total_return);
  EXPECT_EQ(replay(fixed, a.path).total_return, a.total_return);
  // The fixed scene validates and reads back as itself.
  EXPECT_EQ(parse_scene_yaml(scene_to_yaml(fixed), "fixed"), fixed);
}

}  // namespace
}  // namespace uavbench
