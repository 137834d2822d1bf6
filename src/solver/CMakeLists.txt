# Numerical solvers: OCP structures, QP solver, SQP, Ipopt back end. Every .cpp below this folder
# belongs to the one library, so new sub-folders need no change here.
file(GLOB_RECURSE solver_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(codrive_solver STATIC ${solver_sources})
codrive_export_library(codrive_solver)
target_link_libraries(codrive_solver PUBLIC codrive_core Eigen3::Eigen PkgConfig::IPOPT)
