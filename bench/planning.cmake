codrive_add_bench(bench_tro SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/planning_tro.cpp LIBS codrive_planning)
codrive_add_bench(bench_mpc SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/planning_mpc.cpp LIBS codrive_loop)
