# sim/: the DEM simulator of the paper's penetration experiments.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)

add_library(malt_sim_engine
  engine/particles.cpp engine/effects.cpp engine/neighbor_list.cpp engine/world.cpp
  geometry/intruder_surface.cpp)
target_include_directories(malt_sim_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(malt_sim_engine PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_options(malt_sim_engine PRIVATE -O3)
malt_warnings(malt_sim_engine)
