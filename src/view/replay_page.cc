#include "view/replay_page.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "view/arena_geometry.h"
#include "view/episode_files.h"
#include "view/replay_assets.h"
#include "view/replay_data.h"

namespace garcia::view {

namespace {

std::string html_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// JSON safe inside <script>: "</" (which could close the element) becomes "<\/", the same
// string to a JSON parser.
std::string script_safe_json(const nlohmann::json& j) {
  const std::string text = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += '\\';
  }
  return out;
}

}  // namespace

std::string replay_page_html(const std::string& title, const nlohmann::json& data) {
  // Each marker is replaced once, in template order, so inserted text is never searched.
  const std::string tpl = replay_html_template();
  const std::pair<const char*, std::string> parts[] = {{"@TITLE@", html_escape(title)},
                                                       {"@CSS@", replay_css()},
                                                       {"@DATA@", script_safe_json(data)},
                                                       {"@JS@", replay_js()}};
  std::string out;
  std::size_t pos = 0;
  for (const auto& [marker, text] : parts) {
    const std::size_t at = tpl.find(marker, pos);
    if (at == std::string::npos) throw std::logic_error(std::string("replay template lacks ") + marker);
    out.append(tpl, pos, at - pos);
    out += text;
    pos = at + std::string(marker).size();
  }
  out.append(tpl, pos, std::string::npos);
  return out;
}

std::string write_replay_page(const std::string& dir, const std::string& out,
                              const std::string& models_dir) {
  const EpisodeFiles files = read_episode_dir(dir);
  const ArenaGeometry arena = arena_geometry(files.scenario, models_dir);
  const std::string path =
      out.empty() ? (std::filesystem::path(dir) / "replay.html").string() : out;
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw std::runtime_error("cannot write " + path + ": check the directory is writable");
  f << replay_page_html(files.scenario.name, replay_data(files, arena));
  if (!f.flush()) throw std::runtime_error("error writing " + path);
  return path;
}

}  // namespace garcia::view
