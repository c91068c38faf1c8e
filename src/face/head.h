#pragma once
// A head: the rest geometry and the rig of chapter 4, as loaded from a head folder
// (face/head_loader.h) and prepared once for posing (face/pose.h). Immutable after loading.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/file_loc.h"
#include "face/hair.h"
#include "face/muscle.h"
#include "face/posed_head.h"
#include "face/region_tag.h"
#include "face/side.h"
#include "face/teeth.h"
#include "state/face_state.h"

namespace yuz {

// The skin: a triangle mesh with per-triangle material and per-vertex rig attributes.
struct SkinMesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::uvec3> triangles;
    std::vector<std::uint32_t> triangle_material;  // index into Head::materials
    std::vector<RegionTag> tags;
    std::vector<float> jaw_weights;  // share of the jaw angle (0..1)
    // Eyelid membership: -1 none, else an index into Head::eyelids; and the share of its turn.
    std::vector<std::int32_t> lid;
    std::vector<float> lid_weights;
    // Complexion: a linear RGB multiplier of the albedo per vertex, smooth over the face
    // (redder cheeks, a darker beard area); empty for an even skin.
    std::vector<glm::vec3> complexion;
    // How deeply the skin creases where it is squeezed (0..1, the wrinkle map); empty: fully
    // everywhere.
    std::vector<float> wrinkle;
    // The share of the material's wrinkle spacing the furrows are drawn at (over 0, at most 1:
    // finer lines where the skin is thin); empty: the material's everywhere.
    std::vector<float> wrinkle_spacing;
    // The furrows' course where anatomy sets it (skin_attributes.h): per vertex the guide's
    // value, whose level sets the furrows follow, and its weight; empty: none.
    std::vector<glm::vec2> furrow_guide;
};

struct Jaw {
    glm::vec3 pivot{0.0f};
    glm::vec3 axis{1.0f, 0.0f, 0.0f};  // unit; positive jaw degrees open the mouth
    float max_degrees = 30;
};

struct Eye {
    Side side = Side::Left;
    glm::vec3 center{0.0f};
    float eyeball_radius = 12;
    float iris_diameter = 11.8f;                           // head units
    float pupil_diameter = 3.5f;                           // head units
    float cornea_radius = 0;                               // 0 = none
    float yaw_limit = 35, up_limit = 20, down_limit = 25;  // degrees
    // Angle kappa: the eye's optical axis, through the iris's centre, is turned this many
    // degrees temporally (away from the nose) from its line of sight, as a real eye's is by
    // about 5, so that looking straight ahead it shows a little more white towards the nose.
    float kappa_degrees = 0;
};

struct Eyelid {
    Side side = Side::Left;
    glm::vec3 pivot{0.0f};
    glm::vec3 axis{1.0f, 0.0f, 0.0f};  // unit; positive turns the lid down
    float closed_degrees = 38;
};

struct TongueRig {
    glm::vec3 origin{0.0f};  // where the tongue's coordinate origin sits in the head
    float scale = 1;         // head units per tongue unit
    TongueShape rest;
};

struct Head {
    std::string name;
    std::filesystem::path folder;
    float units_per_mm = 1;
    MuscleFormula formula = MuscleFormula::ParkeWaters1996;

    SkinMesh skin;
    std::vector<Muscle> muscles;
    std::optional<Jaw> jaw;
    std::vector<Eye> eyes;
    std::vector<Eyelid> eyelids;
    std::optional<TeethParams> teeth;
    std::optional<TongueRig> tongue;
    // [mouth] stomion: the middle of the line between the lips at rest, where a camera or a
    // check aims at the mouth (head units).
    std::optional<glm::vec3> stomion;
    std::vector<MaterialParams> materials;
    HairGroom groom;

    // Prepared once (prepare_head): each muscle's nodes and their displacement for a unit
    // contraction, and the rest teeth. Posing only sums and rotates.
    struct MuscleInfluence {
        std::vector<std::uint32_t> vertices;
        std::vector<glm::vec3> displacements;
    };
    std::vector<MuscleInfluence> influences;  // parallel to muscles
    std::vector<std::uint32_t> jaw_vertices;  // moved by the jaw (Table 4.1), weight > 0
    std::vector<std::uint32_t> lid_vertices;  // EYEBLINK vertices with a lid and weight > 0
    // Skin vertices that lie over an eyeball at rest (within a few units of its surface) and
    // that some muscle moves: posing keeps each about as far from the eye's centre as at rest,
    // and never inside the eyeball, so lids the muscles pull slide over the eyeball instead of
    // sinking into it.
    struct EyeShellVertex {
        std::uint32_t vertex;
        std::uint32_t eye;  // index into eyes
        float rest_distance;
        float hold;  // how much of a pull towards the eye's centre is undone: 1 next to it
    };
    std::vector<EyeShellVertex> eye_shell;
    TeethMeshes rest_teeth;
    std::vector<HairBinding> hair;  // the groom grown on the rest skin

    // Index of a material by name, if any.
    std::optional<std::uint32_t> material_index(const std::string& wanted) const;
    // Index of a muscle by name, if any.
    std::optional<std::size_t> muscle_index(const std::string& wanted) const;
};

// Fills the prepared fields from the rest geometry and rig; checks the rig for consistency.
void prepare_head(Head& head);

}  // namespace yuz
