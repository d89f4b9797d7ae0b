# A project outside hipbot: it finds the installed package, adds a solver of its own to the
# registry at run time and checks it on hipbot's shared fixtures. See README, "Adding a solver".
cmake_minimum_required(VERSION 3.22)
project(hipbot_custom_solver LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(hipbot 0.1 REQUIRED)
add_executable(custom_solver kernel_sinkhorn.cc main.cc)
target_link_libraries(custom_solver PRIVATE hipbot::solvers)
