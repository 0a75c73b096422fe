# SSD matching, reverse check, sub-pixel refinement (ch. 3, 4).
lookout_add_core_layer(NAME stereo DEPS detect util)
# The SSD search is the measurement's inner loop: let the compiler vectorise it.
set_source_files_properties(ssd_matcher.cc PROPERTIES COMPILE_OPTIONS "-O3")
