# render: the path tracer (sampler, materials, lights, camera, integrator, tiles).
yuz_add_module(render
  SOURCES sampler.cpp distribution.cpp bsdf.cpp lights.cpp environment_map.cpp camera.cpp
    pixel_filter.cpp frame_scene.cpp surface.cpp integrator.cpp renderer.cpp
  DEPS yuz::accel yuz::core glm::glm TBB::tbb OpenImageIO::OpenImageIO fmt::fmt)
# face/posed_head.h (the input) is header-only; nothing of the rig is linked.
