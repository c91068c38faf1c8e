#include "wrinkle_map.h"

#include <algorithm>
#include <cmath>

namespace yuz::headgen {

std::vector<double> skin_wrinkle_map(const HeadShape& shape, const SkinMesh& mesh) {
    const dvec3& eye = shape.measures().eye_center;
    std::vector<double> map(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const dvec3& p = mesh.positions[v];
        const double ax = std::abs(p.x);
        // The forehead and brows, from just over the upper lids up into the scalp.
        const double forehead = smoothstep(4.0, 12.0, p.y);
        // The nose's root between the eyes, where a frown draws lines across it.
        const double dx = ax / 11.0, dy = (p.y - 3.0) / 9.0;
        const double root = std::exp(-0.5 * (dx * dx + dy * dy));
        // Beside each eye's outer corner, fanning out over the temple (crow's feet).
        const double cx = (ax - eye.x - 16.0) / 9.0, cy = (p.y - eye.y - 1.0) / 9.0;
        const double corner = std::exp(-0.5 * (cx * cx + cy * cy));
        map[v] = std::min(1.0, std::max({forehead, root, corner}));
    }
    return map;
}

}  // namespace yuz::headgen
