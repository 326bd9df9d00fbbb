#include "net/message.h"

#include <type_traits>

namespace garcia::net {

const char* type_name(const Body& body) {
  return std::visit(
      [](const auto& b) -> const char* {
        using T = std::decay_t<decltype(b)>;
        if constexpr (std::is_same_v<T, ControlMap>) return "MAP";
        if constexpr (std::is_same_v<T, ControlLoc>) return "LOC";
        if constexpr (std::is_same_v<T, ControlTar>) return "TAR";
        if constexpr (std::is_same_v<T, ControlBegin>) return "BEGIN";
        if constexpr (std::is_same_v<T, ControlStop>) return "STOP";
        if constexpr (std::is_same_v<T, ControlQuit>) return "QUIT";
        if constexpr (std::is_same_v<T, Beacon>) return "BEACON";
        if constexpr (std::is_same_v<T, QueryWhere>) return "WHERE";
        if constexpr (std::is_same_v<T, QueryWhat>) return "WHAT";
        if constexpr (std::is_same_v<T, QueryLoc>) return "LOC";
        if constexpr (std::is_same_v<T, QueryPref>) return "PREF";
        if constexpr (std::is_same_v<T, QueryIterPref>) return "XPREF";
        if constexpr (std::is_same_v<T, QueryBid>) return "BID";
        if constexpr (std::is_same_v<T, ControlTarPart>) return "TARC";
        if constexpr (std::is_same_v<T, QueryPrefPart>) return b.iteration < 0 ? "PREFC" : "XPREFC";
        if constexpr (std::is_same_v<T, QueryDone>) return "DONE";
        if constexpr (std::is_same_v<T, QueryIdle>) return "IDLE";
        if constexpr (std::is_same_v<T, QueryCbba>) return "CBBA";
        if constexpr (std::is_same_v<T, QueryVfc>) return "VFC";
        if constexpr (std::is_same_v<T, QueryRelay>) return "RELAY";
      },
      body);
}

const char* qualified_type_name(const Body& body) {
  return std::visit(
      [](const auto& b) -> const char* {
        using T = std::decay_t<decltype(b)>;
        if constexpr (std::is_same_v<T, ControlMap>) return "CONTROL.MAP";
        if constexpr (std::is_same_v<T, ControlLoc>) return "CONTROL.LOC";
        if constexpr (std::is_same_v<T, ControlTar>) return "CONTROL.TAR";
        if constexpr (std::is_same_v<T, ControlBegin>) return "CONTROL.BEGIN";
        if constexpr (std::is_same_v<T, ControlStop>) return "CONTROL.STOP";
        if constexpr (std::is_same_v<T, ControlQuit>) return "CONTROL.QUIT";
        if constexpr (std::is_same_v<T, Beacon>) return b.loc ? "BEACON.LOC" : "BEACON";
        if constexpr (std::is_same_v<T, QueryWhere>) return "Q.WHERE";
        if constexpr (std::is_same_v<T, QueryWhat>) return "Q.WHAT";
        if constexpr (std::is_same_v<T, QueryLoc>) return "Q.LOC";
        if constexpr (std::is_same_v<T, QueryPref>) return "Q.PREF";
        if constexpr (std::is_same_v<T, QueryIterPref>) return "Q.XPREF";
        if constexpr (std::is_same_v<T, QueryBid>) return "Q.BID";
        if constexpr (std::is_same_v<T, ControlTarPart>) return "CONTROL.TARC";
        if constexpr (std::is_same_v<T, QueryPrefPart>) {
          return b.iteration < 0 ? "Q.PREFC" : "Q.XPREFC";
        }
        if constexpr (std::is_same_v<T, QueryDone>) return "Q.DONE";
        if constexpr (std::is_same_v<T, QueryIdle>) return "Q.IDLE";
        if constexpr (std::is_same_v<T, QueryCbba>) return "Q.CBBA";
        if constexpr (std::is_same_v<T, QueryVfc>) return "Q.VFC";
        if constexpr (std::is_same_v<T, QueryRelay>) return "Q.RELAY";
      },
      body);
}

bool is_control(const Body& body) {
  return std::holds_alternative<ControlMap>(body) || std::holds_alternative<ControlLoc>(body) ||
         std::holds_alternative<ControlTar>(body) || std::holds_alternative<ControlBegin>(body) ||
         std::holds_alternative<ControlStop>(body) || std::holds_alternative<ControlQuit>(body) ||
         std::holds_alternative<ControlTarPart>(body);
}

bool is_relayable(const Body& body) {
  return std::holds_alternative<Beacon>(body) || std::holds_alternative<QueryPref>(body) ||
         std::holds_alternative<QueryPrefPart>(body) ||
         std::holds_alternative<QueryIterPref>(body) || std::holds_alternative<QueryBid>(body);
}

bool is_part(const Body& body) {
  return std::holds_alternative<ControlTarPart>(body) ||
         std::holds_alternative<QueryPrefPart>(body);
}

const char* dir_name(Dir d) {
  switch (d) {
    case Dir::kN:
      return "N";
    case Dir::kNE:
      return "NE";
    case Dir::kE:
      return "E";
    case Dir::kSE:
      return "SE";
    case Dir::kS:
      return "S";
    case Dir::kSW:
      return "SW";
    case Dir::kW:
      return "W";
    case Dir::kNW:
      return "NW";
    case Dir::kUnknown:
      return "u";
  }
  return "u";
}

std::optional<Dir> parse_dir(std::string_view s) {
  static constexpr Dir kAll[] = {Dir::kN,  Dir::kNE, Dir::kE,  Dir::kSE,     Dir::kS,
                                 Dir::kSW, Dir::kW,  Dir::kNW, Dir::kUnknown};
  for (Dir d : kAll) {
    if (s == dir_name(d)) return d;
  }
  return std::nullopt;
}

}  // namespace garcia::net
