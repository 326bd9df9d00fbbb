#include "episode/trajectory_csv.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace garcia::episode {

namespace {
constexpr const char* kHeader = "t,robot,x,y,yaw,odom_x,odom_y,odom_yaw";
}

void write_trajectories_csv(const std::vector<TrajectorySample>& samples, const std::string& dir) {
  std::filesystem::create_directories(dir);
  const std::string path = (std::filesystem::path(dir) / "trajectories.csv").string();
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << kHeader << "\n";
  char line[256];
  for (const TrajectorySample& s : samples) {
    std::snprintf(line, sizeof line, "%.4f,%d,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f\n", s.t, s.robot, s.x,
                  s.y, s.yaw, s.odom_x, s.odom_y, s.odom_yaw);
    out << line;
  }
  if (!out) throw std::runtime_error("error writing " + path);
}

std::vector<TrajectorySample> read_trajectories_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line;
  if (!std::getline(in, line) || line != kHeader) {
    throw std::runtime_error(path + ":1: expected the header '" + std::string(kHeader) + "'");
  }
  std::vector<TrajectorySample> out;
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    TrajectorySample s;
    int consumed = 0;
    const int n = std::sscanf(line.c_str(), "%lf,%d,%lf,%lf,%lf,%lf,%lf,%lf%n", &s.t, &s.robot,
                              &s.x, &s.y, &s.yaw, &s.odom_x, &s.odom_y, &s.odom_yaw, &consumed);
    if (n != 8 || static_cast<std::size_t>(consumed) != line.size() || s.robot < 0 ||
        s.robot > 253) {
      throw std::runtime_error(path + ":" + std::to_string(lineno) +
                               ": expected 8 comma-separated numbers (" + kHeader + ")");
    }
    out.push_back(s);
  }
  return out;
}

std::vector<double> path_lengths(const std::vector<TrajectorySample>& samples, int robots) {
  std::vector<double> len(static_cast<std::size_t>(robots), 0.0);
  std::vector<const TrajectorySample*> last(static_cast<std::size_t>(robots), nullptr);
  for (const TrajectorySample& s : samples) {
    if (s.robot < 0 || s.robot >= robots) continue;
    const auto i = static_cast<std::size_t>(s.robot);
    if (last[i] != nullptr) len[i] += std::hypot(s.x - last[i]->x, s.y - last[i]->y);
    last[i] = &s;
  }
  return len;
}

}  // namespace garcia::episode
