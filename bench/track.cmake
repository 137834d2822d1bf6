codrive_add_bench(track_projection
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/track_projection.cpp
  LIBS codrive_track)
