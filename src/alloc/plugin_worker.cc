#include "alloc/plugin_worker.h"

#include <dlfcn.h>

#include <string>
#include <vector>

#include "alloc/plugin_api.h"
#include "alloc/plugin_channel.h"
#include "alloc/round_plugin_api.h"

namespace garcia::alloc {

namespace {

using channel::Reader;
using channel::Writer;

constexpr std::size_t kErrSize = 512;  // the message buffer every plugin call gets

// The loaded library and, for a round plugin, this worker's one instance.
struct Worker {
  void* handle = nullptr;
  const garcia_alloc_plugin* solver = nullptr;  // centralized descriptor, if exported and matching
  const garcia_round_plugin* round = nullptr;   // round descriptor, if exported and matching
  void* instance = nullptr;                     // from round->create()
};

void put_name(Writer& w, const char* name, const char* description) {
  w.u8(name != nullptr);
  w.str(name ? name : "");
  w.str(description ? description : "");
}

// kLoad: opens the library and describes both entry points (state 0: no symbol, 1: NULL
// descriptor, 2: descriptor, followed by its ABI and, if that matches, its fields).
void load(Worker& wk, Reader& in, Writer& out) {
  const std::string path = in.str();
  dlerror();
  wk.handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  out.u8(wk.handle != nullptr);
  if (wk.handle == nullptr) {
    const char* e = dlerror();
    out.str(e ? e : "unknown error");
    return;
  }
  auto alloc_entry =
      reinterpret_cast<garcia_alloc_plugin_entry_fn>(dlsym(wk.handle, GARCIA_ALLOC_PLUGIN_ENTRY));
  const garcia_alloc_plugin* a = alloc_entry ? alloc_entry() : nullptr;
  out.u8(alloc_entry == nullptr ? 0 : a == nullptr ? 1 : 2);
  if (a != nullptr) {
    out.u32(a->abi_version);
    if (a->abi_version == GARCIA_ALLOC_PLUGIN_ABI) {
      put_name(out, a->name, a->description);
      out.u8(a->solve != nullptr);
      wk.solver = a;
    }
  }
  auto round_entry =
      reinterpret_cast<garcia_round_plugin_entry_fn>(dlsym(wk.handle, GARCIA_ROUND_PLUGIN_ENTRY));
  const garcia_round_plugin* r = round_entry ? round_entry() : nullptr;
  out.u8(round_entry == nullptr ? 0 : r == nullptr ? 1 : 2);
  if (r != nullptr) {
    out.u32(r->abi_version);
    if (r->abi_version == GARCIA_ROUND_PLUGIN_ABI) {
      put_name(out, r->name, r->description);
      out.i32(r->wire);
      out.u8(r->create != nullptr);
      out.u8(r->destroy != nullptr);
      out.u8(r->begin != nullptr);
      out.u8(r->advance != nullptr);
      wk.round = r;
    }
  }
}

// Parameters as C string arrays pointing into `keys` and `values`.
struct CParams {
  std::vector<std::string> keys, values;
  std::vector<const char*> k, v;
  explicit CParams(Reader& in) : keys(in.strs()), values(in.strs()) {
    for (const std::string& s : keys) k.push_back(s.c_str());
    for (const std::string& s : values) v.push_back(s.c_str());
  }
  int n() const { return static_cast<int>(k.size()); }
};

void reply_error(Writer& out, int rc, const char* err) {
  out.i32(rc);
  out.str(std::string(err, strnlen(err, kErrSize)));
}

void solve(Worker& wk, Reader& in, Writer& out) {
  CParams p(in);
  const int rows = in.i32(), cols = in.i32();
  const std::vector<double> costs = in.f64s();
  std::vector<int> a(static_cast<std::size_t>(rows) + kGuardEntries, kGuardInt);
  for (int i = 0; i < rows; ++i) a[static_cast<std::size_t>(i)] = kUnwrittenInt;
  char err[kErrSize] = {0};
  const int rc = wk.solver->solve(costs.data(), rows, cols, p.k.data(), p.v.data(), p.n(), a.data(),
                                  err, sizeof err);
  reply_error(out, rc, err);
  out.i32s(a.data(), a.size());
}

void create(Worker& wk, Reader& in, Writer& out) {
  CParams p(in);
  char err[kErrSize] = {0};
  wk.instance = wk.round->create(p.k.data(), p.v.data(), p.n(), err, sizeof err);
  reply_error(out, wk.instance != nullptr ? 0 : 1, err);
}

std::vector<double> double_buffer(int len) {
  std::vector<double> v(static_cast<std::size_t>(len) + kGuardEntries, from_bits(kGuardBits));
  for (int i = 0; i < len; ++i) v[static_cast<std::size_t>(i)] = from_bits(kUnwrittenBits);
  return v;
}

int vector_len(const garcia_round_plugin* r, int targets) {
  return r->wire == GARCIA_WIRE_BID ? 2 : targets;
}

void begin(Worker& wk, Reader& in, Writer& out) {
  const int robots = in.i32(), self = in.i32();
  const std::vector<double> costs = in.f64s();
  const int targets = static_cast<int>(costs.size());
  std::vector<double> v = double_buffer(vector_len(wk.round, targets));
  int len = kUnwrittenInt;
  char err[kErrSize] = {0};
  const int rc = wk.round->begin(wk.instance, robots, self, costs.data(), targets, v.data(), &len,
                                 err, sizeof err);
  reply_error(out, rc, err);
  out.i32(len);
  out.f64s(v.data(), v.size());
}

void advance(Worker& wk, Reader& in, Writer& out) {
  const int round = in.i32(), robots = in.i32(), len = in.i32();
  const std::vector<double> received = in.f64s();
  std::vector<double> v = double_buffer(len);
  std::vector<int> a(static_cast<std::size_t>(robots) + kGuardEntries, kGuardInt);
  for (int i = 0; i < robots; ++i) a[static_cast<std::size_t>(i)] = kUnwrittenInt;
  garcia_round_step step{0, 1, kUnwrittenInt, kUnwrittenInt, v.data(), a.data()};
  char err[kErrSize] = {0};
  const int rc =
      wk.round->advance(wk.instance, round, received.data(), robots, len, &step, err, sizeof err);
  reply_error(out, rc, err);
  out.u8(step.outgoing == v.data() && step.assignment == a.data());  // host buffers kept
  out.i32(step.done);
  out.i32(step.converged);
  out.i32(step.own_target);
  out.i32(step.outgoing_len);
  out.f64s(v.data(), v.size());
  out.i32s(a.data(), a.size());
}

}  // namespace

int serve_plugin_worker(int fd) {
  Worker wk;
  std::string frame;
  try {
    while (channel::read_frame(fd, &frame)) {
      Reader in(std::move(frame));
      Writer out;
      const std::uint8_t op = in.u8();
      const bool loaded_solver = wk.solver != nullptr, loaded_round = wk.round != nullptr;
      if (op == channel::kLoad && wk.handle == nullptr) {
        load(wk, in, out);
      } else if (op == channel::kSolve && loaded_solver) {
        solve(wk, in, out);
      } else if (op == channel::kCreate && loaded_round && wk.instance == nullptr) {
        create(wk, in, out);
      } else if (op == channel::kBegin && wk.instance != nullptr) {
        begin(wk, in, out);
      } else if (op == channel::kAdvance && wk.instance != nullptr) {
        advance(wk, in, out);
      } else {
        return 2;  // a request out of order: the host sees the channel close
      }
      if (!channel::write_frame(fd, out.bytes())) return 1;
    }
  } catch (...) {
    return 2;  // a malformed request
  }
  if (wk.instance != nullptr && wk.round->destroy != nullptr) wk.round->destroy(wk.instance);
  return 0;  // the library stays mapped until exit: its code may still run atexit handlers
}

}  // namespace garcia::alloc
