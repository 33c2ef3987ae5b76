#pragma once

#include <Eigen/Core>

namespace uavbench::eval {

// The desired flat outputs (p_d, psi_d) at one time with the derivatives the
// backstepping controller uses: p_d'' feeds the position loop, p_d''' and
// p_d'''' the desired attitude's rate and acceleration (cascade mode).
struct ReferencePoint {
  double t = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d jerk = Eigen::Vector3d::Zero();
  Eigen::Vector3d snap = Eigen::Vector3d::Zero();
  double yaw = 0.0;  // unwrapped [rad]
  double yaw_rate = 0.0;
  double yaw_acceleration = 0.0;
};

// A reference trajectory over [start_time, end_time]: the smooth reference
// built from a Path (path_reference.hpp) or an analytic one (tests).
class Reference {
 public:
  Reference(double start_time, double end_time) : start_time_(start_time), end_time_(end_time) {}
  virtual ~Reference() = default;

  double start_time() const { return start_time_; }
  double end_time() const { return end_time_; }

  // Writes the reference at time t (clamped to [start_time, end_time]).
  void evaluate(double t, ReferencePoint* point) const { DoEvaluate(t < start_time_ ? start_time_ : (t > end_time_ ? end_time_ : t), point); }

 private:
  virtual void DoEvaluate(double t, ReferencePoint* point) const = 0;

  double start_time_;
  double end_time_;
};

}  // namespace uavbench::eval
