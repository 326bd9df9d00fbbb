// Stand-in Garcia API (see acpGarcia.h).
#include "acpGarcia.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>

namespace {

struct Pose {
  double east = 0, north = 0, heading = 0;  // m, m, rad (0 = North, + = counter-clockwise)
};
Pose g_pose;         // one robot per process
std::mutex g_mutex;  // the listing moves from its main thread only; guard anyway
int g_next_id = 1;   // behaviour unique-id

unsigned long step_ms() {
  const char* v = getenv("THESIS_GARCIA_STEP_MS");
  if (!v || !*v) return 50;
  return strtoul(v, nullptr, 10);
}

}  // namespace

void aIO_GetLibRef(aIOLib* ref, aErr* err) {
  if (ref) *ref = nullptr;
  if (err) *err = aErrNone;
}

void aIO_ReleaseLibRef(aIOLib, aErr* err) {
  if (err) *err = aErrNone;
}

void aIO_MSSleep(aIOLib, unsigned long ms, aErr* err) {
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
  if (err) *err = aErrNone;
}

acpValue* acpObject::getNamedValue(const char* name) {
  return &values_[name];
}

void acpObject::setNamedValue(const char* name, const acpValue* value) {
  values_[name] = *value;
}

acpGarcia::acpGarcia() {
  acpObject::getNamedValue("active")->b_ = true;
}

acpGarcia::~acpGarcia() {
  for (acpObject* b : owned_) delete b;
}

acpObject* acpGarcia::createNamedBehavior(const char* type, const char* name) {
  acpObject* b = new acpObject;
  owned_.push_back(b);
  acpValue v;
  v.s_ = type;
  b->setNamedValue("type", &v);
  v.s_ = name;
  b->setNamedValue("name", &v);
  v.s_.clear();
  v.i_ = g_next_id++;
  b->setNamedValue("unique-id", &v);
  return b;
}

void acpGarcia::queueBehavior(acpObject* behavior) {
  queue_.push_back(behavior);
}

acpValue* acpGarcia::getNamedValue(const char* name) {
  acpValue* v = acpObject::getNamedValue(name);
  if (strcmp(name, "idle") == 0) v->b_ = queue_.empty();
  if (strcmp(name, "active") == 0) v->b_ = true;
  return v;
}

void acpGarcia::handleCallbacks(unsigned long ms) {
  if (queue_.empty()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    return;
  }
  acpObject* b = queue_.front();
  queue_.pop_front();
  if (acpCallback* cb = b->getNamedValue("execute-callback")->getCallback()) cb->call();
  std::this_thread::sleep_for(std::chrono::milliseconds(step_ms()));
  const std::string type = b->getNamedValue("type")->getStringVal();
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    if (type == "move") {
      const double d = b->getNamedValue("distance")->getFloatVal();
      g_pose.east += -std::sin(g_pose.heading) * d;
      g_pose.north += std::cos(g_pose.heading) * d;
    } else if (type == "pivot") {
      g_pose.heading += b->getNamedValue("angle")->getFloatVal();
    }
    printf("garcia-standin: pose %.4f %.4f %.4f\n", g_pose.east, g_pose.north, g_pose.heading);
    fflush(stdout);
  }
  b->getNamedValue("completion-status")->i_ = 0;
  if (acpCallback* cb = b->getNamedValue("completion-callback")->getCallback()) cb->call();
}
