codrive_add_bench(track_projection
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/track_projection.cpp
  LIBS codrive_track)
target_compile_definitions(track_projection PRIVATE
  CODRIVE_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
