# codrive_realtime: the closed loop's components on the wall clock (one thread per rate, absolute
# deadlines, deadline accounting) and the thread-safe link between them.
file(GLOB_RECURSE realtime_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(codrive_realtime STATIC ${realtime_sources})
target_link_libraries(codrive_realtime PUBLIC codrive_loop Threads::Threads)
codrive_export_library(codrive_realtime)
