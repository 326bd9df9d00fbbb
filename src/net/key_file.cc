#include "net/key_file.h"

#include <sys/stat.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/log.h"

namespace garcia::net {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

// One "<id> <hex>" line into `key`; the error text (without the location) on failure.
std::string parse_line(std::string_view line, TeamKey* key) {
  std::size_t gap = line.find_first_of(" \t");
  if (gap == std::string_view::npos) {
    return "expected '<id> <hex secret>' (e.g. 'k1 " + std::string(32, '0') + "'), got one word";
  }
  std::string_view id = line.substr(0, gap);
  std::string_view hex = trim(line.substr(gap));
  if (!valid_key_id(id)) {
    return "key id '" + std::string(id.substr(0, 24)) + "' must be 1..16 of A-Z a-z 0-9 _ -";
  }
  if (hex.find_first_of(" \t") != std::string_view::npos) {
    return "key " + std::string(id) + ": more than two words on the line";
  }
  if (hex.size() % 2 != 0) return "key " + std::string(id) + ": odd number of hex digits";
  for (char c : hex) {
    if (hex_value(c) < 0) return "key " + std::string(id) + ": secret is not hexadecimal";
  }
  const std::size_t n = hex.size() / 2;
  if (n < kMinKeyBytes || n > kMaxKeyBytes) {
    return "key " + std::string(id) + ": secret of " + std::to_string(n) + " bytes; use " +
           std::to_string(kMinKeyBytes) + ".." + std::to_string(kMaxKeyBytes) +
           " (e.g. 32 random bytes: openssl rand -hex 32)";
  }
  key->id.assign(id);
  key->secret.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    key->secret[i] =
        static_cast<std::uint8_t>(hex_value(hex[2 * i]) * 16 + hex_value(hex[2 * i + 1]));
  }
  return {};
}

}  // namespace

bool valid_key_id(std::string_view id) {
  return !id.empty() && id.size() <= kMaxKeyIdChars &&
         std::all_of(id.begin(), id.end(), [](char c) {
           return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                  c == '_' || c == '-';
         });
}

const TeamKey* KeyRing::find(std::string_view id) const {
  for (const TeamKey& k : keys) {
    if (k.id == id) return &k;
  }
  return nullptr;
}

KeyRing parse_key_file(std::string_view text, const std::string& origin) {
  KeyRing ring;
  std::size_t number = 0;
  while (!text.empty()) {
    ++number;
    std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    std::size_t hash = line.find('#');
    line = trim(line.substr(0, hash));
    if (line.empty()) continue;
    TeamKey key;
    std::string error = parse_line(line, &key);
    if (error.empty() && ring.find(key.id)) error = "key id " + key.id + " listed twice";
    if (!error.empty()) {
      throw std::invalid_argument("key file " + origin + " line " + std::to_string(number) + ": " +
                                  error);
    }
    ring.keys.push_back(std::move(key));
  }
  if (ring.keys.empty()) {
    throw std::invalid_argument("key file " + origin +
                                " holds no key; write one line '<id> <hex secret>', e.g. 'k1 ' "
                                "followed by the output of: openssl rand -hex 32");
  }
  return ring;
}

KeyRing load_key_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::invalid_argument("control key file '" + path +
                                "' cannot be read (does it exist? docs/security.md shows how to "
                                "make one)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && (st.st_mode & (S_IRWXG | S_IRWXO)) != 0) {
    GARCIA_LOG(kWarn, "net") << "control key file " << path
                             << " may be read by group or others; chmod 600 it";
  }
  return parse_key_file(text.str(), path);
}

}  // namespace garcia::net
