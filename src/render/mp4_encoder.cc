#include "render/mp4_encoder.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <vector>

#include "core/log.h"

extern char** environ;

namespace garcia::render {

std::optional<std::string> find_program(const std::string& name) {
  if (name.empty()) return std::nullopt;
  if (name.find('/') != std::string::npos) {
    return access(name.c_str(), X_OK) == 0 ? std::optional<std::string>(name) : std::nullopt;
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) dir = ".";
    const std::string candidate = dir + "/" + name;
    std::error_code ec;
    if (access(candidate.c_str(), X_OK) == 0 && std::filesystem::is_regular_file(candidate, ec)) {
      return candidate;
    }
  }
  return std::nullopt;
}

bool encode_mp4(const std::string& frame_pattern, const std::string& out_mp4,
                const Mp4Options& opts) {
  const std::optional<std::string> ffmpeg = find_program(opts.ffmpeg);
  if (!ffmpeg) {
    GARCIA_LOG(kInfo, "render") << "'" << opts.ffmpeg << "' not found on PATH: no MP4 written ("
                                << "install ffmpeg for one); the PNG frames are complete";
    return false;
  }
  const std::string log_path = opts.log_path.empty() ? out_mp4 + ".log" : opts.log_path;
  std::ostringstream rate;
  rate << opts.fps;
  std::vector<std::string> args = {*ffmpeg,       "-hide_banner", "-loglevel",
                                   "error",       "-nostdin",     "-y",
                                   "-framerate",  rate.str(),     "-i",
                                   frame_pattern, "-vf",          "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                   "-c:v",        "libx264",      "-pix_fmt",
                                   "yuv420p",     out_mp4};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, ffmpeg->c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    GARCIA_LOG(kWarn, "render") << "could not start " << *ffmpeg << ": " << std::strerror(rc)
                                << "; no MP4 written";
    return false;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      GARCIA_LOG(kWarn, "render") << "lost track of ffmpeg: " << std::strerror(errno);
      return false;
    }
  }
  std::error_code ec;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 ||
      !std::filesystem::is_regular_file(out_mp4, ec)) {
    GARCIA_LOG(kWarn, "render") << "ffmpeg failed ("
                                << (WIFEXITED(status)
                                        ? "exit status " + std::to_string(WEXITSTATUS(status))
                                        : std::string("killed by a signal"))
                                << "); no MP4 written, see " << log_path;
    return false;
  }
  GARCIA_LOG(kInfo, "render") << "wrote " << out_mp4;
  return true;
}

}  // namespace garcia::render
