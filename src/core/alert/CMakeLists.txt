# Alert conditions and the bridge alert state machine (IMO MSC.302(87)), driven by frame time.
lookout_add_core_layer(NAME alert DEPS fusion nav track util)
