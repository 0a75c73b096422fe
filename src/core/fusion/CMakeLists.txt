# AIS fusion (issue 18 item 8): AIS contacts in the world frame with CPA/TCPA, each camera target
# paired with at most one of them, the camera-minus-AIS residuals.
lookout_add_core_layer(NAME fusion DEPS geometry nav track util)
