# Checks on the default head asset (data/heads/default) and its generator (tools/headgen).
yuz_add_test(heads
  SOURCES head_files.cpp default_head.cpp skin_rays.cpp skin_topology_test.cpp symmetry_test.cpp
    self_intersection_test.cpp regenerate_test.cpp rig_on_default_head_test.cpp
    letter_postures_test.cpp expressions_on_default_head_test.cpp expression_strain_test.cpp face_features_test.cpp
    closed_eye_test.cpp complexion_on_default_head_test.cpp ear_test.cpp
    front_view_test.cpp eye_white_test.cpp
    mouth_view.cpp mouth_view_test.cpp
    nose_brow_test.cpp lip_line_test.cpp midface_test.cpp profile_test.cpp tongue_shape_test.cpp tongue_in_mouth_test.cpp
  DEPS yuz::face yuz::database yuz::timeline tomlplusplus::tomlplusplus glm::glm)
target_compile_definitions(test_heads PRIVATE YUZ_HEADGEN="$<TARGET_FILE:yuz-headgen>")
add_dependencies(test_heads yuz-headgen)
