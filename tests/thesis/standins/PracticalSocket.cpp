// Stand-in PracticalSocket classes over POSIX sockets (see PracticalSocket.h).
#include "PracticalSocket.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

sockaddr_in make_addr(const string& ip, unsigned short port) {
  sockaddr_in a;
  memset(&a, 0, sizeof a);
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  if (inet_pton(AF_INET, ip.c_str(), &a.sin_addr) != 1)
    throw SocketException("not a dotted IPv4 address: " + ip);
  return a;
}

unsigned short env_port(const char* name, unsigned short fallback) {
  const char* v = getenv(name);
  if (!v || !*v) return fallback;
  char* end = nullptr;
  long p = strtol(v, &end, 10);
  if (*end || p < 1 || p > 65535) {
    fprintf(stderr, "PracticalSocket stand-in: %s=%s is not a port\n", name, v);
    exit(2);
  }
  return static_cast<unsigned short>(p);
}

}  // namespace

SocketException::SocketException(const string& message, bool inclSysMsg) : userMessage(message) {
  if (inclSysMsg) {
    userMessage += ": ";
    userMessage += strerror(errno);
  }
}

const char* thesis_bind_address() {
  const char* v = getenv("THESIS_BIND");
  if (!v || !*v) {
    fprintf(stderr, "PracticalSocket stand-in: set THESIS_BIND to this peer's address\n");
    exit(2);
  }
  return v;
}

unsigned short thesis_port(unsigned short p) {
  if (p == 8025) return env_port("THESIS_UDP_PORT", 8025);
  if (p == 8100) return env_port("THESIS_TCP_PORT", 8100);
  return p;
}

string thesis_broadcast(const string& listed) {
  if (listed != "192.168.3.255") return listed;
  const char* v = getenv("THESIS_BROADCAST");
  return v && *v ? v : "127.255.255.255";
}

Socket::Socket(int type, int protocol) : sockDesc(::socket(PF_INET, type, protocol)) {
  if (sockDesc < 0) throw SocketException("Socket creation failed (socket())", true);
}

Socket::Socket(int desc) : sockDesc(desc) {}

Socket::~Socket() {
  ::close(sockDesc);
}

string Socket::getLocalAddress() {
  sockaddr_in a;
  socklen_t len = sizeof a;
  if (getsockname(sockDesc, reinterpret_cast<sockaddr*>(&a), &len) < 0)
    throw SocketException("Fetch of local address failed (getsockname())", true);
  return inet_ntoa(a.sin_addr);
}

unsigned short Socket::getLocalPort() {
  sockaddr_in a;
  socklen_t len = sizeof a;
  if (getsockname(sockDesc, reinterpret_cast<sockaddr*>(&a), &len) < 0)
    throw SocketException("Fetch of local port failed (getsockname())", true);
  return ntohs(a.sin_port);
}

void CommunicatingSocket::send(const void* buffer, int bufferLen) {
  const char* p = static_cast<const char*>(buffer);
  while (bufferLen > 0) {
    ssize_t n = ::send(sockDesc, p, static_cast<size_t>(bufferLen), MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw SocketException("Send failed (send())", true);
    }
    p += n;
    bufferLen -= static_cast<int>(n);
  }
}

int CommunicatingSocket::recv(void* buffer, int bufferLen) {
  for (;;) {
    ssize_t n = ::recv(sockDesc, buffer, static_cast<size_t>(bufferLen), 0);
    if (n >= 0) return static_cast<int>(n);
    if (errno != EINTR) throw SocketException("Received failed (recv())", true);
  }
}

string CommunicatingSocket::getForeignAddress() {
  sockaddr_in a;
  socklen_t len = sizeof a;
  if (getpeername(sockDesc, reinterpret_cast<sockaddr*>(&a), &len) < 0)
    throw SocketException("Fetch of foreign address failed (getpeername())", true);
  return inet_ntoa(a.sin_addr);
}

unsigned short CommunicatingSocket::getForeignPort() {
  sockaddr_in a;
  socklen_t len = sizeof a;
  if (getpeername(sockDesc, reinterpret_cast<sockaddr*>(&a), &len) < 0)
    throw SocketException("Fetch of foreign port failed (getpeername())", true);
  return ntohs(a.sin_port);
}

