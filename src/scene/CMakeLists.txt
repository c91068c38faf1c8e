# scene: scene files -> SceneDesc (scenes/README.md), and a scene's animation timeline.
yuz_add_module(scene
  SOURCES scene_loader.cpp scene_animation.cpp
  DEPS yuz::core yuz::script yuz::database yuz::speech yuz::timeline tomlplusplus::tomlplusplus fmt::fmt)
