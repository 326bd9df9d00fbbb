#include "alloc/cbba_message.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace garcia::alloc {

namespace {

void append(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest exact form
  out.push_back('|');
  out.append(buf, r.ptr);
}

void append(std::string& out, long long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.push_back('|');
  out.append(buf, r.ptr);
}

// Reads the '|'-separated fields of the text one by one.
class Fields {
 public:
  explicit Fields(std::string_view text) : text_(text) {}
  template <typename T>
  T next(const std::string& what) {
    if (done_) throw std::invalid_argument("cbba message: " + what + " is missing");
    std::size_t bar = text_.find('|', pos_);
    if (bar == std::string_view::npos) {
      bar = text_.size();
      done_ = true;
    }
    const std::string_view f = text_.substr(pos_, bar - pos_);
    pos_ = bar + 1;
    T v{};
    const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
    if (f.empty() || r.ec != std::errc() || r.ptr != f.data() + f.size())
      throw std::invalid_argument("cbba message: " + what + " '" + std::string(f) +
                                  "' is not a number");
    return v;
  }
  bool done() const { return done_; }

 private:
  std::string_view text_;  // the whole message
  std::size_t pos_ = 0;    // start of the next field
  bool done_ = false;      // the last field has been read
};

}  // namespace

std::string encode_cbba_message(const CbbaMessage& msg) {
  std::string out = std::to_string(msg.bids.size());
  append(out, static_cast<long long>(msg.timestamps.size()));
  for (double y : msg.bids) append(out, y);
  for (int z : msg.winners) append(out, static_cast<long long>(z));
  for (double s : msg.timestamps) append(out, s);
  return out;
}

CbbaMessage decode_cbba_message(std::string_view text) {
  Fields f(text);
  constexpr long long kMaxCount = 1 << 20;  // far above any team or task list
  const long long m = f.next<long long>("the task count");
  const long long n = f.next<long long>("the agent count");
  if (m < 0 || m > kMaxCount || n < 1 || n > kMaxCount)
    throw std::invalid_argument("cbba message: counts " + std::to_string(m) + " tasks, " +
                                std::to_string(n) + " agents are out of range");
  CbbaMessage msg;
  for (long long j = 0; j < m; ++j) {
    const double y = f.next<double>("bid " + std::to_string(j));
    if (!std::isfinite(y) || y < 0)
      throw std::invalid_argument("cbba message: bid " + std::to_string(j) +
                                  " must be finite and >= 0");
    msg.bids.push_back(y);
  }
  for (long long j = 0; j < m; ++j) {
    const long long z = f.next<long long>("winner " + std::to_string(j));
    if (z < -1 || z >= n)
      throw std::invalid_argument("cbba message: winner " + std::to_string(j) + " = " +
                                  std::to_string(z) + " is not -1 or an agent below " +
                                  std::to_string(n));
    msg.winners.push_back(static_cast<int>(z));
  }
  for (long long k = 0; k < n; ++k) {
    const double s = f.next<double>("timestamp " + std::to_string(k));
    if (!std::isfinite(s))
      throw std::invalid_argument("cbba message: timestamp " + std::to_string(k) +
                                  " is not finite");
    msg.timestamps.push_back(s);
  }
  if (!f.done()) throw std::invalid_argument("cbba message: fields after the last timestamp");
  return msg;
}

}  // namespace garcia::alloc
