# An outside project: a new experiment built against the installed playful package.
#   cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=<playful's install prefix>
#   cmake --build build
cmake_minimum_required(VERSION 3.20)
project(my_robot LANGUAGES CXX)

# finds playful and its dependencies (ODE, Eigen, libpng, ...)
find_package(playful REQUIRED)

add_executable(my_robot main.cpp)
# playful::playful brings the headers, the four layers and C++20
target_link_libraries(my_robot PRIVATE playful::playful)
