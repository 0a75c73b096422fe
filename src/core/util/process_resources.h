#pragma once

namespace lookout {

// What this process holds now (Linux /proc/self): for the health log of a long watch, where
// memory, descriptors or threads that grow with time would end it (issue 25, soak).
struct ProcessResources {
  double rss_mib = 0.0;  // resident memory
  int open_fds = 0;
  int threads = 0;
};

// Zeros where /proc cannot be read (another system).
ProcessResources ReadProcessResources();

}  // namespace lookout
