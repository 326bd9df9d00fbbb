// The message tap: one record for every message an endpoint sent, received, dropped, held,
// duplicated, rejected, ignored, refused or untagged (control auth) or lost by the radio,
// written as JSON Lines, with counters for the result file.
// Thread-safe: every endpoint of a run may share one tap.
#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/sim_time.h"
#include "net/transport.h"

namespace garcia::net {

enum class Verdict {
  kSent,        // handed to the kernel
  kSendFailed,  // could not be sent (connect failed after retries, too long, socket error)
  kReceived,    // delivered to the endpoint's owner by drain()
  kOwn,         // our own broadcast coming back: dropped, as the thesis does
  kDropped,     // dropped by fault injection
  kDelayed,     // held by fault injection until a later simulated time
  kDuplicated,  // an extra copy made by fault injection (its delivery is logged as kReceived)
  kRejected,    // malformed (the reason says why)
  kIgnored,     // unknown message type, ignored as the thesis ignores it
  kRefused,     // failed authentication (net/auth.h); the reason starts with its code
  kUntagged,    // accepted without a tag under control auth sign (its delivery: kReceived)
  kLost,        // not delivered by the radio (net/radio.h; the reason says why)
};
const char* verdict_name(Verdict v);  // "sent", "send_failed", "received", "own", ...

struct TapRecord {
  SimNanos sim = 0;   // simulated time of the event
  double wall_s = 0;  // wall seconds since the tap was made (filled by record())
  std::string at;     // address of the endpoint that saw it
  std::string src;    // sender address (field 1, or the socket's peer if unparsed)
  std::string dst;    // destination address (broadcast address for UDP sends)
  Transport transport = Transport::kUdp;  // udp or tcp
  std::size_t bytes = 0;                  // size on the wire
  std::string type;                  // qualified type ("Q.PREF", "CONTROL.MAP", "?" when unknown)
  Verdict verdict = Verdict::kSent;  // what happened
  std::string reason;                // why (rejections, failures), else empty
};

struct TapCount {
  std::uint64_t messages = 0;  // number of records
  std::uint64_t bytes = 0;     // sum of their sizes
};

struct TapCounters {
  std::map<std::string, TapCount> by_verdict;    // "sent", "received", "dropped", ...
  std::map<std::string, TapCount> by_transport;  // sent messages by "udp" / "tcp"
  std::map<std::string, TapCount> by_type;       // sent messages by qualified type
  std::map<std::string, TapCount> by_key;        // every record by "verdict/transport/type"
  std::map<std::string, TapCount> by_refusal;    // refused records by code (reason to ':')
  std::map<std::string, TapCount> lost_by_reason;  // radio losses by "out of range", ...
  nlohmann::json to_json() const;                // for the episode result file
};

class MessageTap {
 public:
  struct Options {
    std::string jsonl_path;     // JSON Lines output; empty = counters only
    bool keep_records = false;  // also keep records in memory (tests)
  };
  explicit MessageTap(Options options);  // throws std::runtime_error if the file cannot be made
  MessageTap(const MessageTap&) = delete;
  MessageTap& operator=(const MessageTap&) = delete;

  void record(TapRecord r);                // count it, stamp the wall time, write a line
  TapCounters counters() const;            // a snapshot
  std::vector<TapRecord> records() const;  // kept records (keep_records), in record order
  void flush();                            // flush the JSON Lines file
  static nlohmann::json to_json(const TapRecord& r);  // one line's object

 private:
  Options options_;
  mutable std::mutex mutex_;
  std::ofstream file_;
  TapCounters counters_;
  std::vector<TapRecord> records_;
  std::int64_t wall_start_ns_ = 0;
};

}  // namespace garcia::net
