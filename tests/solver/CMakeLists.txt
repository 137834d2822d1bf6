codrive_add_test(solver_tests
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/random_ocp_qp.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/dense_qp_reference.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/qp_random_vs_ipopt_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/qp_lqr_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/qp_infeasible_soft_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/qp_warm_start_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/qp_failure_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/qp_allocation_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/qp_mpc_dump_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/ocp_ipm_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sqp_outcome_test.cpp
  LIBS codrive_solver codrive_planning)
# It replaces the global operator new to count allocations: compiled alone, so that the other
# tests' code is not inlined against the replacement.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/qp_allocation_test.cpp PROPERTIES
  SKIP_UNITY_BUILD_INCLUSION ON)
