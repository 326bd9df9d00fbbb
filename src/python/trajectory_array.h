// The sampled trajectories of a run as one NumPy array: shape (samples, 8), float64, one row per
// robot per sample in the order of trajectories.csv (time, then robot), with its columns.
#pragma once

#include <pybind11/numpy.h>

#include <array>
#include <vector>

#include "episode/trajectory_csv.h"

namespace garcia::python {

namespace py = pybind11;

// t (simulated s), robot (index), x, y, yaw (ground truth: m East, m North, rad CCW from East),
// odom_x, odom_y, odom_yaw (the robot's odometry): the header of trajectories.csv.
inline constexpr std::array<const char*, 8> kTrajectoryColumns = {
    "t", "robot", "x", "y", "yaw", "odom_x", "odom_y", "odom_yaw"};

py::array_t<double> trajectory_array(const std::vector<episode::TrajectorySample>& samples);

}  // namespace garcia::python
