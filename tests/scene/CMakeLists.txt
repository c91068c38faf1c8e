yuz_add_test(scene
  SOURCES scene_loader_test.cpp scene_animation_test.cpp speech_scene_test.cpp
  DEPS yuz::scene)
