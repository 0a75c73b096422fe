# The bridge network (issue 18): navigation inputs and NMEA outputs by URL (UDP, TCP, serial,
# gpsd through libgps, which only this layer links, files), and Lookout's targets and alerts
# as sentences.
lookout_add_core_layer(NAME bridge DEPS alert fusion nav track util
  PRIVATE_LINK PkgConfig::LIBGPS Threads::Threads)
