yuz_add_test(image
  SOURCES color_pipeline_test.cpp cryptomatte_test.cpp exr_frame_test.cpp frame_check_test.cpp
    frame_paths_test.cpp movie_test.cpp frame_output_test.cpp
  DEPS yuz::image OpenImageIO::OpenImageIO OpenEXR::OpenEXR nlohmann_json::nlohmann_json
    Threads::Threads)
