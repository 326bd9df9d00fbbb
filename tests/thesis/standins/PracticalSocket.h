// Stand-in for the PracticalSocket classes the thesis's listings use (SocketException, TCPSocket,
// TCPServerSocket, UDPSocket), over POSIX sockets, for the interoperability tests only. Several
// peers share one machine on loopback, so the environment says where each instance lives:
//   THESIS_BIND       own address, e.g. 127.0.0.31 (required): TCP listens and connects from it,
//                     UDP datagrams are sent from it
//   THESIS_UDP_PORT   replaces the listing's UDP_PORT (8025) wherever it is used
//   THESIS_TCP_PORT   replaces the listing's TCP_PORT (8100)
//   THESIS_BROADCAST  replaces the listing's BROADCAST_ADD (default 127.255.255.255, which Linux
//                     delivers on lo to every socket bound to 0.0.0.0:<udp port>)
// Like the original, the header brings `using namespace std` (the listings rely on it).
#ifndef PRACTICALSOCKET_STANDIN_H
#define PRACTICALSOCKET_STANDIN_H

#include <exception>
#include <string>

using namespace std;

// What every socket call throws on failure.
class SocketException : public exception {
 public:
  SocketException(const string& message, bool inclSysMsg = false);  // appends strerror if asked
  ~SocketException() throw() {}                                     // C++98 spelling
  const char* what() const throw() { return userMessage.c_str(); }  // the message

 private:
  string userMessage;  // message text
};

// Base of all sockets: owns one descriptor.
class Socket {
 public:
  ~Socket();                      // closes the descriptor
  string getLocalAddress();       // dotted address it is bound to
  unsigned short getLocalPort();  // port it is bound to

 protected:
  Socket(int type, int protocol);  // new socket of this type
  explicit Socket(int sockDesc);   // adopts an accepted descriptor
  int sockDesc;                    // the descriptor

 private:
  Socket(const Socket&);             // not copyable (C++98: declared, never defined)
  Socket& operator=(const Socket&);  // not copyable
};

// A socket with a peer: send/recv.
class CommunicatingSocket : public Socket {
 public:
  void send(const void* buffer, int bufferLen);  // all bytes or throw
  int recv(void* buffer, int bufferLen);         // bytes read, 0 at end of stream
  string getForeignAddress();                    // peer's dotted address
  unsigned short getForeignPort();               // peer's port

 protected:
  CommunicatingSocket(int type, int protocol) : Socket(type, protocol) {}
  explicit CommunicatingSocket(int newConnSD) : Socket(newConnSD) {}
};

// One TCP connection.
class TCPSocket : public CommunicatingSocket {
 public:
  TCPSocket(const string& foreignAddress, unsigned short foreignPort);  // connect from THESIS_BIND

 private:
  friend class TCPServerSocket;
  explicit TCPSocket(int newConnSD) : CommunicatingSocket(newConnSD) {}
};

// A listening TCP socket on THESIS_BIND.
class TCPServerSocket : public Socket {
 public:
  TCPServerSocket(unsigned short localPort, int queueLen = 5);  // listen on THESIS_BIND:port
  TCPSocket* accept();                                          // next connection (caller frees)
};

// UDP: receives on 0.0.0.0:port (broadcasts reach every such socket), sends from THESIS_BIND.
class UDPSocket : public CommunicatingSocket {
 public:
  explicit UDPSocket(unsigned short localPort);  // bind 0.0.0.0:port (SO_REUSEADDR)
  ~UDPSocket();                                  // closes the sending socket too
  void sendTo(const void* buffer, int bufferLen, const string& foreignAddress,
              unsigned short foreignPort);  // the listing's broadcast address is mapped
  int recvFrom(void* buffer, int bufferLen, string& sourceAddress, unsigned short& sourcePort);

 private:
  int sendDesc;  // datagrams go out from THESIS_BIND:ephemeral
};

// The environment's view, shared with the host-lookup stand-in.
const char* thesis_bind_address();              // THESIS_BIND (exits with a message if unset)
unsigned short thesis_port(unsigned short p);   // the listing's port -> the test's port
string thesis_broadcast(const string& listed);  // the listing's broadcast -> the test's

#endif
