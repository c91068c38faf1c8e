yuz_add_test(render
  SOURCES sampler_test.cpp bsdf_test.cpp lights_test.cpp camera_test.cpp render_test.cpp
    surface_detail_test.cpp expression_wrinkles_test.cpp subsurface_test.cpp lip_lines_render_test.cpp
  DEPS yuz::render)
