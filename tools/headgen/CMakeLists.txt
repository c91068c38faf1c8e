# yuz-headgen: builds data/heads/default from anatomical measurements (see main.cpp).
add_executable(yuz-headgen
  main.cpp head_shape.cpp mouth_chart.cpp mouth_interior.cpp eye_patch.cpp ear_patch.cpp
  hole_zip.cpp skin_builder.cpp
  rig_layout.cpp asset_writer.cpp preview.cpp region_borders.cpp complexion.cpp
  wrinkle_map.cpp)
target_link_libraries(yuz-headgen PRIVATE yuz::core glm::glm fmt::fmt TBB::tbb
  OpenImageIO::OpenImageIO yuz::warnings)
