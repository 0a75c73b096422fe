#include "core/bridge/socket_address.h"

#include "core/util/check.h"

#include <cstring>
#include <string>

#include <netdb.h>

namespace lookout {

sockaddr_storage ResolveEndpoint(const Endpoint& e, int socket_type, bool passive,
                                 socklen_t* length) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = socket_type;
  if (passive) hints.ai_flags = AI_PASSIVE;
  addrinfo* found = nullptr;
  const std::string port = std::to_string(e.port);
  const int rc =
      getaddrinfo(e.host.empty() ? nullptr : e.host.c_str(), port.c_str(), &hints, &found);
  LOOKOUT_CHECK(rc == 0) << e.url << ": cannot resolve '" << e.host << "': " << gai_strerror(rc);
  sockaddr_storage address{};
  std::memcpy(&address, found->ai_addr, found->ai_addrlen);
  *length = found->ai_addrlen;
  freeaddrinfo(found);
  return address;
}

}  // namespace lookout
