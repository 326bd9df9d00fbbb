#include "python/trajectory_array.h"

namespace garcia::python {

py::array_t<double> trajectory_array(const std::vector<episode::TrajectorySample>& samples) {
  const auto n = static_cast<py::ssize_t>(samples.size());
  py::array_t<double> a({n, static_cast<py::ssize_t>(kTrajectoryColumns.size())});
  auto v = a.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const episode::TrajectorySample& s = samples[static_cast<std::size_t>(i)];
    const double row[] = {
        s.t, static_cast<double>(s.robot), s.x, s.y, s.yaw, s.odom_x, s.odom_y, s.odom_yaw};
    for (py::ssize_t c = 0; c < 8; ++c) v(i, c) = row[c];
  }
  return a;
}

}  // namespace garcia::python
