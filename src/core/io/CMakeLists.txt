# Recordings (Matroska through libav, which only this layer links), frame sources, truth.
lookout_add_core_layer(NAME io DEPS geometry util
  PRIVATE_LINK nlohmann_json::nlohmann_json PkgConfig::LIBAV)
