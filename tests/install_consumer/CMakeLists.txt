# A program of its own that uses an installed SceneSeer: find_package(SceneSeer) and
# SceneSeer::kb, nothing from the source or build tree. Configured and built by
# install_test.sh against a temporary prefix.
cmake_minimum_required(VERSION 3.25)
project(sceneseer_install_consumer LANGUAGES CXX)

find_package(SceneSeer 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE SceneSeer::kb)
target_compile_definitions(consumer PRIVATE CONSUMER_DATA_DIR="${SceneSeer_DATA_DIR}")
