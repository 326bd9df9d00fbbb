// What a CBBA agent broadcasts after building its bundle: its winning bids y_i, winners z_i
// (one per task) and timestamps s_i (one per agent), and their text form. The text carries
// every number exactly (shortest round-trip form), so every receiver compares the same bids.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace garcia::alloc {

struct CbbaMessage {
  std::vector<double> bids;        // y_i: per task, the highest bid the sender knows (0: none)
  std::vector<int> winners;        // z_i: per task, the agent it believes wins, or -1
  std::vector<double> timestamps;  // s_i: per agent, when the sender last had news of it
  bool operator==(const CbbaMessage&) const = default;
};

// "<m>|<n>|y_0|...|y_m-1|z_0|...|z_m-1|s_0|...|s_n-1": m tasks, n agents, '|' between fields.
std::string encode_cbba_message(const CbbaMessage& message);
// The inverse. Throws std::invalid_argument naming the field for anything malformed (a
// missing or extra field, a number that does not parse, a bid that is negative or not
// finite, a winner below -1, a timestamp that is not finite).
CbbaMessage decode_cbba_message(std::string_view text);

}  // namespace garcia::alloc
