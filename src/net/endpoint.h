// One protocol endpoint (a robot or the host): its UDP socket, its TCP server, the one-shot
// TCP client, fault injection, the tap and the lockstep in-flight accounting. Made for one
// single-threaded poll loop: poll poll_fd() (plus the gate's tick fd), call drain(now) when it
// is readable or a tick came, act on each returned message, then mark_handled() it.
//
// Lockstep accounting (core/lockstep_gate.h): with a directory that has a gate, every send to
// in-process endpoints is counted BEFORE it leaves (UDP broadcast: one per in-process UDP
// socket on the port, the sender's own included; TCP: one if the destination is in-process),
// and un-counted if it could not leave. The receiver un-counts each message when the owner
// calls mark_handled(); messages the net layer consumes itself (own broadcasts, rejected,
// ignored, dropped, and delayed ones when they are put on hold) are un-counted by drain().
// A delayed message is delivered by a later drain(now) once now >= its due time, uncounted.
//
// Radio (services.radio, net/radio.h): a UDP datagram between simulated nodes is judged where
// it arrives, before fault injection (lost: tapped "lost" with the reason, un-counted); a TCP
// one-shot is judged before connecting, and a lost one fails as a connection that could not be
// made; a node over its capacity loses what it sends.
//
// Deterministic order: drain() returns messages sorted by sender address, then transport
// (UDP first), then per-sender arrival sequence. Not thread-safe: one owner thread.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/sim_clock.h"
#include "net/address.h"
#include "net/allow_list.h"
#include "net/auth.h"
#include "net/codec.h"
#include "net/directory.h"
#include "net/fault.h"
#include "net/radio.h"
#include "net/tap.h"
#include "net/tcp_client.h"
#include "net/transport.h"

namespace garcia::net {

struct EndpointConfig {
  std::string address = "127.0.0.10";                  // own IPv4: field 1, TCP server, source
  std::string broadcast_address = kLoopbackBroadcast;  // where broadcast() sends
  std::uint16_t udp_port = kDefaultUdpPort;            // UDP socket 0.0.0.0:udp_port
  std::uint16_t tcp_port = kDefaultTcpPort;            // TCP server address:tcp_port
  bool open_udp = true;                                // open the UDP socket
  bool open_tcp = true;                                // open the TCP server
  TcpClientOptions tcp_client;                         // connect timeout and retry policy
  std::chrono::milliseconds tcp_read_timeout{2000};    // server: accept to EOF, wall time
  std::size_t tcp_max_connections = 1000;              // server: open at once
  FormatOptions format;                                // float format, BEACON NUL
  FaultConfig faults;                                  // applied to what this endpoint receives
  AllowList allow_control;  // CONTROL only from sources (socket and field 1) in it; default all
  AuthConfig auth;          // control auth (net/auth.h): off (default), sign or require
};

// Shared services of the run; all optional.
struct EndpointServices {
  InProcessDirectory* directory = nullptr;  // in-process endpoints (and the gate); null = none
  MessageTap* tap = nullptr;                // message log and counters; null = none
  const SimClock* clock = nullptr;          // sim time stamped on sends; null = last drain's now
  const Radio* radio = nullptr;             // the radio medium (net/radio.h); null = perfect
};

// A message delivered by drain().
struct Incoming {
  Message message;                        // parsed (sender = field 1)
  Transport transport = Transport::kUdp;  // how it came
  std::uint32_t sender = 0;               // field 1 as a number (host order), the sort key
  std::uint32_t source = 0;               // socket source / peer address (host order)
  std::uint64_t sequence = 0;             // 0-based arrival number per (sender, transport) here
  SimNanos delivered_at = 0;              // the `now` of the drain() that returned it
  std::size_t bytes = 0;                  // size on the wire
  bool duplicate = false;                 // an extra copy made by fault injection
  bool counted = false;                   // still counted in flight: mark_handled() un-counts it
};

struct SendResult {
  bool ok = false;        // left this endpoint (UDP: handed to the kernel; TCP: sent and closed)
  std::string error;      // why not
  int attempts = 0;       // TCP connect attempts
  std::size_t bytes = 0;  // size on the wire
};

struct EndpointStats {
  std::uint64_t sent_udp = 0, sent_tcp = 0;  // messages that left
  std::uint64_t send_failed = 0;             // messages that could not leave
  std::uint64_t received = 0;                // delivered by drain() (duplicates included)
  std::uint64_t own = 0;                     // own broadcasts dropped
  std::uint64_t rejected = 0, ignored = 0;   // malformed / unknown type
  std::uint64_t refused = 0;                 // CONTROL from outside allow_control (also ignored)
  std::uint64_t dropped = 0, delayed = 0, duplicated = 0;  // fault injection
  std::uint64_t lost = 0;         // not delivered by the radio (UDP here, TCP and capacity: sent)
  std::uint64_t parts = 0;        // TARC / PREFC / XPREFC parts that reached reassembly
  std::uint64_t reassembled = 0;  // whole messages made from them (delivered: in received)
  std::uint64_t auth_verified = 0;  // messages whose tag verified (parts counted each)
  std::uint64_t auth_untagged = 0;  // untagged where a tag belongs, accepted (sign mode)
  std::uint64_t auth_refused = 0;   // refused by the verifier (tap verdict "refused")
};

class Endpoint {
 public:
  // Opens and binds the sockets and registers with the directory. Throws std::invalid_argument
  // for a bad address and std::runtime_error when a socket cannot be bound.
  explicit Endpoint(EndpointConfig config, EndpointServices services = {});
  ~Endpoint();  // unregisters, and un-counts whatever in-process messages are still unread
  Endpoint(const Endpoint&) = delete;
  Endpoint& operator=(const Endpoint&) = delete;

