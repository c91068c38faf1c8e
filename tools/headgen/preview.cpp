#include "preview.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <glm/geometric.hpp>

namespace yuz::headgen {

namespace {

glm::dvec3 part_colour(Part p) {
    switch (p) {
        case Part::Skin:
            return {0.80, 0.62, 0.52};
        case Part::Lips:
            return {0.72, 0.40, 0.38};
        case Part::Eyebrow:
            return {0.25, 0.18, 0.13};
        case Part::Nostril:
            return {0.35, 0.20, 0.18};
        case Part::InnerMouth:
            return {0.30, 0.08, 0.08};
        case Part::Caruncle:
            return {0.75, 0.42, 0.40};
        case Part::Ear:
            return {0.82, 0.60, 0.52};
    }
    return {1, 0, 1};
}

}  // namespace

PreviewMesh preview_mesh(const SkinMesh& skin, const glm::dvec3& left_eye_center,
                         double eyeball_radius) {
    PreviewMesh p{skin.positions, skin.triangles, {}};
    for (Part part : skin.parts) p.colours.push_back(part_colour(part));
    for (int side = 0; side < 2; ++side) {
        const glm::dvec3 c{side == 0 ? left_eye_center.x : -left_eye_center.x, left_eye_center.y,
                           left_eye_center.z};
        const int rings = 48, segs = 64;
        const auto base = static_cast<std::uint32_t>(p.positions.size());
        for (int i = 0; i <= rings; ++i)
            for (int j = 0; j < segs; ++j) {
                const double th = M_PI * i / rings, ph = 2 * M_PI * j / segs;
                // pole of the sphere along +z (the gaze)
                p.positions.push_back(c + eyeball_radius * glm::dvec3{std::sin(th) * std::cos(ph),
                                                                      std::sin(th) * std::sin(ph),
                                                                      std::cos(th)});
            }
        for (int i = 0; i < rings; ++i)
            for (int j = 0; j < segs; ++j) {
                const std::uint32_t a = base + static_cast<std::uint32_t>(i * segs + j);
                const std::uint32_t b =
                    base + static_cast<std::uint32_t>(i * segs + (j + 1) % segs);
                const double th = M_PI * (i + 0.5) / rings;
                const double r = eyeball_radius * std::sin(th);
                const glm::dvec3 col = r < 1.75  ? glm::dvec3{0.02, 0.02, 0.02}
                                       : r < 5.9 ? glm::dvec3{0.30, 0.17, 0.08}
                                                 : glm::dvec3{0.85, 0.82, 0.78};
                p.triangles.push_back({a, a + segs, b + segs});
                p.triangles.push_back({a, b + segs, b});
                p.colours.push_back(col);
                p.colours.push_back(col);
            }
    }
    return p;
}

void write_preview(const PreviewMesh& mesh, const PreviewView& view,
                   const std::filesystem::path& png, int width, int height) {
    const double yaw = view.yaw_degrees * M_PI / 180, pitch = view.pitch_degrees * M_PI / 180;
    // Camera basis: the head turns by yaw, the camera looks down -z after the turn.
    const auto to_cam = [&](glm::dvec3 p) {
        p -= view.target;
        const double x = p.x * std::cos(yaw) - p.z * std::sin(yaw);
        const double z = p.x * std::sin(yaw) + p.z * std::cos(yaw);
        const double y = p.y * std::cos(pitch) + z * std::sin(pitch);
        const double z2 = -p.y * std::sin(pitch) + z * std::cos(pitch);
        return glm::dvec3{x, y, z2};
    };
    std::vector<glm::dvec3> normals(mesh.positions.size(), glm::dvec3(0));
    for (const auto& t : mesh.triangles) {
        const glm::dvec3 n = glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                        mesh.positions[t[2]] - mesh.positions[t[0]]);
        for (int k = 0; k < 3; ++k) normals[t[k]] += n;
    }
    for (auto& n : normals) n = glm::length(n) > 0 ? glm::normalize(n) : glm::dvec3(0, 0, 1);

