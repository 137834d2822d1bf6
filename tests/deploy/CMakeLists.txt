codrive_add_test(deploy_tests
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/deploy_components_test.cpp
  LIBS codrive_deploy)
