#include "net/tap.h"

#include <chrono>
#include <stdexcept>

namespace garcia::net {
namespace {

std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

nlohmann::json count_map(const std::map<std::string, TapCount>& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, c] : m) j[k] = {{"messages", c.messages}, {"bytes", c.bytes}};
  return j;
}

}  // namespace

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::kSent:
      return "sent";
    case Verdict::kSendFailed:
      return "send_failed";
    case Verdict::kReceived:
      return "received";
    case Verdict::kOwn:
      return "own";
    case Verdict::kDropped:
      return "dropped";
    case Verdict::kDelayed:
      return "delayed";
    case Verdict::kDuplicated:
      return "duplicated";
    case Verdict::kRejected:
      return "rejected";
    case Verdict::kRefused:
      return "refused";
    case Verdict::kUntagged:
      return "untagged";
    case Verdict::kIgnored:
      return "ignored";
    case Verdict::kLost:
      return "lost";
  }
  return "?";
}

nlohmann::json TapCounters::to_json() const {
  nlohmann::json j = {{"by_verdict", count_map(by_verdict)},
                      {"sent_by_transport", count_map(by_transport)},
                      {"sent_by_type", count_map(by_type)},
                      {"by_key", count_map(by_key)}};
  if (!by_refusal.empty()) j["by_refusal"] = count_map(by_refusal);
  if (!lost_by_reason.empty()) j["lost_by_reason"] = count_map(lost_by_reason);  // a radio's
  return j;
}

MessageTap::MessageTap(Options options)
    : options_(std::move(options)), wall_start_ns_(steady_ns()) {
  if (!options_.jsonl_path.empty()) {
    file_.open(options_.jsonl_path, std::ios::out | std::ios::trunc);
    if (!file_) {
      throw std::runtime_error("cannot write the message tap file '" + options_.jsonl_path +
                               "': check that its directory exists and is writable");
    }
  }
}

nlohmann::json MessageTap::to_json(const TapRecord& r) {
  nlohmann::json j = {{"sim_s", to_seconds(r.sim)},
                      {"wall_s", r.wall_s},
                      {"at", r.at},
                      {"src", r.src},
                      {"dst", r.dst},
                      {"transport", transport_name(r.transport)},
                      {"bytes", r.bytes},
                      {"type", r.type},
                      {"verdict", verdict_name(r.verdict)}};
  if (!r.reason.empty()) j["reason"] = r.reason;
  return j;
}

void MessageTap::record(TapRecord r) {
  r.wall_s = static_cast<double>(steady_ns() - wall_start_ns_) * 1e-9;
  std::string line;
  if (file_.is_open()) {
    // error_handler replace: a reason quoting odd bytes must not throw.
    line = to_json(r).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  auto add = [&](TapCount& c) {
    c.messages += 1;
    c.bytes += r.bytes;
  };
  const char* verdict = verdict_name(r.verdict);
  add(counters_.by_verdict[verdict]);
  if (r.verdict == Verdict::kSent) {
    add(counters_.by_transport[transport_name(r.transport)]);
    add(counters_.by_type[r.type]);
  }
  if (r.verdict == Verdict::kLost) add(counters_.lost_by_reason[r.reason]);
  add(counters_.by_key[std::string(verdict) + "/" + transport_name(r.transport) + "/" + r.type]);
  if (r.verdict == Verdict::kRefused)
    add(counters_.by_refusal[r.reason.substr(0, r.reason.find(':'))]);
  if (file_.is_open()) file_ << line << '\n';
  if (options_.keep_records) records_.push_back(std::move(r));
}

TapCounters MessageTap::counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counters_;
}

std::vector<TapRecord> MessageTap::records() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return records_;
}

void MessageTap::flush() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (file_.is_open()) file_.flush();
}

}  // namespace garcia::net
