#pragma once
// A posed head: the geometry the renderer draws for one face state. The face rig produces it
// (face/pose.h); the renderer reads it and nothing else of the rig. Everything is in head
// units (millimetres for yuz's heads) in the head's frame: +x the face's own left, +y up, +z out
// of the face.
//
// For a given head the topology of every mesh (vertex count, triangles, triangle materials) is
// the same for every pose, so a renderer may refit its acceleration structure and interpolate
// positions between two poses for motion blur.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace yuz {

// One deformable or rigid triangle mesh of the head.
struct PosedMesh {
    // "face" (the skin), "teeth_upper", "teeth_lower" or "tongue".
    std::string part;
    // In object space; head space is transform * position. Normals are smooth (area-weighted
    // vertex normals), unit length, recomputed after deformation.
    std::vector<glm::vec3> positions, normals;
    // The rest position of every vertex (the same at every pose), where surface detail is
    // drawn; empty for meshes with none.
    std::vector<glm::vec3> reference;
    // How the skin is squeezed against `reference` at each vertex (face/skin_strain.h: c d d^T
    // in rest space), for the expression wrinkles; empty for meshes with no rest position and
    // for heads whose materials draw no wrinkles.
    std::vector<glm::mat3> compression;
    // The share of the material's wrinkle spacing at each vertex (the head's map); empty: 1.
    std::vector<float> wrinkle_spacing;
    // The head's furrow guide at each vertex (Head's skin): its value and weight; empty: none.
    std::vector<glm::vec2> furrow_guide;
    // A linear RGB multiplier of the albedo per vertex (the skin's complexion), interpolated
    // across each triangle; empty: none.
    std::vector<glm::vec3> tint;
    std::vector<glm::uvec3> triangles;             // counter-clockwise seen from outside
    std::vector<std::uint32_t> triangle_material;  // index into PosedHead::materials
    bool rigid = false;         // geometry never changes between poses, only transform
    glm::mat4 transform{1.0f};  // object to head
};

// An exact sphere. Each eye is three: the eyeball, and smaller iris and pupil spheres set
// forward along the line of sight so that each shows as a disc-shaped cap standing slightly
// out of the sphere behind it (face/eye_spheres.h). Draw the union; the outermost surface wins.
struct PosedSphere {
    // "eye_left_eyeball", "eye_left_iris", "eye_left_pupil", and the same for "eye_right_".
    std::string part;
    glm::vec3 center{0.0f};
    float radius = 0;
    std::uint32_t material = 0;  // index into PosedHead::materials
    // A disc the sphere faces (the iris's cap, the eyeball's front): the unit line of sight
    // and the disc's radius, so a pattern can be drawn on it in polar coordinates that turn
    // with the gaze. 0: no disc.
    glm::vec3 axis{0.0f};
    float disc_radius = 0;
};

// The appearance of one part or OBJ material group, in linear values.
struct MaterialParams {
    std::string name;  // e.g. "skin", "lips", "eyebrow", "inner_mouth", "teeth", "tongue",
                       // "eye_sclera", "iris", "pupil"
    glm::vec3 albedo{0.8f};
    float specular = 0.04f;  // normal-incidence reflectance
    float roughness = 0.5f;
    float clearcoat = 0;
    float clearcoat_roughness = 0.05f;
    float wrap = 0;  // soft light wrap approximating subsurface scattering
    // Skin detail drawn on the rest surface (PosedMesh::reference), so it moves with the skin:
    // pores and fine relief bend the shading normal by up to about `pores` radians at a scale
    // of `pore_size` head units; `mottle` varies the albedo by up to that share over patches
    // some 4-14 mm across (for 0.5 mm pores). 0 = a plain surface.
    float pores = 0;
    float pore_size = 0.5f;
    float mottle = 0;
    // Expression wrinkles: where the posed skin is shorter than at rest, furrows about
    // `wrinkle_spacing` head units apart run across the direction it is squeezed in, deepening
    // with the squeeze until their walls bend the normal by up to about `wrinkles` radians at
    // a fifth (20%) shortening; none at rest. 0 = none.
    float wrinkles = 0;
    float wrinkle_spacing = 4.0f;
    // Lip lines: fine furrows across the lips, `lip_line_spacing` head units apart, running
    // from the line between the lips to their border and fanning toward the corners (the
    // hyperbolas about the two corners, `mouth_half_width` either side of `mouth_centre` along
    // x, drawn in the head's x-y plane); they bend the normal by up to about `lip_lines`
    // radians and darken a little in their grooves, and the clear coat lies in wet patches
    // (down to 1 - 2 lip_lines of it between them). `lip_shade` darkens and saturates the
    // albedo by up to that share toward the line between the lips and the corners. 0 = none.
    float lip_lines = 0;
    float lip_line_spacing = 0.7f;
    float lip_shade = 0;
    glm::vec3 mouth_centre{0.0f};
    float mouth_half_width = 25.0f;
    // An iris drawn on a sphere's disc (PosedSphere::axis): radial fibres, a paler, warmer
    // collarette round the pupil and a dark limbal ring at the edge, varying the albedo by up
    // to this share. 0 = one flat colour.
    float iris_pattern = 0;
    // The white of the eye on the eyeball's disc: pinker toward the corners, with fine red
    // vessels there, up to this share of the albedo. 0 = one flat colour.
    float sclera_veins = 0;
    // Mean free path of light under the surface per channel (head units): light entering
    // leaves up to a few of these away, red furthest, as in skin. Zero: a plain surface.
    glm::vec3 subsurface_radius{0.0f};
};

// Hair strands of one kind (eyebrows, eyelashes), grown on the skin and posed with it: every
// strand is a polyline of the same number of control points, each with its radius.
struct PosedCurves {
    std::string part;            // "eyebrows" or "eyelashes"
    std::uint32_t material = 0;  // index into PosedHead::materials
    std::uint32_t points_per_strand = 0;
    std::vector<glm::vec4> points;  // head space xyz and radius w, strand after strand
};

struct PosedHead {
    std::vector<PosedMesh> meshes;
    std::vector<PosedSphere> spheres;
    std::vector<PosedCurves> curves;
    std::vector<MaterialParams> materials;
};

}  // namespace yuz
