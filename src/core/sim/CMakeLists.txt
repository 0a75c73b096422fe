# The simulator: scenarios, vessels, sea and sky, renderer, ground truth.
lookout_add_core_layer(NAME sim DEPS geometry io nav util PRIVATE_LINK nlohmann_json::nlohmann_json)
