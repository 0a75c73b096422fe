# Channels, smoothing, colour adjustment, rectification (ch. 3, 5, 8).
lookout_add_core_layer(NAME image DEPS geometry util)
