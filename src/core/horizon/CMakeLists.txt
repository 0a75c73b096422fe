# Own-ship motion (ch. 7): sea-sky line, roll and pitch, hull points.
lookout_add_core_layer(NAME horizon DEPS geometry image io util)
