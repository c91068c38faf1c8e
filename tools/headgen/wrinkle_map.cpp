#include "wrinkle_map.h"

#include <algorithm>
#include <cmath>

namespace yuz::headgen {

WrinkleMap skin_wrinkle_map(const HeadShape& shape, const SkinMesh& mesh) {
    const dvec3& eye = shape.measures().eye_center;
    WrinkleMap map;
    map.depth.resize(mesh.positions.size());
    map.spacing.resize(mesh.positions.size());
    map.guide.resize(mesh.positions.size());
    map.guide_weight.resize(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const dvec3& p = mesh.positions[v];
        const double ax = std::abs(p.x);
        // The forehead and brows, from just over the upper lids up into the scalp.
        const double forehead = smoothstep(4.0, 12.0, p.y);
        // The nose's root between the eyes, where a frown draws lines across it.
        const double dx = ax / 11.0, dy = (p.y - 3.0) / 9.0;
        const double root = std::exp(-0.5 * (dx * dx + dy * dy));
        // Beside each eye's outer corner, fanning out over the temple (crow's feet): centred
        // 8 mm out from the corner (it was 4) where the lines run, and fading out towards the
        // corner itself, where the skin is gathered to a point. It falls off faster below the
        // corner's height: at 9 mm there too it reached down over the cheek, and a smile's
        // Orbicularis Oculi, as first laid out, squeezed the cheek under the corner by 2.4%.
        const double cx = (ax - eye.x - 20.0) / 9.0,
                     cy = (p.y - eye.y - 1.0) / (p.y > eye.y + 1.0 ? 9.0 : 6.0);
        const double around_corner = std::exp(-0.5 * (cx * cx + cy * cy));
        const double corner = around_corner * smoothstep(eye.x + 13.0, eye.x + 17.0, ax);
        map.depth[v] = std::min(1.0, std::max({forehead, root, corner}));
        // Crow's feet 3.5 mm apart (half the skin's 7) over the whole patch beside the corner,
        // the forehead's spacing over the temple and the brow. The share changes only where
        // the map is already low: between halvings the renderer blends the two spacings, and
        // with the share falling off as the map does the lines there were faint and blurred.
        map.spacing[v] = 1.0 - 0.5 * smoothstep(0.3, 0.6, around_corner);
        // The furrows' course. The forehead's lines: level sets of the height plus a parabola
        // across, so a line falls 6 mm from the midline to 45 mm out, over the brows' tails.
        // Their weight rises from 0 to 1 between 8 and 16 mm over the eyes' centres, and is 0
        // on the crow's feet's patch beside the corners.
        constexpr double kFall = 6.0 / (45.0 * 45.0);
        const double forehead_guide = p.y + kFall * p.x * p.x;
        const double forehead_weight =
            smoothstep(eye.y + 8.0, eye.y + 16.0, p.y) * (1.0 - smoothstep(0.1, 0.4, corner));
        // Crow's feet: lines fanning out from beside the eye's outer corner, the level sets of
        // the angle about a point 4 mm out from it, 11.5 mm of guide per radian (3.5 mm apart,
        // the patch's spacing, 11.5 mm out; 17 degrees apart). A smile squeezes the skin there
        // across those lines (beside the corner 91% of the squeeze lies along the fan's
        // gradient; about the point 1.5 mm out that Orbicularis Oculi's orbital part draws the
        // skin towards, 78%), and they start 1-4 mm out from the point. The patch's guide
        // takes over from the forehead's where neither is weighted (the map's corner value
        // 0.4-0.45), so no triangle draws lines from both; the fan's angle jumps only on the
        // eye's side of its point, where the patch is not.
        const double fan_x = eye.x + 16.0, fan_y = eye.y;
        const bool crow = corner > 0.42;
        map.guide[v] = crow ? 11.5 * std::atan2(p.y - fan_y, ax - fan_x) : forehead_guide;
        map.guide_weight[v] = crow ? smoothstep(0.45, 0.7, corner) *
                                         smoothstep(fan_x + 1.0, fan_x + 4.0, ax)
                                   : forehead_weight;
    }
    return map;
}

}  // namespace yuz::headgen
