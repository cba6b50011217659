# An outside project: a new body built from playful's parts, driven by the homeokinetic brain.
cmake_minimum_required(VERSION 3.20)
project(my_robot LANGUAGES CXX)

find_package(playful REQUIRED)

add_executable(my_robot main.cpp)
target_link_libraries(my_robot PRIVATE playful::playful)
