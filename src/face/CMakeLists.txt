# face: the rig of thesis chapter 4 (muscles, jaw, lids, eyes, teeth, tongue) and head loading.
yuz_add_module(face
  SOURCES
    region_tag.cpp muscle.cpp teeth.cpp tongue.cpp eye_spheres.cpp mesh_normals.cpp
    loop_subdivision.cpp skin_strain.cpp toml_reader.cpp classic_files.cpp obj_skin.cpp skin_attributes.cpp
    default_materials.cpp hair.cpp groom.cpp groom_eyebrows.cpp groom_eyelashes.cpp groom_scalp.cpp head.cpp
    head_loader.cpp pose.cpp posed_obj.cpp
  DEPS yuz::core yuz::state yuz::database glm::glm fmt::fmt tomlplusplus::tomlplusplus
    tinyobjloader::tinyobjloader)
