# render: the path tracer (sampler, materials, lights, camera, integrator, tiles).
yuz_add_module(render
  SOURCES distribution.cpp bsdf.cpp lights.cpp environment_map.cpp camera.cpp
    pixel_filter.cpp frame_scene.cpp surface.cpp surface_detail.cpp expression_wrinkles.cpp subsurface.cpp integrator.cpp
    renderer.cpp
  DEPS yuz::accel yuz::core glm::glm TBB::tbb OpenImageIO::OpenImageIO fmt::fmt)
# face/posed_head.h (the input) is header-only; nothing of the rig is linked.
# The per-vertex code (integrator, surface, BSDF, lights) is one translation unit so the
# compiler can inline across it (about a fifth of a path's shading time was calls and the
# stack traffic of glm vectors passed between them). sqrt and friends never set errno here.
set_target_properties(yuz_render PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(integrator.cpp surface.cpp surface_detail.cpp expression_wrinkles.cpp
  subsurface.cpp bsdf.cpp
  lights.cpp PROPERTIES UNITY_GROUP path_vertex)
target_compile_options(yuz_render PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>)
