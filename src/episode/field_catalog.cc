#include "episode/field_catalog.h"

#include <cstdio>
#include <stdexcept>

#include "alloc/registry.h"
#include "episode/catalog.h"
#include "episode/scenario_fields.h"
#include "plan/planner.h"

namespace garcia::episode {

namespace {

// Lists every field fields() visits, recursively.
class FieldLister {
 public:
  FieldLister(std::vector<FieldInfo>* out, std::string prefix)
      : out_(out), prefix_(std::move(prefix)) {}

  template <class T>
  void operator()(const char* key, const T& value, const char* help, const Field& = {}) {
    FieldInfo f{path(key), help, "", {}, {}};
    if constexpr (NamedEnum<T>) {
      f.kind = "enum";
      for (const auto& [v, name] : EnumNames<T>::kValues) f.choices.push_back(name);
      f.value = enum_name(value);
    } else {
      f.value = value;
      if constexpr (std::is_same_v<T, std::string>) {
        f.kind = "string";
      } else if constexpr (std::is_same_v<T, bool>) {
        f.kind = "boolean";
      } else if constexpr (std::is_integral_v<T>) {
        f.kind = "integer";
      } else if constexpr (std::is_floating_point_v<T>) {
        f.kind = "number";
      } else {
        f.kind = "object";
      }
    }
    out_->push_back(std::move(f));
  }

  template <class T>
  void object(const char* key, const T& block, const char* help, const Field& = {}) {
    out_->push_back({path(key), help, "object", {}, nlohmann::json::object()});
    FieldLister inner(out_, path(key));
    if constexpr (OptionalBlock<T>) {
      const typename T::value_type entry{};  // listed from a default block
      fields(entry, inner);
    } else {
      fields(block, inner);
    }
  }

  template <class T>
  void list(const char* key, const std::vector<T>&, const char* help, const Field& = {}) {
    out_->push_back({path(key), help, "array", {}, nlohmann::json::array()});
    FieldLister inner(out_, path(key) + "[]");
    const T entry{};
    fields(entry, inner);
  }

  void targets(const char* key, const std::vector<Cell>&, const std::vector<TargetTiming>&,
               const char* help, const Field& = {}) {
    list(key, std::vector<TargetEntry>{}, help);
  }

 private:
  std::string path(const char* key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

  std::vector<FieldInfo>* out_;
  std::string prefix_;  // path of the block listed
};

// "a, b or c".
std::string one_of(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out.empty() ? "(none)" : out;
}

void replace_all(std::string* text, const std::string& from, const std::string& to) {
  for (std::size_t at = text->find(from); at != std::string::npos;
       at = text->find(from, at + to.size())) {
    text->replace(at, from.size(), to);
  }
}

}  // namespace

std::vector<FieldInfo> list_fields(const Scenario& values) {
  std::vector<FieldInfo> out;
  FieldLister lister(&out, "");
  fields(values, lister);
  return out;
}

const FieldInfo& field_at(const std::vector<FieldInfo>& all, const std::string& path) {
  for (const FieldInfo& f : all) {
    if (f.path == path) return f;
  }
  throw std::logic_error("no scenario field '" + path + "' (scenario_fields.h)");
}

std::string expand_registries(std::string help, const std::string& models_dir) {
  if (help.find("{allocators}") != std::string::npos) {
    std::vector<std::string> names;
    for (const alloc::AllocatorInfo& a : alloc::registered_allocators()) names.push_back(a.name);
    replace_all(&help, "{allocators}", one_of(names) + " (`arena list allocators`)");
  }
  if (help.find("{planners}") != std::string::npos) {
    replace_all(&help, "{planners}", one_of(plan::planner_names()) + " (`arena list planners`)");
  }
  if (help.find("{arenas}") != std::string::npos) {
    replace_all(&help, "{arenas}", one_of(arena_names(models_dir)) + " (`arena list arenas`)");
  }
  return help;
}

std::string value_text(const nlohmann::json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number_float()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", value.get<double>());
    return buf;
  }
  return value.dump();
}

}  // namespace garcia::episode
