// Strict reading of JSON objects for user files (scenarios, sweep specs): every error names the
// field by its path ("robots[1].row") and says what was expected; unknown fields are rejected so
// that a typo never silently falls back to a default. Errors throw std::invalid_argument.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace garcia::episode {

class ObjectReader {
 public:
  // `what` names the file kind in messages ("scenario"); `path` is this object's field path
  // ("" for the top level). Throws if `j` is not an object.
  ObjectReader(const nlohmann::json& j, std::string what, std::string path);

  bool has(const std::string& key) const;             // present (and not null)
  const nlohmann::json& raw(const std::string& key);  // the value; throws if missing
  std::string field(const std::string& key) const;    // "path.key" for messages

  // Typed getters: `required` ones throw "missing field" when absent; optional ones leave
  // `out` (its in-class default) unchanged when absent. Wrong types throw naming the field.
  void get(const std::string& key, std::string* out, bool required = false);
  void get(const std::string& key, int* out, bool required = false);
  void get(const std::string& key, std::uint64_t* out, bool required = false);
  void get(const std::string& key, double* out, bool required = false);
  void get(const std::string& key, bool* out, bool required = false);

  ObjectReader object(const std::string& key);  // nested object (must be present)
  // Nested array: throws if missing (when required) or not an array; empty when absent.
  std::vector<const nlohmann::json*> array(const std::string& key, bool required = false);

  // Throws naming the first field that was never read: call after all getters.
  void reject_unknown() const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;  // throw
  const std::string& what() const { return what_; }  // file kind, for nested readers
  const std::string& path() const { return path_; }  // this object's path

 private:
  const nlohmann::json& j_;     // the object read
  std::string what_;            // "scenario", "sweep spec"
  std::string path_;            // field path of this object
  mutable std::set<std::string> seen_;  // keys read or asked about so far
};

// "path[i]" / "path.key" joiners for messages.
std::string join_path(const std::string& path, const std::string& key);
std::string index_path(const std::string& path, std::size_t i);

// The type of a JSON value in words ("a string", "an array", ...), for messages.
std::string json_kind(const nlohmann::json& j);

}  // namespace garcia::episode
