# Scoring against the simulator's ground truth.
lookout_add_core_layer(NAME eval DEPS geometry image io pipeline sim util)