    const double scale = std::min(width, height) / 300.0 * view.zoom;  // pixels per mm
    std::vector<float> depth(static_cast<std::size_t>(width * height), -1e30f);
    std::vector<float> rgb(static_cast<std::size_t>(width * height * 3), 0.0f);
    for (std::size_t i = 0; i < rgb.size(); i += 3)
        rgb[i] = 0.18f, rgb[i + 1] = 0.2f, rgb[i + 2] = 0.23f;
    const glm::dvec3 key = glm::normalize(glm::dvec3{-0.5, 0.6, 0.8});
    const glm::dvec3 fill = glm::normalize(glm::dvec3{0.7, 0.0, 0.5});
    for (std::size_t ti = 0; ti < mesh.triangles.size(); ++ti) {
        const auto& t = mesh.triangles[ti];
        glm::dvec3 c[3], n[3];
        for (int k = 0; k < 3; ++k) {
            c[k] = to_cam(mesh.positions[t[k]]);
            c[k].x = width * 0.5 + c[k].x * scale;
            c[k].y = height * 0.5 - c[k].y * scale;
            n[k] = to_cam(normals[t[k]] + view.target);
        }
        const double area =
            (c[1].x - c[0].x) * (c[2].y - c[0].y) - (c[2].x - c[0].x) * (c[1].y - c[0].y);
        if (std::abs(area) < 1e-12) continue;
        const int x0 =
            std::max(0, static_cast<int>(std::floor(std::min({c[0].x, c[1].x, c[2].x}))));
        const int x1 =
            std::min(width - 1, static_cast<int>(std::ceil(std::max({c[0].x, c[1].x, c[2].x}))));
        const int y0 =
            std::max(0, static_cast<int>(std::floor(std::min({c[0].y, c[1].y, c[2].y}))));
        const int y1 =
            std::min(height - 1, static_cast<int>(std::ceil(std::max({c[0].y, c[1].y, c[2].y}))));
        const glm::dvec3 base = mesh.colours[ti];
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const double px = x + 0.5, py = y + 0.5;
                const double w0 =
                    ((c[1].x - px) * (c[2].y - py) - (c[2].x - px) * (c[1].y - py)) / area;
                const double w1 =
                    ((c[2].x - px) * (c[0].y - py) - (c[0].x - px) * (c[2].y - py)) / area;
                const double w2 = 1 - w0 - w1;
                if (w0 < 0 || w1 < 0 || w2 < 0) continue;
                const double z = w0 * c[0].z + w1 * c[1].z + w2 * c[2].z;
                const std::size_t idx = static_cast<std::size_t>(y * width + x);
                if (z <= depth[idx]) continue;
                depth[idx] = static_cast<float>(z);
                glm::dvec3 nn = glm::normalize(w0 * n[0] + w1 * n[1] + w2 * n[2]);
                glm::dvec3 col;
                if (nn.z < 0) {
                    col = {0.9, 0.0, 0.9};  // a back face seen: a hole or a fold, shown in magenta
                } else {
                    const double d = 0.75 * std::max(0.0, glm::dot(nn, key)) +
                                     0.25 * std::max(0.0, glm::dot(nn, fill)) + 0.12;
                    const glm::dvec3 h = glm::normalize(key + glm::dvec3(0, 0, 1));
                    const double s = 0.25 * std::pow(std::max(0.0, glm::dot(nn, h)), 40);
                    col = base * d + glm::dvec3(s);
                }
                for (int k = 0; k < 3; ++k)
                    rgb[idx * 3 + k] =
                        static_cast<float>(std::pow(std::clamp(col[k], 0.0, 1.0), 1 / 2.2));
            }
    }
    auto out = OIIO::ImageOutput::create(png.string());
    OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
    out->open(png.string(), spec);
    out->write_image(OIIO::TypeDesc::FLOAT, rgb.data());
    out->close();
}

}  // namespace yuz::headgen
