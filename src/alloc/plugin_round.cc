#include "alloc/plugin_round.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "alloc/plugin_loader.h"
#include "alloc/plugin_process.h"
#include "alloc/plugin_worker.h"

namespace garcia::alloc {

namespace {

std::string num(double x) {  // as %g: "1.5", "nan", "inf"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

const char* wire_name(WireFormat w) {
  return w == WireFormat::kBid ? "BID" : "XPREF";
}

}  // namespace

PluginRoundRobot::PluginRoundRobot(const std::string& path, std::string who, const Params& params,
                                   double timeout_s)
    : who_(std::move(who)) {
  PluginDescription d;
  proc_ = open_plugin(path, timeout_s, &d);
  if (!d.round) throw std::runtime_error(who_ + " no longer exports a round entry point");
  wire_ = d.wire;
  channel::Writer req;
  req.u8(channel::kCreate);
  std::vector<std::string> keys, values;
  for (const auto& [k, v] : params) {
    keys.push_back(k);
    values.push_back(v);
  }
  req.strs(keys);
  req.strs(values);
  channel::Reader in = proc_->call("create()", req);
  int rc = 0;
  std::string err;
  try {
    rc = in.i32();
    err = in.str();
  } catch (const std::runtime_error& e) {
    refuse(std::string("answered garbage (its worker): ") + e.what(), "create()");
  }
  if (rc != 0)
    throw std::invalid_argument(
        who_ + " refused its parameters in create(): " + (err.empty() ? "no message" : err));
}

PluginRoundRobot::~PluginRoundRobot() = default;

void PluginRoundRobot::refuse(const std::string& problem, const char* fn) const {
  throw std::runtime_error(who_ + " " + problem + " in " + fn);
}

std::vector<double> PluginRoundRobot::checked_vector(const std::vector<double>& buf, int len,
                                                     const char* fn) const {
  if (buf.size() != static_cast<std::size_t>(len_) + kGuardEntries)
    refuse("answered with a wrong-sized buffer (its worker)", fn);
  for (std::size_t g = static_cast<std::size_t>(len_); g < buf.size(); ++g)
    if (!has_bits(buf[g], kGuardBits))
      refuse("wrote past the " + std::to_string(len_) + " vector entries it was given", fn);
  if (len != len_)
    refuse("gave a vector of length " + (len == kUnwrittenInt ? "(unset)" : std::to_string(len)) +
               "; its " + wire_name(wire_) + " wire format needs " + std::to_string(len_),
           fn);
  std::vector<double> v(buf.begin(), buf.begin() + len_);
  for (int k = 0; k < len_; ++k) {
    const double x = v[static_cast<std::size_t>(k)];
    if (has_bits(x, kUnwrittenBits))
      refuse("left vector entry " + std::to_string(k) + " unwritten", fn);
    if (!std::isfinite(x))
      refuse("gave vector entry " + std::to_string(k) + " = " + num(x) + " (must be finite)", fn);
  }
  if (wire_ == WireFormat::kBid) {
    const int limit = std::max(robots_, targets_);
    if (v[0] != std::floor(v[0]) || v[0] < -1 || v[0] >= limit)
      refuse("bid on target " + num(v[0]) + ", not an integer in -1.." + std::to_string(limit - 1),
             fn);
  }
  return v;
}

std::vector<double> PluginRoundRobot::begin(int robots, int self_row,
                                            std::span<const double> own_costs) {
  if (robots < 1 || self_row < 0 || self_row >= robots)
    throw std::invalid_argument(who_ + ": self_row must be in [0, robots)");
  for (double c : own_costs)
    if (!std::isfinite(c)) throw std::invalid_argument(who_ + ": costs must be finite");
  robots_ = robots;
  self_ = self_row;
  targets_ = static_cast<int>(own_costs.size());
  len_ = wire_ == WireFormat::kBid ? 2 : targets_;
  channel::Writer req;
  req.u8(channel::kBegin);
  req.i32(robots);
  req.i32(self_row);
  req.f64s(own_costs.data(), own_costs.size());
  channel::Reader in = proc_->call("begin()", req);
  std::vector<double> buf;
  int rc = 0, len = 0;
  std::string err;
  try {
    rc = in.i32();
    err = in.str();
    len = in.i32();
    buf = in.f64s();
  } catch (const std::runtime_error& e) {
    refuse(std::string("answered garbage (its worker): ") + e.what(), "begin()");
  }
  if (rc != 0) refuse("failed: " + (err.empty() ? std::string("no message") : err), "begin()");
  std::vector<double> v = checked_vector(buf, len, "begin()");
  begun_ = true;
  return v;
}

Step PluginRoundRobot::advance(int round, const std::vector<std::vector<double>>& received) {
  if (!begun_) throw std::logic_error(who_ + ": advance() before begin()");
  if (static_cast<int>(received.size()) != robots_)
    throw std::invalid_argument(who_ + ": expected one vector per robot (" +
                                std::to_string(robots_) + "), got " +
                                std::to_string(received.size()));
  std::vector<double> flat;
  flat.reserve(static_cast<std::size_t>(robots_) * static_cast<std::size_t>(len_));
  for (std::size_t r = 0; r < received.size(); ++r) {
    if (static_cast<int>(received[r].size()) != len_)
      throw std::invalid_argument(who_ + ": robot " + std::to_string(r) + " sent a vector of " +
                                  std::to_string(received[r].size()) + " values, expected " +
                                  std::to_string(len_));
    flat.insert(flat.end(), received[r].begin(), received[r].end());
  }
  channel::Writer req;
  req.u8(channel::kAdvance);
  req.i32(round);
  req.i32(robots_);
  req.i32(len_);
  req.f64s(flat.data(), flat.size());
  channel::Reader in = proc_->call("advance()", req);
  int rc = 0, done = 0, converged = 0, own = 0, len = 0;
  bool pointers_kept = false;
  std::string err;
  std::vector<double> buf;
  std::vector<int> a;
  try {
    rc = in.i32();
    err = in.str();
    pointers_kept = in.u8() != 0;
    done = in.i32();
    converged = in.i32();
    own = in.i32();
    len = in.i32();
    buf = in.f64s();
    a = in.i32s();
  } catch (const std::runtime_error& e) {
    refuse(std::string("answered garbage (its worker): ") + e.what(), "advance()");
  }
  if (rc != 0) refuse("failed: " + (err.empty() ? std::string("no message") : err), "advance()");
  if (!pointers_kept)
    refuse("replaced the step's outgoing or assignment pointer (write into the host's buffers)",
           "advance()");
  Step s;
  s.outgoing = checked_vector(buf, len, "advance()");
  if (!done) return s;
  const auto n = static_cast<std::size_t>(robots_);
  if (a.size() != n + kGuardEntries)
    refuse("answered with a wrong-sized buffer (its worker)", "advance()");
  for (std::size_t g = n; g < a.size(); ++g)
    if (a[g] != kGuardInt)
      refuse("wrote past the " + std::to_string(n) + " assignment entries it was given",
             "advance()");
  a.resize(n);
  if (const std::string p = output_problem(a, targets_); !p.empty()) refuse(p, "advance()");
  if (own != a[static_cast<std::size_t>(self_)])
    refuse("gave own_target " + (own == kUnwrittenInt ? "(unset)" : std::to_string(own)) +
               " but assignment[self_row = " + std::to_string(self_) +
               "] = " + std::to_string(a[static_cast<std::size_t>(self_)]),
           "advance()");
  s.done = true;
  s.converged = converged != 0;
  s.assignment = std::move(a);
  s.own_target = own;
  return s;
}

}  // namespace garcia::alloc
