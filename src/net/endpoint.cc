#include "net/endpoint.h"

#include <sys/epoll.h>
#include <sys/timerfd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "core/log.h"
#include "net/chunking.h"
#include "net/tcp_server.h"
#include "net/udp_socket.h"

namespace garcia::net {
namespace {

std::uint32_t must_parse(const std::string& text, const char* what) {
  std::optional<std::uint32_t> a = parse_ipv4(text);
  if (!a) {
    throw std::invalid_argument(std::string("endpoint ") + what + " '" + text +
                                "' is not a dotted IPv4 address (e.g. 127.0.0.10)");
  }
  return *a;
}

void epoll_add(int epoll_fd, int fd) {
  epoll_event ev{};
  ev.events = EPOLLIN;
  ev.data.fd = fd;
  ::epoll_ctl(epoll_fd, EPOLL_CTL_ADD, fd, &ev);
}

std::string too_long(std::size_t n) {
  return "message of " + std::to_string(n) + " bytes exceeds the " +
         std::to_string(kMaxMessageBytes) + "-byte limit";
}

// The tap type of one of the pieces format_wire made of `body`.
std::string piece_type(const Body& body, std::size_t pieces) {
  if (pieces <= 1) return qualified_type_name(body);
  if (std::holds_alternative<ControlTar>(body)) return "CONTROL.TARC";
  return std::holds_alternative<QueryPref>(body) ? "Q.PREFC" : "Q.XPREFC";
}

// Several sends of one message's parts as one result: ok only if every part left.
void add_result(SendResult* total, const SendResult& part) {
  if (total->error.empty()) total->error = part.error;
  total->attempts += part.attempts;
  total->bytes += part.bytes;
  total->ok = total->error.empty();
}

}  // namespace

struct Endpoint::Arrival {
  Incoming in;       // what will be delivered
  SimNanos due = 0;  // held until this sim time
  std::string type;  // qualified type, for the tap
};

struct Endpoint::Impl {
  Fd epoll;                        // poll_fd()
  Fd timer;                        // TCP read timeouts
  std::unique_ptr<UdpSocket> udp;  // 0.0.0.0:udp_port
  std::unique_ptr<TcpServer> tcp;  // address:tcp_port
  Reassembler parts;               // TARC / PREFC / XPREFC parts received
  Signer signer;                   // tags what we send (control auth sign / require)
  Verifier verifier;               // judges the tags of what we receive
  Impl(const AuthConfig& auth, const std::string& own) : signer(auth, own), verifier(auth) {}
  // The read-timeout deadline the timer is armed for (nullopt: disarmed), so that a drain
  // with nothing new makes no timer system calls.
  std::optional<TcpServer::Clock::time_point> armed;
};

Endpoint::Endpoint(EndpointConfig config, EndpointServices services)
    : config_(std::move(config)),
      services_(services),
      address_(must_parse(config_.address, "address")),
      broadcast_(must_parse(config_.broadcast_address, "broadcast address")),
      gate_(services.directory ? services.directory->gate() : nullptr),
      faults_(config_.faults),
      impl_(std::make_unique<Impl>(config_.auth, config_.address)) {
  if ((config_.open_udp && config_.udp_port == 0) || (config_.open_tcp && config_.tcp_port == 0)) {
    throw std::invalid_argument("endpoint " + config_.address +
                                ": UDP and TCP ports must be 1..65535 (defaults 8025, 8100)");
  }
  impl_->epoll = Fd(::epoll_create1(EPOLL_CLOEXEC));
  impl_->timer = Fd(::timerfd_create(CLOCK_MONOTONIC, TFD_NONBLOCK | TFD_CLOEXEC));
  if (!impl_->epoll.valid() || !impl_->timer.valid()) {
    throw std::runtime_error(std::string("endpoint: epoll/timerfd: ") + std::strerror(errno));
  }
  epoll_add(impl_->epoll.get(), impl_->timer.get());
  if (config_.open_udp) {
    impl_->udp = std::make_unique<UdpSocket>(config_.udp_port);
    epoll_add(impl_->epoll.get(), impl_->udp->fd());
  }
  if (config_.open_tcp) {
    TcpServer::Options o;
    o.cap = kMaxMessageBytes;
    o.read_timeout = config_.tcp_read_timeout;
    o.max_connections = config_.tcp_max_connections;
    impl_->tcp = std::make_unique<TcpServer>(address_, config_.tcp_port, impl_->epoll.get(), o);
  }
  if (services_.directory) {
    services_.directory->add(address_, config_.open_udp ? config_.udp_port : 0,
                             config_.open_tcp ? config_.tcp_port : 0);
  }
}

Endpoint::~Endpoint() {
  if (services_.directory) {
    services_.directory->remove(address_, config_.open_udp ? config_.udp_port : 0,
                                config_.open_tcp ? config_.tcp_port : 0);
  }
  if (!gate_) return;
  // Whatever in-process senders counted and we never read must not hold the clock.
  if (impl_->udp) {
    while (std::optional<Datagram> d = impl_->udp->receive()) {
      uncount(services_.directory->is_in_process_sender(d->source));
    }
  }
  if (impl_->tcp) {
    for (const TcpMessage& m : impl_->tcp->close_all(TcpServer::Clock::now())) {
      uncount(services_.directory->is_in_process_sender(m.peer));
    }
  }
}

int Endpoint::poll_fd() const {
  return impl_->epoll.get();
}

void Endpoint::uncount(bool counted, int n) {
  if (counted && gate_ && n > 0) gate_->message_handled(n);
}

SimNanos Endpoint::send_time() const {
  return services_.clock ? services_.clock->now() : last_now_;
}

void Endpoint::tap(Verdict v, Transport t, const std::string& src, const std::string& dst,
                   std::size_t bytes, const std::string& type, std::string reason, SimNanos now) {
  if (!services_.tap) return;
  TapRecord r;
  r.sim = now;
  r.at = config_.address;
  r.src = src;
  r.dst = dst;
  r.transport = t;
  r.bytes = bytes;
  r.type = type;
  r.verdict = v;
  r.reason = std::move(reason);
  services_.tap->record(std::move(r));
}

void Endpoint::handle_bytes(std::string_view bytes, std::size_t size, bool truncated, Transport t,
                            std::uint32_t source, bool counted, const std::string& cut,
                            SimNanos now, std::vector<Arrival>* out) {
  const std::string source_text = format_ipv4(source);
  if (t == Transport::kUdp && source == address_) {  // our own broadcast, back from the kernel
    ++stats_.own;
    tap(Verdict::kOwn, t, source_text, config_.address, size,
        parse_message(split_tag(bytes).message, context_).type, {}, now);
    uncount(counted);
    return;
  }
  ParseResult r;
  SplitMessage split;  // the message without its tag (net/auth.h)
  if (!cut.empty()) {
    r.reason = "TCP message cut: " + cut;
    r.type = "?";
  } else if (truncated || size > kMaxMessageBytes) {
    r.reason = "datagram of " + std::to_string(size) + " bytes exceeds the " +
               std::to_string(kMaxMessageBytes) + "-byte limit";
    r.type = "?";
  } else {
    split = split_tag(bytes);
    r = parse_message(split.message, context_);
  }
  if (!r.ok()) {
    bool ignored = r.status == ParseStatus::kIgnoredUnknownType;
    ++(ignored ? stats_.ignored : stats_.rejected);
    tap(ignored ? Verdict::kIgnored : Verdict::kRejected, t, source_text, config_.address, size,
        r.type, r.reason, now);
    uncount(counted);
    return;
  }
  const std::uint32_t sender = *parse_ipv4(r.message.sender);
  if (t == Transport::kUdp && sender == address_) {  // field 1 is us: the thesis ignores it
    ++stats_.own;
    tap(Verdict::kOwn, t, r.message.sender, config_.address, size, r.type, {}, now);
    uncount(counted);
    return;
  }
  if (!authenticate(split, r, sender, t, size, now)) {
    uncount(counted);
    return;
  }
  if (is_control(r.message.body) &&
      !(config_.allow_control.allows(source) && config_.allow_control.allows(sender))) {
    // --allow-hosts: stray CONTROL on a shared network must not STOP or QUIT anyone.
    ++stats_.refused;
    ++stats_.ignored;
    std::string why = "CONTROL from " + source_text + " (field 1 " + r.message.sender +
                      ") outside --allow-hosts " + config_.allow_control.to_string();
    GARCIA_LOG(kWarn, "net") << config_.address << ": ignored " << r.type << ": " << why;
    tap(Verdict::kIgnored, t, r.message.sender, config_.address, size, r.type, std::move(why), now);
    uncount(counted);
    return;
  }
  const int tr = t == Transport::kUdp ? 0 : 1;
  const std::uint64_t seq = seq_[{sender, tr}]++;
  Arrival a;
  a.in.message = std::move(r.message);
  a.in.transport = t;
  a.in.sender = sender;
  a.in.source = source;
  a.in.sequence = seq;
  a.in.bytes = size;
  a.type = std::move(r.type);
  if (t == Transport::kUdp && services_.radio && services_.radio->active()) {
    const RadioLoss loss = services_.radio->link(sender, address_, t, seq, size);
    if (loss != RadioLoss::kNone) {
      ++stats_.lost;
      tap(Verdict::kLost, t, a.in.message.sender, config_.address, size, a.type,
          radio_loss_name(loss), now);
      uncount(counted);
      return;
    }
  }
  apply_faults(std::move(a), counted, now, out);
}

// Fault injection on a received, accepted message: dropped (tapped, gone), duplicated, delayed
// (held until due, not in flight meanwhile), else into `out`.
void Endpoint::apply_faults(Arrival a, bool counted, SimNanos now, std::vector<Arrival>* out) {
  const Transport t = a.in.transport;
  const std::size_t size = a.in.bytes;
  FaultDecision d = faults_.decide(a.in.sender, address_, t, a.in.sequence, now);
  if (d.drop) {
    ++stats_.dropped;
    tap(Verdict::kDropped, t, a.in.message.sender, config_.address, size, a.type, {}, now);
    uncount(counted);
    return;
  }
  if (d.duplicate) {
    ++stats_.duplicated;
    tap(Verdict::kDuplicated, t, a.in.message.sender, config_.address, size, a.type, {}, now);
  }
  if (d.delay > 0) {
    ++stats_.delayed;
    tap(Verdict::kDelayed, t, a.in.message.sender, config_.address, size, a.type,
        "held until sim " + std::to_string(to_seconds(now + d.delay)) + " s", now);
    uncount(counted);  // not in flight while held: the clock must be able to reach its due time
    a.due = now + d.delay;
    if (d.duplicate) {
      auto copy = std::make_unique<Arrival>(a);
      copy->in.duplicate = true;
      held_.push_back(std::move(copy));
    }
    held_.push_back(std::make_unique<Arrival>(std::move(a)));
    return;
  }
  a.in.counted = counted && gate_ != nullptr;
  if (d.duplicate) {
    Arrival copy = a;
    copy.in.duplicate = true;
    copy.in.counted = false;
    out->push_back(std::move(copy));
  }
  out->push_back(std::move(a));
}

bool Endpoint::authenticate(const SplitMessage& split, const ParseResult& r, std::uint32_t sender,
                            Transport t, std::size_t size, SimNanos now) {
  const AuthCheck c = impl_->verifier.check(split, r.message, sender, AuthChannel{t, address_});
  switch (c.outcome) {
    case AuthCheck::Outcome::kVerified:
      ++stats_.auth_verified;
      return true;
    case AuthCheck::Outcome::kNotNeeded:
      return true;
    case AuthCheck::Outcome::kUntagged:
      ++stats_.auth_untagged;
      tap(Verdict::kUntagged, t, r.message.sender, config_.address, size, r.type, {}, now);
      return true;
    case AuthCheck::Outcome::kRefused:
      break;
  }
  ++stats_.auth_refused;
  GARCIA_LOG(kInfo, "net") << config_.address << ": refused " << r.type << ": " << c.reason;
  tap(Verdict::kRefused, t, r.message.sender, config_.address, size, r.type,
      c.code + ": " + c.reason, now);
  return false;
}

std::vector<Incoming> Endpoint::drain(SimNanos now, bool ready) {
  last_now_ = now;
  std::vector<Arrival> arrivals;
  if (!ready) return deliver(arrivals, now);  // nothing readable: only held messages now due
  if (impl_->armed) {
    std::uint64_t expirations = 0;
    while (::read(impl_->timer.get(), &expirations, sizeof expirations) > 0) {
      impl_->armed.reset();  // a one-shot timer that fired is disarmed
    }
  }
  InProcessDirectory* dir = services_.directory;
  if (impl_->udp) {
    while (std::optional<Datagram> d = impl_->udp->receive()) {
      bool counted = gate_ && dir->is_in_process_sender(d->source);
      handle_bytes(d->bytes, d->size, d->truncated, Transport::kUdp, d->source, counted, {}, now,
                   &arrivals);
    }
  }
  if (impl_->tcp) {
    for (TcpMessage& m : impl_->tcp->poll(TcpServer::Clock::now())) {
      bool counted = gate_ && dir->is_in_process_sender(m.peer);
      handle_bytes(m.bytes, m.bytes.size(), false, Transport::kTcp, m.peer, counted, m.error, now,
                   &arrivals);
    }
    arm_timer();
  }
  return deliver(arrivals, now);
}

std::vector<Incoming> Endpoint::receive(std::string_view bytes, std::size_t size, bool truncated,
                                        Transport t, std::uint32_t source, const std::string& cut,
                                        SimNanos now) {
  last_now_ = now;
  std::vector<Arrival> arrivals;
  handle_bytes(bytes, size, truncated, t, source, false, cut, now, &arrivals);
  return deliver(arrivals, now);
}

std::vector<Incoming> Endpoint::deliver(std::vector<Arrival>& arrivals, SimNanos now) {
  // Held messages now due (delivered uncounted: they were un-counted when put on hold).
  for (auto it = held_.begin(); it != held_.end();) {
    if ((*it)->due <= now) {
      arrivals.push_back(std::move(**it));
      it = held_.erase(it);
    } else {
      ++it;
    }
  }
  std::sort(arrivals.begin(), arrivals.end(), [](const Arrival& x, const Arrival& y) {
    const Incoming& a = x.in;
    const Incoming& b = y.in;
    if (a.sender != b.sender) return a.sender < b.sender;
    if (a.transport != b.transport) return a.transport == Transport::kUdp;
    if (a.sequence != b.sequence) return a.sequence < b.sequence;
    return a.duplicate < b.duplicate;
  });
  std::vector<Incoming> out;
  out.reserve(arrivals.size());
  for (Arrival& a : arrivals) {
    a.in.delivered_at = now;
    tap(Verdict::kReceived, a.in.transport, a.in.message.sender, config_.address, a.in.bytes,
        a.type, {}, now);
    if (is_part(a.in.message.body)) {
      // A part: held until its set is complete, then delivered as the whole message in the
      // place of its last part (in the sorted order, so deterministically).
      Reassembler::Outcome o = impl_->parts.add(a.in.message);
      for (const std::string& p : o.problems) {
        GARCIA_LOG(kInfo, "net") << config_.address << ": " << p;
      }
      ++stats_.parts;
      if (!o.whole) {
        uncount(a.in.counted);
        continue;
      }
      ++stats_.reassembled;
      a.in.message = std::move(*o.whole);
    }
    ++stats_.received;
    out.push_back(std::move(a.in));
  }
  return out;
}

void Endpoint::arm_timer() {
  const std::optional<TcpServer::Clock::time_point> d = impl_->tcp->next_deadline();
  if (d == impl_->armed) return;  // already armed for it (or disarmed and nothing to time)
  itimerspec spec{};
  if (d) {
    auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(d->time_since_epoch()).count();
    ns = std::max<std::int64_t>(ns, 1);
    spec.it_value.tv_sec = ns / 1'000'000'000;
    spec.it_value.tv_nsec = ns % 1'000'000'000;
  }
  ::timerfd_settime(impl_->timer.get(), TFD_TIMER_ABSTIME, &spec, nullptr);
  impl_->armed = d;
}

void Endpoint::mark_handled(const Incoming& m) {
  uncount(m.counted);
}

void Endpoint::mark_handled(const std::vector<Incoming>& ms) {
  int n = 0;
  for (const Incoming& m : ms) n += m.counted ? 1 : 0;
  uncount(true, n);
}

std::optional<SimNanos> Endpoint::next_held_due() const {
  std::optional<SimNanos> due;
  for (const auto& a : held_) {
    if (!due || a->due < *due) due = a->due;
  }
  return due;
}

RadioLoss Endpoint::radio_send(std::uint32_t to, Transport t, std::size_t bytes, SimNanos now) {
  const Radio* radio = services_.radio;
  if (radio == nullptr || !radio->active() || !radio->simulated(address_)) return RadioLoss::kNone;
  if (t == Transport::kTcp && !radio->simulated(to)) return RadioLoss::kNone;  // a real radio
  if (!radio_window_.admit(now, bytes, radio->config().capacity_bps)) {
    return RadioLoss::kOverCapacity;
  }
  if (t == Transport::kUdp) return RadioLoss::kNone;  // each receiver judges the rest
  return radio->link(address_, to, t, radio_tcp_seq_[to]++, bytes);
}

SendResult Endpoint::send_udp_bytes(const std::string& bytes, const std::string& type) {
  SendResult r;
  r.bytes = bytes.size();
  const SimNanos now = send_time();
  if (!impl_->udp) {
    r.error = "endpoint " + config_.address + " has no UDP socket (open_udp is false)";
  } else if (bytes.size() > kMaxMessageBytes) {
    r.error = too_long(bytes.size());
  } else if (RadioLoss loss = radio_send(0, Transport::kUdp, bytes.size(), now);
             loss != RadioLoss::kNone) {
    // Lost on the air: the sender cannot tell (no error), nothing reaches a socket.
    ++stats_.lost;
    tap(Verdict::kLost, Transport::kUdp, config_.address, config_.broadcast_address, bytes.size(),
        type, radio_loss_name(loss), now);
    r.ok = true;
    return r;
  } else {
    int k = gate_ ? services_.directory->udp_receivers(config_.udp_port) : 0;
    if (k > 0) gate_->message_sent(k);
    r.error = impl_->udp->send_to(bytes, address_, broadcast_, config_.udp_port);
    if (!r.error.empty()) uncount(true, k);
  }
  r.ok = r.error.empty();
  ++(r.ok ? stats_.sent_udp : stats_.send_failed);
  tap(r.ok ? Verdict::kSent : Verdict::kSendFailed, Transport::kUdp, config_.address,
      config_.broadcast_address, bytes.size(), type, r.error, now);
  return r;
}

SendResult Endpoint::send_tcp_bytes(std::uint32_t to, std::uint16_t port, const std::string& bytes,
                                    const std::string& type) {
  SendResult r;
  r.bytes = bytes.size();
  const SimNanos now = send_time();
  if (bytes.size() > kMaxMessageBytes) {
    r.error = too_long(bytes.size());
  } else if (RadioLoss loss = radio_send(to, Transport::kTcp, bytes.size(), now);
             loss != RadioLoss::kNone) {
    // The connection cannot be made: no SYN reaches the receiver.
    ++stats_.lost;
    r.error = "no connection to " + format_ipv4(to) + ": " + radio_loss_name(loss) + " (radio)";
    tap(Verdict::kLost, Transport::kTcp, config_.address, format_ipv4(to), bytes.size(), type,
        radio_loss_name(loss), now);
    return r;
  } else {
    bool counted = gate_ && services_.directory->has_tcp(to, port);
    if (counted) gate_->message_sent(1);
    // Lockstep: never a wall-clock backoff inside a tick. A refused connect to an in-process
    // endpoint means it is closing; the protocol's own repeats (WHERE / WHAT every query
    // interval of simulated time) are the retry.
    TcpClientOptions client = config_.tcp_client;
    if (gate_ && gate_->options().mode == ClockMode::kLockstep) client.connect_attempts = 1;
    TcpSendOutcome o = tcp_send_one_shot(address_, to, port, bytes, client);
    r.attempts = o.attempts;
    r.error = o.error;
    if (!o.connected) uncount(counted);  // never reached the receiver's accept queue
  }
  r.ok = r.error.empty();
  ++(r.ok ? stats_.sent_tcp : stats_.send_failed);
  tap(r.ok ? Verdict::kSent : Verdict::kSendFailed, Transport::kTcp, config_.address,
      format_ipv4(to), bytes.size(), type, r.error, now);
  return r;
}

std::vector<std::string> Endpoint::pieces_of(const Body& body, const AuthChannel& channel) {
  const bool tagged = impl_->signer.active() && needs_tag(body);
  const std::size_t room = kMaxMessageBytes - (tagged ? impl_->signer.overhead() : 0);
  std::vector<std::string> pieces =
      format_wire(Message{config_.address, body}, config_.format, room);
  if (tagged) {
    for (std::string& p : pieces) p = impl_->signer.sign(p, channel);
  }
  return pieces;
}

SendResult Endpoint::broadcast(const Body& body) {
  const std::vector<std::string> pieces = pieces_of(body, AuthChannel{Transport::kUdp, 0});
  SendResult r;
  for (const std::string& p : pieces) {
    add_result(&r, send_udp_bytes(p, piece_type(body, pieces.size())));
  }
  return r;
}

SendResult Endpoint::send_tcp(const std::string& to, const Body& body) {
  return send_tcp(to, config_.tcp_port, body);
}

SendResult Endpoint::send_tcp(const std::string& to, std::uint16_t port, const Body& body) {
  // A TAR, PREF or XPREF too long for 512 bytes goes as parts, one connection each.
  const std::uint32_t dest = must_parse(to, "TCP destination");
  const std::vector<std::string> pieces = pieces_of(body, AuthChannel{Transport::kTcp, dest});
  SendResult r;
  for (const std::string& p : pieces) {
    add_result(&r, send_tcp_bytes(dest, port, p, piece_type(body, pieces.size())));
  }
  return r;
}

SendResult Endpoint::broadcast_raw(std::string_view bytes) {
  return send_udp_bytes(std::string(bytes), parse_message(split_tag(bytes).message).type);
}

SendResult Endpoint::send_tcp_raw(const std::string& to, std::uint16_t port,
                                  std::string_view bytes) {
  return send_tcp_bytes(must_parse(to, "TCP destination"), port, std::string(bytes),
                        parse_message(split_tag(bytes).message).type);
}

}  // namespace garcia::net
