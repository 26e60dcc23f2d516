cmake_minimum_required(VERSION 3.25)
project(super_twisting_plugin LANGUAGES CXX)
find_package(ctrlbench 0.2 REQUIRED)
ctrlbench_add_controller_plugin(super_twisting super_twisting.cpp)
