// The two visitors that carry a scenario's fields (scenario_fields.h) to and from JSON:
// FieldReader reads what fields() visits from one object, strictly (json_fields.h: errors name
// the field's path, a field never visited is unknown); FieldWriter writes it back. Used by
// parse_scenario and to_json (scenario_json.cc).
#pragma once

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "episode/json_fields.h"
#include "episode/scenario_fields.h"

namespace garcia::episode {

// Reads one JSON object into a block; `given` collects the path of every field present.
class FieldReader {
 public:
  FieldReader(ObjectReader& r, std::set<std::string>* given) : r_(r), given_(given) {}

  template <class T>
  void operator()(const char* key, T& value, const char* /*help*/, const Field& f = {}) {
    if (!f.present) return;  // not a field here: left unread, so refused if given
    if (r_.has(key)) given_->insert(r_.field(key));
    if constexpr (NamedEnum<T>) {
      if (!r_.has(key) && !f.required) return;
      std::string name;
      r_.get(key, &name, f.required);
      const auto e = enum_from_name<T>(name);
      if (!e) {
        r_.fail(key, "'" + name + "' is not a " + EnumNames<T>::kNoun + "; use " +
                         enum_choices<T>(", ", " or "));
      }
      value = *e;
    } else if constexpr (std::is_same_v<T, nlohmann::json>) {
      if (!r_.has(key)) return;
      const nlohmann::json& j = r_.raw(key);
      if (!j.is_object()) r_.fail(key, "expected an object, got " + json_kind(j));
      value = j;
    } else {
      r_.get(key, &value, f.required);
      if constexpr (std::is_same_v<T, std::string>) {
        if (f.heading) read_heading(key, &value);
      }
    }
  }

  template <class T>
  void object(const char* key, T& block, const char* help, const Field& f = {}) {
    if (!r_.has(key)) return;
    if constexpr (OptionalBlock<T>) {
      block.emplace();  // given: present
      object(key, *block, help, f);
    } else {
      given_->insert(r_.field(key));
      const nlohmann::json& j = r_.raw(key);
      if (f.or_name && j.is_string()) {  // "allocator": "optimal"
        FirstText name{j.get<std::string>()};
        fields(block, name);
        return;
      }
      ObjectReader sub(j, r_.what(), r_.field(key));
      FieldReader v(sub, given_);
      fields(block, v);
      sub.reject_unknown();
    }
  }

  template <class T>
  void list(const char* key, std::vector<T>& out, const char* /*help*/, const Field& f = {}) {
    const auto items = r_.array(key, f.required);
    if (r_.has(key)) given_->insert(r_.field(key));
    for (std::size_t i = 0; i < items.size(); ++i) {
      ObjectReader e(*items[i], r_.what(), index_path(r_.field(key), i));
      T item;
      FieldReader v(e, given_);
      fields(item, v);
      e.reject_unknown();
      out.push_back(item);
    }
  }

  // The targets' cells, and their timing when any target has one (else a static set: empty).
  void targets(const char* key, std::vector<Cell>& cells, std::vector<TargetTiming>& timing,
               const char* help, const Field& f = {}) {
    std::vector<TargetEntry> entries;
    list(key, entries, help, f);
    bool timed = false;
    for (const TargetEntry& t : entries) {
      cells.push_back(t.cell);
      timed = timed || t.timing.appear_s != 0 || t.timing.service_s != 0;
    }
    if (!timed) return;
    timing.clear();
    for (const TargetEntry& t : entries) timing.push_back(t.timing);
  }

 private:
  // A block given as a plain string: the string is its first text field.
  struct FirstText {
    std::string text;
    bool done = false;
    template <class T>
    void operator()(const char*, T& value, const char*, const Field& = {}) {
      if constexpr (std::is_same_v<T, std::string>) {
        if (!done) value = text;
        done = true;
      }
    }
    template <class B>
    void object(const char*, B&, const char*, const Field& = {}) {}
    template <class E>
    void list(const char*, std::vector<E>&, const char*, const Field& = {}) {}
  };

  void read_heading(const char* key, std::string* value) const {
    static constexpr std::array<const char*, 8> kHeadings = {"N", "NE", "E", "SE",
                                                             "S", "SW", "W", "NW"};
    std::string up = *value;
    std::transform(up.begin(), up.end(), up.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    if (std::none_of(kHeadings.begin(), kHeadings.end(), [&](const char* h) { return up == h; })) {
      r_.fail(key, "'" + *value + "' is not a heading; use one of N NE E SE S SW W NW");
    }
    *value = up;
  }

  ObjectReader& r_;                // the object read
  std::set<std::string>* given_;  // paths of the fields present, shared by nested readers
};

// Writes a block's fields into a JSON object (those whose Field says write and present).
class FieldWriter {
 public:
  explicit FieldWriter(nlohmann::json* out) : out_(out) {}

  template <class T>
  void operator()(const char* key, const T& value, const char* /*help*/, const Field& f = {}) {
    if (!f.present || !f.write) return;
    if constexpr (NamedEnum<T>) {
      (*out_)[key] = enum_name(value);
    } else {
      (*out_)[key] = value;
    }
  }

  template <class T>
  void object(const char* key, const T& block, const char* help, const Field& f = {}) {
    if (!f.write) return;
    if constexpr (OptionalBlock<T>) {
      if (block) object(key, *block, help, f);  // unset: left out
    } else {
      nlohmann::json j = nlohmann::json::object();
      FieldWriter w(&j);
      fields(block, w);
      (*out_)[key] = j;
    }
  }

  template <class T>
  void list(const char* key, const std::vector<T>& items, const char* /*help*/,
            const Field& f = {}) {
    if (!f.write) return;
    nlohmann::json a = nlohmann::json::array();
    for (const T& item : items) {
      nlohmann::json j = nlohmann::json::object();
      FieldWriter w(&j);
      fields(item, w);
      a.push_back(j);
    }
    (*out_)[key] = a;
  }

  void targets(const char* key, const std::vector<Cell>& cells,
               const std::vector<TargetTiming>& timing, const char* help, const Field& f = {}) {
    std::vector<TargetEntry> entries;
    for (std::size_t j = 0; j < cells.size(); ++j) {
      entries.push_back({cells[j], j < timing.size() ? timing[j] : TargetTiming{}});
    }
    list(key, entries, help, f);
  }

 private:
  nlohmann::json* out_;  // the object written
};

}  // namespace garcia::episode
