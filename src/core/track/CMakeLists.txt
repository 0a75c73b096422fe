# Clustering, cluster tracks, ships, Kalman, CPA/TCPA, the tracker (ch. 4.5, 6, 9).
lookout_add_core_layer(NAME track DEPS geometry stereo util)
