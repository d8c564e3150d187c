# A program that uses the installed rotorad package (cmake --install of a rotorad build):
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=/where/rotorad/is/installed
#   cmake --build build-consumer && ./build-consumer/rotorad_consumer
# tests/CMakeLists.txt builds and runs it against an install inside the build tree (ctest -R package_consumer).
cmake_minimum_required(VERSION 3.20)
project(rotorad_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(rotorad 0.1 REQUIRED)

add_executable(rotorad_consumer main.cpp)
target_link_libraries(rotorad_consumer PRIVATE rotorad::rotorad)
