# A project of its own that uses an installed codrive:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build-consumer && build-consumer/track_info
cmake_minimum_required(VERSION 3.20)
project(codrive_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(codrive 0.1 REQUIRED)

add_executable(track_info track_info.cpp)
# One layer's target brings the layers and libraries below it (codrive::codrive: all of them).
target_link_libraries(track_info PRIVATE codrive::track codrive::model)
