#pragma once

#include <cmath>

#include <Eigen/Core>

#include "uavbench/eval/tracking/reference.hpp"

namespace uavbench::eval::testing {

// Hold a point and a yaw: the target of a step response.
class PointReference final : public Reference {
 public:
  PointReference(const Eigen::Vector3d& position, double yaw, double duration)
      : Reference(0.0, duration), position_(position), yaw_(yaw) {}

 private:
  void DoEvaluate(double t, ReferencePoint* p) const override {
    *p = ReferencePoint{};
    p->t = t;
    p->position = position_;
    p->yaw = yaw_;
  }
  Eigen::Vector3d position_;
  double yaw_;
};

// A horizontal circle of radius r flown at angular rate w around `centre`,
// yaw along the direction of flight: every derivative in closed form.
class CircleReference final : public Reference {
 public:
  CircleReference(const Eigen::Vector3d& centre, double radius, double rate, double duration)
      : Reference(0.0, duration), centre_(centre), radius_(radius), rate_(rate) {}

 private:
  void DoEvaluate(double t, ReferencePoint* p) const override {
    const double a = rate_ * t, r = radius_, w = rate_;
    const double c = std::cos(a), s = std::sin(a);
    p->t = t;
    p->position = centre_ + Eigen::Vector3d(r * c, r * s, 0.0);
    p->velocity = Eigen::Vector3d(-r * w * s, r * w * c, 0.0);
    p->acceleration = Eigen::Vector3d(-r * w * w * c, -r * w * w * s, 0.0);
    p->jerk = Eigen::Vector3d(r * w * w * w * s, -r * w * w * w * c, 0.0);
    p->snap = Eigen::Vector3d(r * w * w * w * w * c, r * w * w * w * w * s, 0.0);
    p->yaw = a + 1.5707963267948966;
    p->yaw_rate = w;
    p->yaw_acceleration = 0.0;
  }
  Eigen::Vector3d centre_;
  double radius_, rate_;
};

}  // namespace uavbench::eval::testing
