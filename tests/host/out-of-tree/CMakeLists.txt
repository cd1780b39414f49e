# A module built outside the planner's tree, against the installed SDK only: what a plugin
# author does. Built by the out_of_tree_module test.
cmake_minimum_required(VERSION 3.20)
project(HelloModule LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(PlannerSDK 0.1 REQUIRED)
planner_add_module(hello SOURCES hello_module.cpp)
