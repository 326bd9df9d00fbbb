#include "alloc/params.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace garcia::alloc {

void parse_param_assignment(const std::string& text, Params& params) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument("--param '" + text + "': expected key=value, e.g. beta=1.5");
  params[text.substr(0, eq)] = text.substr(eq + 1);
}

namespace {

double parse_number(const std::string& allocator, const std::string& key,
                    const std::string& value) {
  double v = 0;
  const char* end = value.data() + value.size();
  auto [ptr, ec] = std::from_chars(value.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v))
    throw std::invalid_argument(allocator + ": parameter " + key + "='" + value +
                                "' is not a finite number");
  return v;
}

}  // namespace

void ParamReader::get(const std::string& key, double* out, double lo, double hi) {
  used_.insert(key);
  auto it = params_.find(key);
  if (it == params_.end()) return;
  const double v = parse_number(allocator_, key, it->second);
  if (v < lo || v > hi)
    throw std::invalid_argument(allocator_ + ": parameter " + key + "=" + it->second +
                                " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                "]");
  *out = v;
}

void ParamReader::get(const std::string& key, float* out, double lo, double hi) {
  double v = *out;
  get(key, &v, lo, hi);
  *out = static_cast<float>(v);
}

void ParamReader::get(const std::string& key, int* out, long long lo, long long hi) {
  used_.insert(key);
  auto it = params_.find(key);
  if (it == params_.end()) return;
  long long v = 0;
  const std::string& s = it->second;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size())
    throw std::invalid_argument(allocator_ + ": parameter " + key + "='" + s +
                                "' is not an integer");
  if (v < lo || v > hi)
    throw std::invalid_argument(allocator_ + ": parameter " + key + "=" + s + " is outside [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "]");
  *out = static_cast<int>(v);
}

void ParamReader::get(const std::string& key, std::uint64_t* out) {
  used_.insert(key);
  auto it = params_.find(key);
  if (it == params_.end()) return;
  std::uint64_t v = 0;
  const std::string& s = it->second;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size())
    throw std::invalid_argument(allocator_ + ": parameter " + key + "='" + s +
                                "' is not an unsigned integer");
  *out = v;
}

void ParamReader::get(const std::string& key, std::string* out,
                      const std::vector<std::string>& choices) {
  used_.insert(key);
  auto it = params_.find(key);
  if (it == params_.end()) return;
  for (const std::string& c : choices) {
    if (c == it->second) {
      *out = c;
      return;
    }
  }
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
  throw std::invalid_argument(allocator_ + ": parameter " + key + "='" + it->second +
                              "' is not one of " + list);
}

void ParamReader::finish() const {
  for (const auto& [key, value] : params_) {
    if (used_.count(key) == 0) {
      std::string known;
      for (const std::string& k : used_) known += (known.empty() ? "" : ", ") + k;
      throw std::invalid_argument(allocator_ + ": unknown parameter '" + key + "'" +
                                  (known.empty() ? " (it takes none)" : " (known: " + known + ")"));
    }
  }
}

}  // namespace garcia::alloc
