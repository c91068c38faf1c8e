# app: the `yuz` command line. One file per subcommand.
add_executable(yuz
  main.cpp
  cmd_pose.cpp
  cmd_bench.cpp
  cmd_timeline.cpp
  cmd_check.cpp
  cmd_render.cpp
  cmd_farm.cpp
  render_options.cpp)
target_link_libraries(yuz PRIVATE yuz::core CLI11::CLI11 fmt::fmt yuz::warnings)
target_link_libraries(yuz PRIVATE yuz::face yuz::database)
target_link_libraries(yuz PRIVATE yuz::scene nlohmann_json::nlohmann_json)
target_link_libraries(yuz PRIVATE yuz::render yuz::image TBB::tbb tinyobjloader::tinyobjloader)
target_link_libraries(yuz PRIVATE yuz::schedule)
target_include_directories(yuz PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(yuz PRIVATE YUZ_VERSION="${PROJECT_VERSION}")
# The executable is build/yuz, as the README promises.
set_target_properties(yuz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
