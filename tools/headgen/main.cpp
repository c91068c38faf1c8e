// yuz-headgen: builds yuz's default head from anatomical measurements.
//   yuz-headgen --out data/heads/default [--preview /tmp/previews]

#include <cstdio>
#include <filesystem>
#include <string>

#include "asset_writer.h"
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
        if (!out.empty()) write_head_asset(out, skin, rig);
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
                                         {"ear_close", 90, 0, 4, {70, -18, -5}}};
            const PreviewMesh mesh =
                preview_mesh(skin.mesh, measures.eye_center, measures.eyeball_radius);
            for (const auto& v : views) write_preview(mesh, v, preview / (v.name + ".png"));
        }
        std::printf("skin: %zu vertices, %zu triangles\n", skin.mesh.positions.size(),
                    skin.mesh.triangles.size());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "yuz-headgen: %s\n", e.what());
        return 1;
    }
    return 0;
}
