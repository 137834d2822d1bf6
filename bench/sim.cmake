# Simulator benchmarks: simulated seconds per wall second of the plant alone.
codrive_add_bench(sim_car_bench SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sim_car.cpp LIBS codrive_sim)
