# One frame through every stage (ProcessFrame), options files, the processing thread.
lookout_add_core_layer(NAME pipeline DEPS alert bridge detect fusion geometry horizon image io nav stereo track util)
