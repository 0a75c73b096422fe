# NMEA 0183 and AIS codec, own-ship state, target sentences out, geodesy (issue 18). GeographicLib
# is linked here only.
lookout_add_core_layer(NAME nav DEPS geometry util PRIVATE_LINK PkgConfig::GEOGRAPHICLIB)
