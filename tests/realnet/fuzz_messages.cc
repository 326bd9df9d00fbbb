#include "fuzz_messages.h"

#include <array>
#include <vector>

namespace realnet {
namespace {

template <typename T, std::size_t N>
const T& pick(garcia::Rng& rng, const std::array<T, N>& items) {
  return items[static_cast<std::size_t>(rng.uniform_int(0, N - 1))];
}

std::string random_bytes(garcia::Rng& rng, std::size_t n) {
  std::string s(n, '\0');
  for (char& c : s) c = static_cast<char>(rng.uniform_int(0, 255));
  return s;
}

std::string random_number(garcia::Rng& rng) {
  static const std::array<const char*, 22> kSpecial = {
      "0",   "1",    "-1",         "9999",        "10000",
      "100", "101",  "2147483647", "-2147483648", "99999999999999999999",
      "1e5", "0x10", "+3",         " 4",          "4 ",
      "3.5", "nan",  "inf",        "-inf",        "1e308",
      "",    "007"};
  if (rng.uniform() < 0.5) return std::to_string(rng.uniform_int(-3, 120));
  return pick(rng, kSpecial);
}

std::string random_field(garcia::Rng& rng) {
  static const std::array<const char*, 14> kWords = {"N", "S",  "E",   "W",   "NE", "u",   "n",
                                                     "X", "t0", "t99", "t-1", "tt", "LOC", "\x7f"};
  switch (rng.uniform_int(0, 3)) {
    case 0:
      return random_number(rng);
    case 1:
      return pick(rng, kWords);
    case 2:
      return "t" + std::to_string(rng.uniform_int(-2, 40));
    default: {
      std::string s;
      const auto n = rng.uniform_int(0, 12);
      for (int i = 0; i < n; ++i) s += static_cast<char>(rng.uniform_int(32, 126));
      return s;
    }
  }
}

std::string random_sender(garcia::Rng& rng, const std::string& own_ip,
                          const std::string& robot_ip) {
  switch (rng.uniform_int(0, 5)) {
    case 0:
      return own_ip;
    case 1:
      return robot_ip;  // claims to be the robot itself
    case 2:
      return std::to_string(rng.uniform_int(0, 255)) + "." +
             std::to_string(rng.uniform_int(0, 255)) + "." +
             std::to_string(rng.uniform_int(0, 255)) + "." +
             std::to_string(rng.uniform_int(0, 255));
    case 3:
      return "";
    case 4:
      return "256.1.1.1";
    default:
      return random_field(rng);
  }
}

std::string look_alike(garcia::Rng& rng, const std::string& own_ip, const std::string& robot_ip) {
  static const std::array<const char*, 6> kHeads = {"CONTROL", "BEACON", "Q", "Q", "control", "QQ"};
  static const std::array<const char*, 15> kTypes = {"MAP",  "LOC",   "TAR",   "BEGIN", "STOP",
                                                     "QUIT", "WHERE", "WHAT",  "PREF",  "XPREF",
                                                     "BID",  "LOC",   "HELLO", "",      "begin"};
  std::string m = pick(rng, kHeads);
  m += "|" + random_sender(rng, own_ip, robot_ip);
  if (rng.uniform() < 0.9) m += "|" + std::string(pick(rng, kTypes));
  const auto fields = rng.uniform_int(0, 14);
  for (int i = 0; i < fields; ++i) m += "|" + random_field(rng);
  if (rng.uniform() < 0.2) m += '\0';
  if (rng.uniform() < 0.1) m += random_bytes(rng, static_cast<std::size_t>(rng.uniform_int(1, 8)));
  return m;
}

std::string valid_message(garcia::Rng& rng, const std::string& own_ip) {
  static const std::array<const char*, 8> kBodies = {
      "MAP|10|10", "LOC|3|4|N", "TAR|2|1|1|8|8",        "BEGIN",
      "WHERE",     "WHAT",      "PREF|2|0.5|t0|1.5|t1", "LOC|2|2|SW"};
  const std::string body = pick(rng, kBodies);
  const bool control = body.rfind("MAP", 0) == 0 || body.rfind("TAR", 0) == 0 || body == "BEGIN" ||
                       body == "LOC|3|4|N";
  return std::string(control ? "CONTROL|" : "Q|") + own_ip + "|" + body;
}

std::string mutate(garcia::Rng& rng, std::string m) {
  const auto edits = rng.uniform_int(1, 4);
  for (int i = 0; i < edits; ++i) {
    const auto pos =
        static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(m.size())));
    switch (rng.uniform_int(0, 3)) {
      case 0:  // flip a byte
        if (pos < m.size()) m[pos] = static_cast<char>(rng.uniform_int(0, 255));
        break;
      case 1:  // delete a run
        if (pos < m.size()) m.erase(pos, static_cast<std::size_t>(rng.uniform_int(1, 6)));
        break;
      case 2:  // insert a separator or a digit run
        m.insert(pos, rng.uniform() < 0.5 ? "|" : std::to_string(rng.uniform_int(0, 99999)));
        break;
      default:  // duplicate the tail
        m += m.substr(pos);
        break;
    }
  }
  return m;
}

}  // namespace

std::string fuzz_message(garcia::Rng& rng, const std::string& own_ip, const std::string& robot_ip,
                         FuzzKind* kind) {
  const double u = rng.uniform();
  FuzzKind k = u < 0.25   ? FuzzKind::kRandomBytes
               : u < 0.35 ? FuzzKind::kOversized
               : u < 0.75 ? FuzzKind::kLookAlike
                          : FuzzKind::kMutated;
  if (kind) *kind = k;
  switch (k) {
    case FuzzKind::kRandomBytes:
      return random_bytes(rng, static_cast<std::size_t>(rng.uniform_int(0, 600)));
    case FuzzKind::kOversized: {
      std::string m = look_alike(rng, own_ip, robot_ip);
      while (m.size() <= 512) m += "|" + random_field(rng) + "|" + random_number(rng);
      const auto extra = rng.uniform_int(0, 3000);
      m += std::string(static_cast<std::size_t>(extra), rng.uniform() < 0.5 ? '9' : '|');
      return m;
    }
    case FuzzKind::kLookAlike:
      return look_alike(rng, own_ip, robot_ip);
    case FuzzKind::kMutated:
      return mutate(rng, valid_message(rng, own_ip));
  }
  return {};
}

}  // namespace realnet
