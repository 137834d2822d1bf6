# Generator of the bundled tracks in data/tracks (run by hand; its output is committed).
add_executable(codrive_trackgen main.cpp curvature_profile.cpp)
target_link_libraries(codrive_trackgen PRIVATE codrive_track)
