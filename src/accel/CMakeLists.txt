# accel: the only code that includes Embree. Plain arrays in, hits out.
yuz_add_module(accel
  SOURCES accel_scene.cpp
  DEPS yuz::core glm::glm embree fmt::fmt)
