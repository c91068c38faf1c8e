#include "face/default_materials.h"

namespace yuz {

std::optional<MaterialParams> default_material(std::string_view name) {
    MaterialParams m;
    m.name = std::string(name);
    if (name == "skin") {
        m.albedo = {0.60f, 0.42f, 0.34f};
        m.specular = 0.03f;
        m.roughness = 0.45f;
        m.wrap = 0.3f;
    } else if (name == "lips") {
        // A little darker and less saturated than a pink, wet.
        m.albedo = {0.44f, 0.23f, 0.21f};
        m.specular = 0.03f;
        m.roughness = 0.35f;
        m.clearcoat = 0.35f;
        m.wrap = 0.3f;
    } else if (name == "nostril") {
        // The nostrils' recess stands for a deep cavity: dark, shadowed skin.
        m.albedo = {0.16f, 0.10f, 0.08f};
        m.specular = 0.02f;
        m.roughness = 0.6f;
        m.wrap = 0.2f;
    } else if (name == "eyebrow") {
        m.albedo = {0.06f, 0.04f, 0.03f};
        m.specular = 0.04f;
        m.roughness = 0.6f;
    } else if (name == "eyebrow_hair" || name == "eyelash" || name == "scalp_hair") {
        // Dark brown hair: little diffuse light gets out of a pigmented fibre; the cuticle
        // gives a soft sheen.
        m.albedo = name == "eyelash" ? glm::vec3(0.015f, 0.011f, 0.009f)
                                     : glm::vec3(0.035f, 0.024f, 0.017f);
        m.specular = 0.045f;
        m.roughness = 0.35f;
    } else if (name == "inner_mouth") {
        m.albedo = {0.35f, 0.08f, 0.08f};
        m.specular = 0.03f;
        m.roughness = 0.3f;
        m.wrap = 0.3f;
    } else if (name == "teeth") {
        // Ivory enamel (index about 1.6) under a film of saliva.
        m.albedo = {0.80f, 0.73f, 0.57f};
        m.specular = 0.05f;
        m.roughness = 0.15f;
        m.clearcoat = 0.5f;
        m.wrap = 0.3f;
    } else if (name == "gums") {
        // Pink, wet attached gingiva.
        m.albedo = {0.58f, 0.26f, 0.25f};
        m.specular = 0.03f;
        m.roughness = 0.35f;
        m.clearcoat = 0.4f;
        m.wrap = 0.35f;
    } else if (name == "tongue") {
        m.albedo = {0.55f, 0.18f, 0.17f};
        m.specular = 0.03f;
        m.roughness = 0.3f;
        m.clearcoat = 0.5f;
        m.wrap = 0.3f;
    } else if (name == "eye_sclera") {
        m.albedo = {0.75f, 0.72f, 0.68f};
        m.roughness = 0.3f;
        m.clearcoat = 1.0f;
        m.sclera_veins = 0.4f;
    } else if (name == "iris") {
        m.albedo = {0.20f, 0.10f, 0.05f};
        m.roughness = 0.4f;
        m.clearcoat = 1.0f;
        m.iris_pattern = 0.7f;
    } else if (name == "pupil") {
        m.albedo = {0.01f, 0.01f, 0.01f};
        m.roughness = 0.4f;
        m.clearcoat = 1.0f;
    } else if (name == "cornea") {
        m.albedo = {0.0f, 0.0f, 0.0f};
        m.specular = 0.025f;
        m.roughness = 0.02f;
    } else {
        return std::nullopt;
    }
    return m;
}

}  // namespace yuz
