# Programs around the estimator core: the `malt` command-line tool and the
# libraries it is built from.
find_package(CLI11 REQUIRED)

add_library(malt_paper paper/conditions.cpp)
target_include_directories(malt_paper PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(malt_paper PUBLIC malt)
malt_warnings(malt_paper)

add_library(malt_predict cli/predict.cpp)
target_include_directories(malt_predict PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(malt_predict PUBLIC malt_paper CLI11::CLI11)
malt_warnings(malt_predict)

add_executable(malt_cli cli/main.cpp)
set_target_properties(malt_cli PROPERTIES OUTPUT_NAME malt)
target_link_libraries(malt_cli PRIVATE malt_predict)
malt_warnings(malt_cli)
