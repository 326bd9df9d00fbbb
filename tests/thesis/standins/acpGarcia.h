// Stand-in for the parts of the Acroname Garcia API (acpGarcia.h, aIO) that the thesis's
// AppServer listing calls, for the interoperability tests only. There is no robot: queued
// "move" (distance, m) and "pivot" (angle, rad, positive = counter-clockwise) behaviours run one
// after another, each after a short wall-clock delay (THESIS_GARCIA_STEP_MS, default 50), and
// update one in-memory pose shared by every acpGarcia of the process (the listing makes a new one
// per move). Each finished behaviour prints "garcia-standin: pose east_m north_m heading_rad"
// (from the pose at program start, facing North), so a test can see where the robot went.
#ifndef ACPGARCIA_STANDIN_H
#define ACPGARCIA_STANDIN_H

#include <deque>
#include <map>
#include <string>

typedef int aErr;                                           // error code
const aErr aErrNone = 0;                                    // no error
typedef void* aIOLib;                                       // library reference
void aIO_GetLibRef(aIOLib* ref, aErr* err);                 // always succeeds
void aIO_ReleaseLibRef(aIOLib ref, aErr* err);              // always succeeds
void aIO_MSSleep(aIOLib ref, unsigned long ms, aErr* err);  // sleeps ms

// A callback a behaviour runs when it starts or completes.
class acpCallback {
 public:
  virtual ~acpCallback() {}
  virtual aErr call() = 0;  // the user's code
};

// A value: bool, int, float, string or callback.
class acpValue {
 public:
  acpValue() : b_(false), i_(0), f_(0), cb_(0) {}         // empty
  acpValue(float f) : b_(false), i_(0), f_(f), cb_(0) {}  // float value
  acpValue& operator=(float f) {
    f_ = f;
    return *this;
  }                                                        // float value
  void set(acpCallback* cb) { cb_ = cb; }                  // callback value (not owned)
  bool getBoolVal() const { return b_; }                   // as bool
  int getIntVal() const { return i_; }                     // as int
  float getFloatVal() const { return f_; }                 // as float
  const char* getStringVal() const { return s_.c_str(); }  // as string
  acpCallback* getCallback() const { return cb_; }         // as callback
  bool b_;                                                 // bool value
  int i_;                                                  // int value
  float f_;                                                // float value
  std::string s_;                                          // string value
  acpCallback* cb_;                                        // callback value
};

// A behaviour or the robot: named values.
class acpObject {
 public:
  acpValue* getNamedValue(const char* name);                    // creates it if missing
  void setNamedValue(const char* name, const acpValue* value);  // copies it

 private:
  std::map<std::string, acpValue> values_;
};

// The robot: a behaviour queue over the shared pose.
class acpGarcia : public acpObject {
 public:
  acpGarcia();  // "active" at once
  ~acpGarcia();
  acpObject* createNamedBehavior(const char* type, const char* name);  // owned by the robot
  void queueBehavior(acpObject* behavior);                             // run in queue order
  void handleCallbacks(unsigned long ms);     // runs the next behaviour (after the step delay)
  acpValue* getNamedValue(const char* name);  // "active", "idle" are live

 private:
  std::deque<acpObject*> queue_;
  std::deque<acpObject*> owned_;
};

#endif
