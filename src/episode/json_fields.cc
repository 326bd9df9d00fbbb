#include "episode/json_fields.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace garcia::episode {

using nlohmann::json;

std::string join_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string index_path(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

std::string json_kind(const json& j) {
  switch (j.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array";
    case json::value_t::string:
      return "a string";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return "an integer";
    case json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}

ObjectReader::ObjectReader(const json& j, std::string what, std::string path)
    : j_(j), what_(std::move(what)), path_(std::move(path)) {
  if (!j_.is_object()) {
    throw std::invalid_argument(what_ + ": " + (path_.empty() ? std::string("the file") : path_) +
                                " must be a JSON object, got " + json_kind(j_));
  }
}

bool ObjectReader::has(const std::string& key) const {
  seen_.insert(key);  // asked about: a known field, listed when an unknown one is refused
  auto it = j_.find(key);
  return it != j_.end() && !it->is_null();
}

std::string ObjectReader::field(const std::string& key) const {
  return join_path(path_, key);
}

void ObjectReader::fail(const std::string& key, const std::string& message) const {
  throw std::invalid_argument(what_ + ": " + field(key) + ": " + message);
}

const json& ObjectReader::raw(const std::string& key) {
  seen_.insert(key);
  if (!has(key)) fail(key, "missing field (required)");
  return j_.at(key);
}

void ObjectReader::get(const std::string& key, std::string* out, bool required) {
  seen_.insert(key);
  if (!has(key)) {
    if (required) fail(key, "missing field (required; a string)");
    return;
  }
  const json& v = j_.at(key);
  if (!v.is_string()) fail(key, "expected a string, got " + json_kind(v));
  *out = v.get<std::string>();
}

void ObjectReader::get(const std::string& key, int* out, bool required) {
  seen_.insert(key);
  if (!has(key)) {
    if (required) fail(key, "missing field (required; an integer)");
    return;
  }
  const json& v = j_.at(key);
  if (!v.is_number_integer()) fail(key, "expected an integer, got " + json_kind(v));
  const auto x = v.get<std::int64_t>();
  if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max()) {
    fail(key, "integer " + std::to_string(x) + " is out of range");
  }
  *out = static_cast<int>(x);
}

void ObjectReader::get(const std::string& key, std::uint64_t* out, bool required) {
  seen_.insert(key);
  if (!has(key)) {
    if (required) fail(key, "missing field (required; a non-negative integer)");
    return;
  }
  const json& v = j_.at(key);
  if (v.is_number_unsigned()) {
    *out = v.get<std::uint64_t>();
  } else if (v.is_number_integer() && v.get<std::int64_t>() >= 0) {
    *out = static_cast<std::uint64_t>(v.get<std::int64_t>());
  } else if (v.is_number_integer()) {
    fail(key, "expected a non-negative integer, got " + std::to_string(v.get<std::int64_t>()));
  } else {
    fail(key, "expected a non-negative integer, got " + json_kind(v));
  }
}

void ObjectReader::get(const std::string& key, double* out, bool required) {
  seen_.insert(key);
  if (!has(key)) {
    if (required) fail(key, "missing field (required; a number)");
    return;
  }
  const json& v = j_.at(key);
  if (!v.is_number()) fail(key, "expected a number, got " + json_kind(v));
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(key, "expected a finite number");
  *out = x;
}

void ObjectReader::get(const std::string& key, bool* out, bool required) {
  seen_.insert(key);
  if (!has(key)) {
    if (required) fail(key, "missing field (required; true or false)");
    return;
  }
  const json& v = j_.at(key);
  if (!v.is_boolean()) fail(key, "expected true or false, got " + json_kind(v));
  *out = v.get<bool>();
}

ObjectReader ObjectReader::object(const std::string& key) {
  return ObjectReader(raw(key), what_, field(key));
}

std::vector<const json*> ObjectReader::array(const std::string& key, bool required) {
  seen_.insert(key);
  std::vector<const json*> out;
  if (!has(key)) {
    if (required) fail(key, "missing field (required; an array)");
    return out;
  }
  const json& v = j_.at(key);
  if (!v.is_array()) fail(key, "expected an array, got " + json_kind(v));
  for (const json& e : v) out.push_back(&e);
  return out;
}

void ObjectReader::reject_unknown() const {
  for (auto it = j_.begin(); it != j_.end(); ++it) {
    if (seen_.count(it.key()) == 0) {
      std::string allowed;
      for (const auto& k : seen_) allowed += (allowed.empty() ? "" : ", ") + k;
      fail(it.key(), "unknown field (allowed here: " + allowed + ")");
    }
  }
}

}  // namespace garcia::episode
