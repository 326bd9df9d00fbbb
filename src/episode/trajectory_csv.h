// trajectories.csv: one row per robot per sample (time, robot, ground-truth x y yaw, odometry
// x y yaw), header first. Also read back, for `arena render DIR`.
#pragma once

#include <string>
#include <vector>

namespace garcia::episode {

struct TrajectorySample {
  double t = 0;         // simulated seconds
  int robot = 0;        // robot index
  double x = 0;         // ground truth, metres East
  double y = 0;         // ground truth, metres North
  double yaw = 0;       // ground truth, radians CCW from East
  double odom_x = 0;    // the robot's odometry
  double odom_y = 0;    // the robot's odometry
  double odom_yaw = 0;  // the robot's odometry
};

// Write `samples` (in the given order) to <dir>/trajectories.csv; throws on I/O errors.
void write_trajectories_csv(const std::vector<TrajectorySample>& samples, const std::string& dir);
// Read a trajectories.csv file; throws std::runtime_error naming the line on malformed input.
std::vector<TrajectorySample> read_trajectories_csv(const std::string& path);

// Ground-truth path length of each robot (index = robot), summed over consecutive samples.
std::vector<double> path_lengths(const std::vector<TrajectorySample>& samples, int robots);

}  // namespace garcia::episode
