codrive_add_bench(bench_solver_qp
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/solver_qp.cpp ${CMAKE_SOURCE_DIR}/tests/solver/random_ocp_qp.cpp
  LIBS codrive_solver)
target_include_directories(bench_solver_qp PRIVATE ${CMAKE_SOURCE_DIR}/tests/solver)
codrive_add_bench(bench_solver_mpc_qp
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/solver_mpc_qp.cpp
  LIBS codrive_solver codrive_planning)
