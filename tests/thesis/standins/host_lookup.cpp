// Host lookup stand-ins (see thesis_compat.h). Built without thesis_compat.h, so the real
// getaddrinfo is called here.
#include <netdb.h>

#include <cstdio>
#include <cstring>

#include "PracticalSocket.h"

int thesis_gethostname(char* name, size_t len) {
  snprintf(name, len, "appserver-%s", thesis_bind_address());
  return 0;
}

int thesis_getaddrinfo(const char*, const char* service, const struct addrinfo* hints,
                       struct addrinfo** res) {
  struct addrinfo h;
  memset(&h, 0, sizeof h);
  if (hints) h = *hints;
  h.ai_flags |= AI_NUMERICHOST;
  return getaddrinfo(thesis_bind_address(), service, &h, res);
}
