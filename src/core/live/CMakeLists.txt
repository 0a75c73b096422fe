# Live cameras (GStreamer, which only this layer links), pairing, the live recorder.
lookout_add_core_layer(NAME live DEPS geometry io util PRIVATE_LINK PkgConfig::GSTREAMER)
