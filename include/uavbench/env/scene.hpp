#pragma once

#include <string>
#include <vector>

#include "uavbench/core/range.hpp"
#include "uavbench/env/uav_state.hpp"

namespace uavbench {

// Equation (aa) of the paper; defaults are its Table I.
struct KinematicParams {
  double v1 = 2.0;        // speed in the xy-plane [m/s]
  double v2 = 0.5;        // descent speed [m/s]; z is therefore a clock
  double dt = 0.1;        // sampling time [s]
  double tau_min = -0.5;  // yaw torque bounds; actions are clipped to them
  double tau_max = 0.5;
  bool operator==(const KinematicParams&) const = default;
};

// Equations (111), (quad), (r2), (123); defaults are Table I.
struct RewardParams {
  double k1 = 1e-3;  // weight of the squared xy-distance to the goal
  double k2 = 1e-4;  // weight of the squared altitude
  double c1 = 10.0;  // bonus inside the landing square
  double c2 = 10.0;  // penalty per obstacle whose margin is entered
  double c3 = 0.2;   // margin: penalised when d² - r² <= c3
  // Ours, 0 in every scene file and for everything scored: the learner's
  // extra pay for landing on the square's centre line (rl::TrainerConfig's
  // landing_centring, docs/learners.md, "Landing centring").
  double centring = 0.0;
  bool operator==(const RewardParams&) const = default;
};

// Half-widths of the landing square centred on the goal.
struct LandingSquare {
  double lx = 0.2;
  double ly = 0.2;
  bool operator==(const LandingSquare&) const = default;
};

// A vertical cylinder from the ground up past the start altitude.
struct Cylinder {
  double x = 0.0;
  double y = 0.0;
  double radius = 1.0;
  bool operator==(const Cylinder&) const = default;
};

// Region used by planners (sampling) and figures. Leaving it does not end an
// episode: the paper has no walls.
struct Bounds {
  Range x{-5.0, 25.0};
  Range y{-5.0, 25.0};
  Range z{0.0, 10.0};
  bool operator==(const Bounds&) const = default;
};

// Where episodes start: each coordinate fixed or drawn uniformly from a range.
struct StartSpec {
  Range x = Range::fixed(20.0);
  Range y = Range::fixed(20.0);
  Range z = Range::fixed(10.0);
  Range psi = Range::fixed(5.0 * 3.14159265358979323846 / 4.0);
  Range psi_dot = Range::fixed(0.0);
  bool operator==(const StartSpec&) const = default;

  bool is_fixed() const {
    return x.is_fixed() && y.is_fixed() && z.is_fixed() && psi.is_fixed() && psi_dot.is_fixed();
  }
  // The start used when nothing is sampled: the middle of every range.
  UavState nominal() const { return {x.mid(), y.mid(), z.mid(), psi.mid(), psi_dot.mid()}; }
};

struct GoalSpec {
  Range x = Range::fixed(0.0);
  Range y = Range::fixed(0.0);
  bool operator==(const GoalSpec&) const = default;

  bool is_fixed() const { return x.is_fixed() && y.is_fixed(); }
  Goal nominal() const { return {x.mid(), y.mid()}; }
};

// Everything that defines one UAV navigation problem. Shared by learners,
// planners and the evaluation harness so that all of them fly the same thing.
struct Scene {
  std::string name = "unnamed";
  Bounds bounds;
  StartSpec start;
  GoalSpec goal;
  LandingSquare landing;
  KinematicParams kinematics;
  RewardParams reward;
  std::vector<Cylinder> obstacles;
  double body_radius = 0.1;  // UAV body sphere used for collision and clearance
  bool terminate_on_collision = false;
  bool operator==(const Scene&) const = default;

  // Upper bound on episode length: z falls by v2 dt every step.
  int max_steps() const;
};

}  // namespace uavbench
