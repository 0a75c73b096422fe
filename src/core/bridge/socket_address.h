#pragma once

#include "core/bridge/endpoint.h"

#include <sys/socket.h>

namespace lookout {

// The IPv4 socket address of an endpoint's host and port (any address when the host is empty
// and `passive`). Throws lookout::Error naming the URL when the host does not resolve.
sockaddr_storage ResolveEndpoint(const Endpoint& endpoint, int socket_type, bool passive,
                                 socklen_t* length);

}  // namespace lookout
