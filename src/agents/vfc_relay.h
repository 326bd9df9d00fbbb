// Relays through virtual fusion centres (docs/radio.md, "Fusion centres"): the thesis's
// proposal for a team whose robots are not all in one another's range. A robot's radio
// neighbours are the robots it heard directly in the last neighbour_s; its VFC is the lowest
// address among itself and them, announced (Q|ip|VFC) with each beacon and whenever it changes.
// Each beacon and vector a robot learns is forwarded once, as a RELAY, to the neighbours this
// rule picks: a VFC (a robot some neighbour, or itself, names) to every neighbour, its members
// and the VFCs it reaches; every robot to its own VFC; and every robot to each neighbour of
// another group (a robot in several groups carries news between them). On a connected graph
// that reaches every robot: across any link, news either crosses it or meets the VFC of both
// ends. A member whose VFC moves out of range has another the next time it chooses.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <unordered_set>
#include <vector>

#include "core/sim_time.h"
#include "net/message.h"

namespace garcia::agents {

class VfcRelay {
 public:
  // `self`: own address; `neighbour_s`: how long a robot heard directly stays a neighbour.
  VfcRelay(std::string self, double neighbour_s);
  void heard(const std::string& from, SimNanos now);                // a direct message
  void announced(const std::string& from, const std::string& vfc);  // its Q|..|VFC
  std::string vfc(SimNanos now) const;                              // own VFC now
  // True when own VFC is not the one last announced (it is then taken as announced).
  bool announce_due(SimNanos now);
  // Where to forward `m` (the original, from m.sender) that came from neighbour `via`: the
  // neighbours the rule picks, or none if its text was forwarded before.
  std::vector<std::string> forward(const net::Message& m, const std::string& text,
                                   const std::string& via, SimNanos now);
  long long forwarded() const { return forwarded_; }  // RELAY copies sent so far

 private:
  bool is_vfc(SimNanos now) const;  // itself or a neighbour names it
  bool near(const std::pair<const std::string, SimNanos>& n, SimNanos now) const;

  std::string self_;
  SimNanos neighbour_ns_;
  std::map<std::string, SimNanos> neighbours_;  // address -> last heard directly
  std::map<std::string, std::string> groups_;   // neighbour -> the VFC it announced
  std::unordered_set<std::uint64_t> seen_;      // hashes of texts already forwarded
  std::string announced_;                       // own VFC as last announced
  long long forwarded_ = 0;
};

}  // namespace garcia::agents
