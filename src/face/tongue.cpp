#include "face/tongue.h"

namespace yuz {

TongueSectionVertices tongue_section_vertices(const TongueShape& shape, int i) {
    const auto& tb = shape.base;
    const TongueSection& s = shape.sections[i];
    // The back edge of a section is the front edge of the one behind it; the first section's
    // back edge uses its own parameters.
    const TongueSection& p = i == 0 ? s : shape.sections[i - 1];
    double z = tb[2];
    for (int j = 0; j <= i; ++j) z += shape.sections[j].length;

    TongueSectionVertices v;
    v.m = {tb[0], tb[1] + s.height + s.midline, z};
    v.m_prime = {v.m.x, v.m.y - s.midline, v.m.z};
    v.m_prev = {v.m.x, tb[1] + p.height + p.midline, v.m.z - s.length};
    v.m_prime_prev = {v.m_prev.x, tb[1] + p.height, v.m_prev.z};
    v.a = {v.m_prev.x - p.width / 3, tb[1] + p.height + p.thickness, v.m_prev.z};
    v.b = {v.a.x - p.width / 3, v.a.y, v.m_prev.z};
    v.c = {v.b.x - p.width / 3, tb[1] + p.height + p.thickness / 2, v.b.z};
    v.d = {v.b.x, tb[1] + p.height, v.b.z};
    v.e = {v.m.x - 2 * s.width / 3, tb[1] + s.height, v.m.z};
    v.f = {v.e.x - s.width / 3, tb[1] + s.height + s.thickness / 2, v.m.z};
    v.g = {v.e.x, tb[1] + s.height + s.thickness, v.m.z};
    v.h = {v.m.x - s.width / 3, tb[1] + s.height + s.thickness, v.m.z};
    return v;
}

namespace {

// A ring of the tongue's cross-section, from the top middle round the -x side to the bottom
// middle: m h g f e m' at a section's front edge (= m_prev a b c d m'_prev at the next one's
// back edge).
constexpr int kRingSide = 6;
constexpr int kRingSize = 10;  // m, four on -x, m', four on +x

}  // namespace

TongueMesh build_tongue(const TongueShape& shape) {
    TongueMesh mesh;
    const double mirror_x = shape.base[0];
    const auto add_ring = [&](const std::array<glm::dvec3, kRingSide>& side) {
        for (const auto& p : side) mesh.positions.emplace_back(p);
        for (int k = 1; k + 1 < kRingSide; ++k)
            mesh.positions.emplace_back(2 * mirror_x - side[k].x, side[k].y, side[k].z);
    };
    // Index of ring vertex k (0 = m ... 5 = m', 1..4 on -x) on side `mirrored`.
    const auto at = [](int ring, int k, bool mirrored) {
        const int local = (!mirrored || k == 0 || k == kRingSide - 1) ? k : kRingSide + k - 1;
        return static_cast<std::uint32_t>(ring * kRingSize + local);
    };

    const TongueSectionVertices first = tongue_section_vertices(shape, 0);
    add_ring({first.m_prev, first.a, first.b, first.c, first.d, first.m_prime_prev});
    for (int i = 0; i < 4; ++i) {
        const TongueSectionVertices v = tongue_section_vertices(shape, i);
        add_ring({v.m, v.h, v.g, v.f, v.e, v.m_prime});
    }

    // Table 4.3, with back-ring (b) and front-ring (f) positions: m=0 a=1 b=2 c=3 d=4 m'=5 at
    // the back; m=0 h=1 g=2 f=3 e=4 m'=5 at the front. The table's cells (f d c) and (f e d)
    // are listed inside out; they are wound outward here like the rest.
    struct Corner {
        bool front;
        int k;
    };
    const std::array<std::array<Corner, 3>, 10> cells{{
        {{{true, 0}, {false, 0}, {false, 1}}},  // m, m_prev, a
        {{{false, 1}, {true, 1}, {true, 0}}},   // a, h, m
        {{{false, 1}, {false, 2}, {true, 1}}},  // a, b, h
        {{{false, 2}, {true, 2}, {true, 1}}},   // b, g, h
        {{{false, 2}, {false, 3}, {true, 2}}},  // b, c, g
        {{{false, 3}, {true, 3}, {true, 2}}},   // c, f, g
        {{{true, 3}, {false, 3}, {false, 4}}},  // f, c, d
        {{{true, 3}, {false, 4}, {true, 4}}},   // f, d, e
        {{{true, 5}, {false, 4}, {false, 5}}},  // m', d, m'_prev
        {{{true, 5}, {true, 4}, {false, 4}}},   // m', e, d
    }};
    for (int i = 0; i < 4; ++i) {
        for (bool mirrored : {false, true}) {
            for (const auto& cell : cells) {
                glm::uvec3 t;
                for (int c = 0; c < 3; ++c) t[c] = at(i + cell[c].front, cell[c].k, mirrored);
                if (mirrored) std::swap(t.y, t.z);
                mesh.triangles.push_back(t);
            }
        }
    }

    // The tip: on each side a hexagon m h g f e m' of the last ring, closed by six triangles
    // about its centre (the sixth along the midline edge m'-m).
    for (bool mirrored : {false, true}) {
        glm::vec3 centre(0.0f);
        for (int k = 0; k < kRingSide; ++k) centre += mesh.positions[at(4, k, mirrored)];
        centre /= static_cast<float>(kRingSide);
        const auto c = static_cast<std::uint32_t>(mesh.positions.size());
        mesh.positions.push_back(centre);
        for (int k = 0; k < kRingSide; ++k) {
            glm::uvec3 t(c, at(4, k, mirrored), at(4, (k + 1) % kRingSide, mirrored));
            if (mirrored) std::swap(t.y, t.z);
            mesh.triangles.push_back(t);
        }
    }
    return mesh;
}

}  // namespace yuz
