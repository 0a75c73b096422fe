# Camera model, rig, frames, the Earth, triangulation, error model (ch. 2, 4).
lookout_add_core_layer(NAME geometry DEPS util)
