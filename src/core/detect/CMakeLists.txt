# Salient points on scan lines (Fig. 3-3).
lookout_add_core_layer(NAME detect DEPS util)
# The scan lines vectorise at -O2 with the vectoriser on; -O3 is slower for them (the run split).
set_source_files_properties(salient_points.cc PROPERTIES COMPILE_OPTIONS "-ftree-vectorize")
