#include "uavbench/eval/suite/query_difficulty.hpp"

#include <cmath>
#include <functional>
#include <limits>

#include "uavbench/env/reward.hpp"
#include <ompl/base/ScopedState.h>

#include "uavbench/planners/guarded_dubins_space.hpp"

namespace uavbench::eval {

namespace {

constexpr double kTwoPi = 6.283185307179586;

// A planar curve of length `length`, `at(s)` its (x, y) after arc length s.
struct PlanarCurve {
  double length = 0.0;
  std::function<void(double s, double* x, double* y)> at;
};

// Whether the UAV, flying the curve at v1 while falling at v2 from the
// query's altitude, reaches the goal's landing square before the ground with
// no sample in contact. A curve that ends before the square is entered (it
// ends on the goal, so only by rounding) does not land.
bool lands_clean(const Scene& scene, const CollisionWorld& world, const Query& query, const PlanarCurve& curve) {
  const double step = scene.kinematics.v1 * scene.kinematics.dt;
  const int samples = static_cast<int>(std::ceil(curve.length / step));
  UavState s = query.start;
  for (int k = 0; k <= samples; ++k) {
    curve.at(std::min(k * step, curve.length), &s.x, &s.y);
    s.z = query.start.z - scene.kinematics.v2 * scene.kinematics.dt * k;
    if (world.collides(s)) return false;
    if (in_landing_square(scene.landing, s, query.goal)) return true;
    if (reached_ground(s)) return false;
  }
  return false;
}

PlanarCurve straight(const Query& query) {
  const double dx = query.goal.x - query.start.x, dy = query.goal.y - query.start.y;
  const double length = std::hypot(dx, dy);
  return {length, [=](double s, double* x, double* y) {
            const double t = length > 0 ? s / length : 0.0;
            *x = query.start.x + t * dx;
            *y = query.start.y + t * dy;
          }};
}

}  // namespace

QueryEase query_ease(const Scene& scene, const CollisionWorld& world, const Query& query) {
  QueryEase ease;
  ease.straight_clean = lands_clean(scene, world, query, straight(query));

  const double radius = scene.kinematics.v1 / kEasyQueryYawRate;
  const auto space = std::make_shared<GuardedDubinsStateSpace>(radius);
  ompl::base::ScopedState<ompl::base::SE2StateSpace> from(space), to(space), best_to(space);
  from->setXY(query.start.x, query.start.y);
  from->setYaw(query.start.psi);
  double best = std::numeric_limits<double>::infinity();
  for (int h = 0; h < kEasyQueryGoalHeadings; ++h) {
    to->setXY(query.goal.x, query.goal.y);
    to->setYaw(kTwoPi * h / kEasyQueryGoalHeadings);
    // OMPL's distance is the curve's length (the normalised length times the radius).
    const double length = space->distance(from.get(), to.get());
    if (length < best) {
      best = length;
      best_to = to;
    }
  }
  ompl::base::ScopedState<ompl::base::SE2StateSpace> point(space);
  const PlanarCurve dubins{best, [&](double s, double* x, double* y) {
                             space->interpolate(from.get(), best_to.get(), best > 0 ? s / best : 0.0, point.get());
                             *x = point->getX();
                             *y = point->getY();
                           }};
  ease.dubins_clean = lands_clean(scene, world, query, dubins);
  return ease;
}

std::vector<bool> easy_queries(const Scene& scene, const std::vector<Query>& queries) {
  const CollisionWorld world(scene);
  std::vector<bool> easy;
  easy.reserve(queries.size());
  for (const Query& query : queries) easy.push_back(query_ease(scene, world, query).easy());
  return easy;
}

std::vector<bool> easy_outcomes(const Scene& scene, const std::vector<QueryOutcome>& outcomes) {
  if (!scene.start.z.is_fixed() || !scene.start.psi_dot.is_fixed()) return {};
  std::vector<Query> queries;
  for (const QueryOutcome& o : outcomes) {
    Query q;
    q.id = o.query;
    q.start = {o.start.x, o.start.y, scene.start.z.mid(), o.start.psi, scene.start.psi_dot.mid()};
    q.goal = o.goal;
    queries.push_back(q);
  }
  return easy_queries(scene, queries);
}

}  // namespace uavbench::eval
