// Included before every transcribed listing (-include): the declarations the listings take for
// granted from 2008 headers (<cstring>, <cstdio>, <algorithm>), and the host lookup of
// AppServer's _initializeHostVars pointed at THESIS_BIND: gethostname() names the peer after its
// address and getaddrinfo() of that name resolves to the address, so the program's own hostip
// is the address the test gave it. Interoperability tests only.
#ifndef THESIS_COMPAT_H
#define THESIS_COMPAT_H

#ifdef __cplusplus
#include <algorithm>
#include <cstdio>
#include <cstring>
#endif
#include <netdb.h>
#include <unistd.h>

int thesis_gethostname(char* name, size_t len);  // "appserver-<THESIS_BIND>"
int thesis_getaddrinfo(const char* node, const char* service, const struct addrinfo* hints,
                       struct addrinfo** res);  // resolves THESIS_BIND whatever the node
#define gethostname thesis_gethostname
#define getaddrinfo thesis_getaddrinfo

#endif
