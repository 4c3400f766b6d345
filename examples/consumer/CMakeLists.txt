# A user's project: finds the installed hisnet runtime and links it (no GiNaC needed).
cmake_minimum_required(VERSION 3.20)
project(hisnet_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(hisnet REQUIRED)
add_executable(frequency_response ../frequency_response.cpp)
target_link_libraries(frequency_response PRIVATE hisnet::hisnet_models_runtime)
