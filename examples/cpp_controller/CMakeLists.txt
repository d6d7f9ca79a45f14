# A controller plug-in built apart from mmbench, against its installed package:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<mmbench's prefix> && cmake --build build
cmake_minimum_required(VERSION 3.22)
project(task_pd LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(mmbench REQUIRED)
add_library(task_pd MODULE task_pd.cc)
target_link_libraries(task_pd PRIVATE mmbench::core)
