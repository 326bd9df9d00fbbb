#include "python/python_registry.h"

#include <stdexcept>

#include "python/python_allocator.h"

namespace garcia::python {

namespace {

struct Registered {
  std::string name;         // what scenarios and allocate() name
  std::string description;  // one line, for list_allocators()
  SharedObject f;           // the callable
};

std::vector<Registered>& registered() {
  static auto* list = new std::vector<Registered>;  // never destroyed: may outlive Python
  return *list;
}

}  // namespace

void register_python_allocator(const std::string& name, py::object f,
                               const std::string& description) {
  if (name.empty()) throw std::invalid_argument("register_allocator: the name is empty");
  if (!PyCallable_Check(f.ptr()))
    throw py::type_error("register_allocator: '" + name +
                         "': f must be callable as f(costs) -> assignment");
  alloc::AllocatorRegistry probe;  // the built-ins
  if (probe.find(name) != nullptr)
    throw std::invalid_argument("register_allocator: '" + name +
                                "' is a built-in allocator; choose another name");
  for (const Registered& r : registered()) {
    if (r.name == name)
      throw std::invalid_argument("register_allocator: '" + name +
                                  "' is already registered; unregister_allocator() it first");
  }
  registered().push_back({name, description.empty() ? "allocator written in Python" : description,
                          share(std::move(f))});
}

bool unregister_python_allocator(const std::string& name) {
  auto& list = registered();
  for (auto it = list.begin(); it != list.end(); ++it) {
    if (it->name == name) {
      list.erase(it);
      return true;
    }
  }
  return false;
}

std::vector<std::string> python_allocator_names() {
  std::vector<std::string> out;
  for (const Registered& r : registered()) out.push_back(r.name);
  return out;
}

std::vector<episode::InProcessAllocator> python_allocators() {
  std::vector<episode::InProcessAllocator> out;
  for (const Registered& r : registered()) {
    SharedObject f = r.f;
    std::string name = r.name;
    out.push_back({r.name, r.description,
                   [name, f](const alloc::Params& params) -> std::unique_ptr<alloc::Allocator> {
                     if (!params.empty())
                       throw std::invalid_argument("python allocator '" + name +
                                                   "' takes no parameters (got '" +
                                                   params.begin()->first + "')");
                     return std::make_unique<PythonAllocator>(name, f);
                   }});
  }
  return out;
}

void add_python_allocators(alloc::AllocatorRegistry& registry) {
  for (episode::InProcessAllocator& a : python_allocators())
    registry.add(a.name, a.description, std::move(a.make));
}

void clear_python_allocators() {
  registered().clear();
}

}  // namespace garcia::python
