# Camera and rig calibration (ch. 2): DLT, distortion, boards, surveyed points.
lookout_add_core_layer(NAME calib DEPS geometry util)
