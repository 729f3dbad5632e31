# A separate VTK project that uses the installed BrickVertex module the way
# the README says: find_package(BrickVertex), link its target.
cmake_minimum_required(VERSION 3.16)
project(BrickVertexConsumer CXX)
find_package(BrickVertex REQUIRED)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE BrickVertex::RenderingBrickVertex)
vtk_module_autoinit(TARGETS consumer MODULES BrickVertex::RenderingBrickVertex)
