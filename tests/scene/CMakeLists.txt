yuz_add_test(scene
  SOURCES scene_loader_test.cpp scene_animation_test.cpp
  DEPS yuz::scene)
