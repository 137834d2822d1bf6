codrive_add_test(deploy_tests
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/deploy_components_test.cpp
  LIBS codrive_deploy)

# The stack as processes over DDS on the wall clock: each case runs codrive plant serve and codrive
# drive (car_processes_test.sh) in real time, about a minute each.
if(TARGET codrive_dds)
  foreach(case laps split sigkill stale estop profiles)
    add_test(NAME CarProcesses.${case}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/car_processes_test.sh $<TARGET_FILE:codrive> ${case})
    set_tests_properties(CarProcesses.${case} PROPERTIES TIMEOUT 400 LABELS car_processes
                         ENVIRONMENT "TMPDIR=${CODRIVE_TEST_TMP_ROOT}")
  endforeach()
endif()
