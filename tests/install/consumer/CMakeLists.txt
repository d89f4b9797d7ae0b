# A project outside hipbot that finds the installed package and links hipbot::solvers.
cmake_minimum_required(VERSION 3.22)
project(hipbot_consumer LANGUAGES CXX)
find_package(hipbot 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE hipbot::solvers)
