codrive_add_test(study_tests
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/study_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/identified_plants_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/ladder_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/corner_design_test.cpp
  LIBS codrive_study codrive_identify)
target_compile_definitions(study_tests PRIVATE CODRIVE_STUDY_YAML="${PROJECT_SOURCE_DIR}/config/study.yaml")
