cmake_minimum_required(VERSION 3.25)
# Standalone include check: cmake -DSOURCE_DIR=<repository> -P cmake/check_layers.cmake
include("${CMAKE_CURRENT_LIST_DIR}/layer_rules.cmake")
include("${CMAKE_CURRENT_LIST_DIR}/layers.cmake")
morphox_check_layers("${SOURCE_DIR}")
message(STATUS "morphox: every include follows the layer order")
