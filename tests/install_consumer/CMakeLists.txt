# A project of its own that uses an installed SERENE (scripts/test-install.sh
# builds it against a prefix from cmake --install; docs/install.md).
cmake_minimum_required(VERSION 3.18)
project(serene_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(serene 0.1 REQUIRED)
add_executable(serene_consumer main.cpp)
target_link_libraries(serene_consumer PRIVATE serene::algorithms)