  const EndpointConfig& config() const { return config_; }        // as constructed
  const std::string& address() const { return config_.address; }  // own address, dotted

  int poll_fd() const;  // an epoll fd: readable (POLLIN) when drain() has something to do

  // Read everything readable, apply fault injection, release held messages due at `now`,
  // and return the deliverable messages in deterministic order. `ready` false: the caller's
  // poll found poll_fd() not readable, so no socket is read (no system call); only held
  // messages due at `now` are released.
  std::vector<Incoming> drain(SimNanos now, bool ready = true);
  void mark_handled(const Incoming& m);                // the owner is done with it
  void mark_handled(const std::vector<Incoming>& ms);  // each of them
  std::optional<SimNanos> next_held_due() const;       // earliest delayed message, if any
  std::size_t held() const { return held_.size(); }    // delayed messages waiting

  // Limits for parsing (known map size, target count); update them as MAP/TAR arrive.
  void set_parse_context(const ParseContext& c) { context_ = c; }
  const ParseContext& parse_context() const { return context_; }  // current limits

  // Send with field 1 = own address. A TAR, PREF or XPREF over 512 bytes goes as TARC /
  // PREFC / XPREFC parts (net/chunking.h); anything else over 512 bytes is refused. Under
  // control auth sign or require, each piece that needs a tag gets one (net/auth.h).
  SendResult broadcast(const Body& body);                        // UDP to broadcast:udp_port
  SendResult send_tcp(const std::string& to, const Body& body);  // TCP to to:config tcp_port
  SendResult send_tcp(const std::string& to, std::uint16_t port, const Body& body);  // explicit
  // Raw bytes, for host tools and tests (counted and tapped like any other message; never
  // tagged: they leave exactly as given).
  SendResult broadcast_raw(std::string_view bytes);
  SendResult send_tcp_raw(const std::string& to, std::uint16_t port, std::string_view bytes);

  EndpointStats stats() const { return stats_; }  // counters of this endpoint

 private:
  struct Arrival;
  // Test seam: fuzz/endpoint_receive_fuzzer.cc calls receive() through this friend only.
  friend struct EndpointReceiveProbe;
  // What drain() does with one message read from a socket (`size`: its size on the wire,
  // `truncated`: cut to the buffer, `cut`: why a TCP read ended early), without the socket.
  std::vector<Incoming> receive(std::string_view bytes, std::size_t size, bool truncated,
                                Transport t, std::uint32_t source, const std::string& cut,
                                SimNanos now);
  void handle_bytes(std::string_view bytes, std::size_t size, bool truncated, Transport t,
                    std::uint32_t source, bool counted, const std::string& cut, SimNanos now,
                    std::vector<Arrival>* out);
  // Fault injection on an accepted arrival: dropped, duplicated, held for a delay, or into `out`.
  void apply_faults(Arrival a, bool counted, SimNanos now, std::vector<Arrival>* out);
  // Release held messages due at `now`, sort, count and tap: the delivering half of drain().
  std::vector<Incoming> deliver(std::vector<Arrival>& arrivals, SimNanos now);
  // The verifier's verdict on a parsed message (tapped and counted); false: refused.
  bool authenticate(const SplitMessage& split, const ParseResult& r, std::uint32_t sender,
                    Transport t, std::size_t size, SimNanos now);
  // The bytes to send for `body` on `channel`: its pieces (net/chunking.h), tagged if due.
  std::vector<std::string> pieces_of(const Body& body, const AuthChannel& channel);
  SendResult send_udp_bytes(const std::string& bytes, const std::string& type);
  SendResult send_tcp_bytes(std::uint32_t to, std::uint16_t port, const std::string& bytes,
                            const std::string& type);
  void uncount(bool counted, int n = 1);
  void tap(Verdict v, Transport t, const std::string& src, const std::string& dst,
           std::size_t bytes, const std::string& type, std::string reason, SimNanos now);
  SimNanos send_time() const;
  // The radio's verdict on a message this endpoint sends now to `to` (TCP) or broadcasts
  // (to = 0: capacity only); kNone when there is no active radio.
  RadioLoss radio_send(std::uint32_t to, Transport t, std::size_t bytes, SimNanos now);
  void arm_timer();

  struct Impl;
  EndpointConfig config_;
  EndpointServices services_;
  std::uint32_t address_ = 0;
  std::uint32_t broadcast_ = 0;
  LockstepGate* gate_ = nullptr;  // directory's gate (counting on) or null
  FaultInjector faults_;
  ParseContext context_;
  EndpointStats stats_;
  SimNanos last_now_ = 0;
  std::unique_ptr<Impl> impl_;                                  // sockets, epoll, timer
  std::vector<std::unique_ptr<Arrival>> held_;                  // delayed by fault injection
  std::map<std::pair<std::uint32_t, int>, std::uint64_t> seq_;  // (sender, transport) -> next
  RadioWindow radio_window_;                                    // radio capacity: what we sent
  std::map<std::uint32_t, std::uint64_t> radio_tcp_seq_;        // TCP destination -> next
};

}  // namespace garcia::net
