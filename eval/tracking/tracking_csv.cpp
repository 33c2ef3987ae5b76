#include "uavbench/eval/tracking/tracking_csv.hpp"

#include <string>

#include "uavbench/core/io.hpp"

namespace uavbench::eval {

std::string tracking_csv_header() {
  return "t,x_ref,y_ref,z_ref,yaw_ref,x,y,z,yaw,roll,pitch,ex,ey,ez,pos_error,yaw_error,"
         "omega1,omega2,omega3,omega4,omega5,omega6";
}

std::string tracking_csv(const std::vector<TrackingSample>& series) {
  std::string out = tracking_csv_header() + "\n";
  out.reserve(series.size() * 22 * 20);
  auto put = [&](double v, bool last = false) {
    out += format_double(v);
    out += last ? '\n' : ',';
  };
  for (const TrackingSample& s : series) {
    put(s.t);
    for (int i = 0; i < 3; ++i) put(s.reference_position[i]);
    put(s.reference_yaw);
    for (int i = 0; i < 3; ++i) put(s.position[i]);
    // The vehicle's yaw on the reference's unwrapped branch, so that both
    // yaw columns are continuous (plots) and yaw_ref - yaw = yaw_error.
    put(s.reference_yaw - s.yaw_error);
    put(s.euler[0]);
    put(s.euler[1]);
    for (int i = 0; i < 3; ++i) put(s.position_error[i]);
    put(s.position_error.norm());
    put(s.yaw_error);
    for (int i = 0; i < 6; ++i) put(s.rotor_speeds[i], i == 5);
  }
  return out;
}

void write_tracking_csv(const std::vector<TrackingSample>& series, const std::string& file) {
  write_file_atomically(file, tracking_csv(series));
}

}  // namespace uavbench::eval
