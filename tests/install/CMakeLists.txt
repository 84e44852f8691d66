# Built by tests/install/check-install.sh against an installed valgus.
cmake_minimum_required(VERSION 3.20)
project(valgus_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(valgus 0.1 CONFIG REQUIRED)
add_executable(consumer_shared consumer.cpp)
target_link_libraries(consumer_shared PRIVATE valgus::valgus)
add_executable(consumer_static consumer.cpp)
target_link_libraries(consumer_static PRIVATE valgus::valgus_static)
