# Identification benchmarks: the wall time of the bundled identification.
codrive_add_bench(bench_identify SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/identify_bundled.cpp LIBS codrive_identify)