TCPSocket::TCPSocket(const string& foreignAddress, unsigned short foreignPort)
    : CommunicatingSocket(SOCK_STREAM, IPPROTO_TCP) {
  sockaddr_in local = make_addr(thesis_bind_address(), 0);
  if (::bind(sockDesc, reinterpret_cast<sockaddr*>(&local), sizeof local) < 0)
    throw SocketException("Set of local address failed (bind())", true);
  sockaddr_in dest = make_addr(foreignAddress, thesis_port(foreignPort));
  if (::connect(sockDesc, reinterpret_cast<sockaddr*>(&dest), sizeof dest) < 0)
    throw SocketException("Connect failed (connect())", true);
}

TCPServerSocket::TCPServerSocket(unsigned short localPort, int queueLen)
    : Socket(SOCK_STREAM, IPPROTO_TCP) {
  int one = 1;
  setsockopt(sockDesc, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in local = make_addr(thesis_bind_address(), thesis_port(localPort));
  if (::bind(sockDesc, reinterpret_cast<sockaddr*>(&local), sizeof local) < 0)
    throw SocketException("Set of local address and port failed (bind())", true);
  if (::listen(sockDesc, queueLen) < 0)
    throw SocketException("Set listening socket failed (listen())", true);
}

TCPSocket* TCPServerSocket::accept() {
  for (;;) {
    int d = ::accept(sockDesc, nullptr, nullptr);
    if (d >= 0) return new TCPSocket(d);
    if (errno != EINTR) throw SocketException("Accept failed (accept())", true);
  }
}

UDPSocket::UDPSocket(unsigned short localPort)
    : CommunicatingSocket(SOCK_DGRAM, IPPROTO_UDP), sendDesc(::socket(PF_INET, SOCK_DGRAM, 0)) {
  int one = 1;
  setsockopt(sockDesc, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  setsockopt(sockDesc, SOL_SOCKET, SO_BROADCAST, &one, sizeof one);
  sockaddr_in any;
  memset(&any, 0, sizeof any);
  any.sin_family = AF_INET;
  any.sin_addr.s_addr = htonl(INADDR_ANY);
  any.sin_port = htons(thesis_port(localPort));
  if (::bind(sockDesc, reinterpret_cast<sockaddr*>(&any), sizeof any) < 0)
    throw SocketException("Set of local port failed (bind())", true);
  if (sendDesc < 0) throw SocketException("Socket creation failed (socket())", true);
  setsockopt(sendDesc, SOL_SOCKET, SO_BROADCAST, &one, sizeof one);
  sockaddr_in from = make_addr(thesis_bind_address(), 0);
  if (::bind(sendDesc, reinterpret_cast<sockaddr*>(&from), sizeof from) < 0)
    throw SocketException("Set of local address failed (bind())", true);
}

UDPSocket::~UDPSocket() {
  ::close(sendDesc);
}

void UDPSocket::sendTo(const void* buffer, int bufferLen, const string& foreignAddress,
                       unsigned short foreignPort) {
  sockaddr_in dest = make_addr(thesis_broadcast(foreignAddress), thesis_port(foreignPort));
  if (::sendto(sendDesc, buffer, static_cast<size_t>(bufferLen), 0,
               reinterpret_cast<sockaddr*>(&dest), sizeof dest) != bufferLen)
    throw SocketException("Send failed (sendto())", true);
}

int UDPSocket::recvFrom(void* buffer, int bufferLen, string& sourceAddress,
                        unsigned short& sourcePort) {
  sockaddr_in from;
  socklen_t len = sizeof from;
  ssize_t n;
  do {
    n = ::recvfrom(sockDesc, buffer, static_cast<size_t>(bufferLen), 0,
                   reinterpret_cast<sockaddr*>(&from), &len);
  } while (n < 0 && errno == EINTR);
  if (n < 0) throw SocketException("Receive failed (recvfrom())", true);
  sourceAddress = inet_ntoa(from.sin_addr);
  sourcePort = ntohs(from.sin_port);
  return static_cast<int>(n);
}
