// yuz-headgen: builds yuz's default head from anatomical measurements.
//   yuz-headgen --out data/heads/default [--preview /tmp/previews]

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "asset_writer.h"
#include "complexion.h"
#include "wrinkle_map.h"
#include "head_shape.h"
#include "preview.h"
#include "rig_layout.h"
#include "skin_builder.h"

int main(int argc, char** argv) {
    using namespace yuz::headgen;
    std::filesystem::path out, preview;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--out" && i + 1 < argc)
            out = argv[++i];
        else if (a == "--preview" && i + 1 < argc)
            preview = argv[++i];
        else {
            std::fprintf(stderr, "usage: yuz-headgen [--out DIR] [--preview DIR]\n");
            return 2;
        }
    }
    if (out.empty() && preview.empty()) {
        std::fprintf(stderr, "usage: yuz-headgen [--out DIR] [--preview DIR]\n");
        return 2;
    }
    try {
        const HeadMeasures measures;
        const HeadShape shape(measures);
        const SkinBuild skin = build_skin(shape, SkinResolution{});
        const RigLayout rig = layout_rig(shape, skin);
        if (!out.empty())
            write_head_asset(out, skin, rig, skin_complexion(shape, skin.mesh),
                             skin_wrinkle_map(shape, skin.mesh));
        if (!preview.empty()) {
            std::filesystem::create_directories(preview);
            const PreviewView views[] = {{"front", 0, 0, 1, {0, -40, 40}},
                                         {"three_quarter", 35, 0, 1, {0, -40, 40}},
                                         {"profile", 90, 0, 1, {0, -40, 40}},
                                         {"back", 180, 0, 1, {0, -40, 40}},
                                         {"face_close", 0, 0, 2.4, {0, -30, 80}},
                                         {"face_close_34", 35, 0, 2.4, {0, -30, 80}},
                                         {"mouth_close", 20, 10, 5, {0, -70, 85}},
                                         {"eye_close", 15, 0, 7, {31.5, 0, 80}},
                                         {"ear_close", 90, 0, 4, {70, -18, -5}},
                                         {"eye_medial", -25, 10, 10, {22, 3, 85}}};
            const PreviewMesh mesh =
                preview_mesh(skin.mesh, measures.eye_center, measures.eyeball_radius);
            for (const auto& v : views) write_preview(mesh, v, preview / (v.name + ".png"));
            // Both lids closed, as the rig closes them: about the eye's x axis by their weight.
            PreviewMesh blink = mesh;
            for (std::size_t v = 0; v < skin.mesh.positions.size(); ++v) {
                const double w = skin.mesh.info[v].lid_weight;
                if (w <= 0) continue;
                const glm::dvec3 c{
                    skin.mesh.positions[v].x > 0 ? measures.eye_center.x : -measures.eye_center.x,
                    measures.eye_center.y, measures.eye_center.z};
                const double a = w * skin.lid_closed_degrees * M_PI / 180;
                const glm::dvec3 d = skin.mesh.positions[v] - c;
                blink.positions[v] = c + glm::dvec3{d.x, d.y * std::cos(a) - d.z * std::sin(a),
                                                    d.y * std::sin(a) + d.z * std::cos(a)};
            }
            write_preview(blink, {"blink_close", 15, 0, 7, {31.5, 0, 80}},
                          preview / "blink_close.png");
            write_preview(blink, {"blink_face", 0, 0, 2.4, {0, -30, 80}},
                          preview / "blink_face.png");
            write_preview(blink, {"blink_medial", -30, 0, 9, {26, 2, 84}},
                          preview / "blink_medial.png");
        }
        std::printf("skin: %zu vertices, %zu triangles\n", skin.mesh.positions.size(),
                    skin.mesh.triangles.size());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "yuz-headgen: %s\n", e.what());
        return 1;
    }
    return 0;
}
