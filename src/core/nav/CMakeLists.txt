# NMEA 0183 and AIS codec, own-ship state, target sentences out (issue 18).
lookout_add_core_layer(NAME nav DEPS geometry util)
