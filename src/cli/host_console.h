// The interactive host (the thesis's AppController menu, Appendix A): reads menu letters and
// answers from a stream and drives a running HostController.
//   t  send TCP message to a specific robot     u  send UDP message to all robots
//   a  send TCP message to all robots           r  display all known robots (long)
//   l  list all known robots (short)            b  build map (broadcasts MAP)
//   m  show map (Figure 16)                     s  set locations (robots: LOC; targets: TAR)
//   n  display network information              x  exit controller program
// Messages that can be typed: begin, stop, quit, map, loc (one robot), tar. Unlike the listing,
// other text is not sent (it is not a protocol message). End of input exits like 'x'.
#pragma once

#include <cstdint>
#include <istream>
#include <optional>
#include <ostream>
#include <string>

#include "agents/host_controller.h"

namespace garcia::cli {

// What 'n' shows (_displayNetInfo).
struct ConsoleNetInfo {
  std::string hostname;           // this machine's name
  std::string address;            // the host's IPv4
  std::string broadcast;          // UDP broadcast address
  std::uint16_t udp_port = 8025;  // UDP port
  std::uint16_t tcp_port = 8100;  // TCP port
};

class HostConsole {
 public:
  HostConsole(agents::HostController& host, ConsoleNetInfo net, std::istream& in,
              std::ostream& out);
  int run();  // the menu loop until 'x' or end of input; returns 0

 private:
  void menu();
  void send_tcp(bool to_all);
  void send_udp();
  void show_robots(bool short_list);
  void build_map();
  void show_map();
  void set_locations();
  void set_robot_location(int which);
  void set_targets();
  void net_info();
  std::optional<std::string> word();  // next whitespace-separated token; nullopt at EOF
  // ensureValidInt(): a non-negative integer below `max`, re-asking on bad input; nullopt if
  // the user typed `escape` (or input ended).
  std::optional<int> read_index(int max, const std::string& prompt, const std::string& escape);
  // The CONTROL body for a typed message, or nullopt with the reason printed.
  std::optional<net::Body> typed_message(const std::string& text, int which, bool to_all);

  agents::HostController& host_;
  ConsoleNetInfo net_;
  std::istream& in_;
  std::ostream& out_;
};

}  // namespace garcia::cli
