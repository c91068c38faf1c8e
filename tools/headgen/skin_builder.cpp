#include "skin_builder.h"

#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

#include "ear_patch.h"
#include "eye_patch.h"
#include "mouth_chart.h"
#include "mouth_interior.h"
#include "region_borders.h"

namespace yuz::headgen {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Where the rings round the mouth halve their columns (in mu): past the ears (at 2.85 the
// halving ran through the ear's patch, whose hole it cannot leave).
constexpr double kHalvingMu = 3.3;

using Tri = std::array<std::uint32_t, 3>;

struct Builder {
    const HeadShape& shape;
    SkinMesh m;

    std::uint32_t add(const dvec3& p, const VertexInfo& info) {
        m.positions.push_back(p);
        m.info.push_back(info);
        m.mirror.push_back(UINT32_MAX);
        return static_cast<std::uint32_t>(m.positions.size() - 1);
    }
    void tri(std::uint32_t a, std::uint32_t b, std::uint32_t c, Part part = Part::Skin) {
        m.triangles.push_back({a, b, c});
        m.parts.push_back(part);
    }
};

// One ring of vertices with `n` columns; columns j and (n/2 - j) mod n are mirror images, and
// columns n/4 and 3n/4 lie on the midline. Positions come from `place(j)` for the columns on
// the face's left (x >= 0) and are mirrored for the others, so the skin is exactly symmetric.
template <class Place>
std::vector<std::uint32_t> add_symmetric_ring(Builder& b, int n, const VertexInfo& info,
                                              Place place) {
    std::vector<std::uint32_t> ids(static_cast<std::size_t>(n));
    std::vector<dvec3> pos(static_cast<std::size_t>(n));
    std::vector<int> computed;
    for (int j = 0; j < n; ++j)
        if (j <= n / 4 || j >= 3 * n / 4) computed.push_back(j);
    tbb::parallel_for(std::size_t{0}, computed.size(), [&](std::size_t k) {
        const int j = computed[k];
        dvec3 p = place(j);
        if (j == n / 4 || j == 3 * n / 4) p.x = 0;
        pos[static_cast<std::size_t>(j)] = p;
    });
    for (int j = 0; j < n; ++j) {
        const int src = (j <= n / 4 || j >= 3 * n / 4) ? j : ((n / 2 - j) % n + n) % n;
        dvec3 p = pos[static_cast<std::size_t>(src)];
        if (src != j) p.x = -p.x;
        VertexInfo vi = info;
        vi.around = 2 * kPi * j / n;
        ids[static_cast<std::size_t>(j)] = b.add(p, vi);
    }
    for (int j = 0; j < n; ++j)
        b.m.mirror[ids[static_cast<std::size_t>(j)]] =
            ids[static_cast<std::size_t>(((n / 2 - j) % n + n) % n)];
    return ids;
}

bool left_quad(int j, int n) {
    return j < n / 4 || j >= 3 * n / 4;
}

// Quads between two rings of equal size, with the diagonal mirrored on the right half so the
// triangulation is symmetric too. `skip(j)` leaves a quad out (eye openings).
template <class Skip, class PartOf>
void stitch_rings(Builder& b, const std::vector<std::uint32_t>& r0,
                  const std::vector<std::uint32_t>& r1, Skip skip, PartOf part_of) {
    const int n = static_cast<int>(r0.size());
    for (int j = 0; j < n; ++j) {
        if (skip(j)) continue;
        const std::uint32_t a = r0[static_cast<std::size_t>(j)],
                            bb = r0[static_cast<std::size_t>((j + 1) % n)];
        const std::uint32_t c = r1[static_cast<std::size_t>(j)],
                            d = r1[static_cast<std::size_t>((j + 1) % n)];
        const Part p = part_of(j);
        if (left_quad(j, n)) {
            b.tri(a, c, d, p);
            b.tri(a, d, bb, p);
        } else {
            b.tri(a, c, bb, p);
            b.tri(bb, c, d, p);
        }
    }
}

// From a ring of 2n vertices to one of n (the back of the head needs fewer).
void stitch_halving(Builder& b, const std::vector<std::uint32_t>& fine,
                    const std::vector<std::uint32_t>& coarse) {
    const std::size_t n = coarse.size();
    for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t b0 = coarse[k], b1 = coarse[(k + 1) % n];
        const std::uint32_t a0 = fine[2 * k], a1 = fine[2 * k + 1],
                            a2 = fine[(2 * k + 2) % (2 * n)];
        b.tri(a0, b0, a1);
        b.tri(a1, b0, b1);
        b.tri(a1, b1, a2);
    }
}

void fan(Builder& b, const std::vector<std::uint32_t>& ring, std::uint32_t pole, bool reverse,
         Part part) {
    const std::size_t n = ring.size();
    for (std::size_t j = 0; j < n; ++j) {
        const std::uint32_t a = ring[j], c = ring[(j + 1) % n];
        if (reverse)
            b.tri(pole, c, a, part);
        else
            b.tri(pole, a, c, part);
    }
}

Part outer_part(const HeadShape& shape, const dvec3& c) {
    if (shape.in_nostril(c)) return Part::Nostril;
    if (shape.in_lips(c)) return Part::Lips;
    if (shape.in_eyebrow(c)) return Part::Eyebrow;
    return Part::Skin;
}

// The grid vertices inside the eye openings belong to no triangle once the eye patches replace
// them: drop them and renumber, keeping the mirror map.
void drop_unused_vertices(SkinMesh& m) {
    std::vector<std::uint32_t> used(m.positions.size(), 0);
    for (const auto& t : m.triangles)
        for (auto v : t) used[v] = 1;
    std::vector<std::uint32_t> remap(m.positions.size(), UINT32_MAX);
    SkinMesh out;
    for (std::size_t v = 0; v < m.positions.size(); ++v)
        if (used[v]) {
            remap[v] = static_cast<std::uint32_t>(out.positions.size());
            out.positions.push_back(m.positions[v]);
            out.info.push_back(m.info[v]);
        }
    for (std::size_t v = 0; v < m.positions.size(); ++v)
        if (used[v]) {
            if (!used[m.mirror[v]]) throw std::logic_error("a vertex's mirror image is unused");
            out.mirror.push_back(remap[m.mirror[v]]);
        }
    for (auto t : m.triangles) out.triangles.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
    out.parts = m.parts;
    m = std::move(out);
}

// Down the neck the rays from the star centre graze the skin, so a small step round the mouth's
// rings moves far along it: there the rings zigzag and the triangles come out up to 60 mm
// long and a few wide, which showed as ripples. Each neck vertex is moved a little towards
// its neighbours' mean and back onto the surface, many times, keeping the mesh symmetric.
void relax_neck(const HeadShape& shape, SkinMesh& m) {
    constexpr double kNeckBelow = -125.0, kBlend = 10.0;  // mm: under the chin, and the fade
    constexpr int kIterations = 60;
    const std::size_t nv = m.positions.size();
    std::vector<std::vector<std::uint32_t>> around(nv);
    for (const auto& t : m.triangles)
        for (int k = 0; k < 3; ++k) {
            around[t[k]].push_back(t[(k + 1) % 3]);
            around[t[k]].push_back(t[(k + 2) % 3]);
        }
    std::vector<double> weight(nv, 0.0);
    for (std::size_t v = 0; v < nv; ++v)
        if (m.info[v].origin == Origin::Face)
            weight[v] = 0.5 * smoothstep(kNeckBelow, kNeckBelow - kBlend, m.positions[v].y);
    const auto onto_surface = [&](dvec3 p) {
        for (int i = 0; i < 4; ++i) {
            constexpr double h = 1e-3;
            const double f = shape.value(p);
            const dvec3 g{shape.value(p + dvec3{h, 0, 0}) - shape.value(p - dvec3{h, 0, 0}),
                          shape.value(p + dvec3{0, h, 0}) - shape.value(p - dvec3{0, h, 0}),
                          shape.value(p + dvec3{0, 0, h}) - shape.value(p - dvec3{0, 0, h})};
            const dvec3 grad = g / (2 * h);
            p -= f * grad / std::max(glm::dot(grad, grad), 1e-12);
        }
        return p;
    };
    std::vector<dvec3> next = m.positions;
    for (int it = 0; it < kIterations; ++it) {
        tbb::parallel_for(std::size_t{0}, nv, [&](std::size_t v) {
            if (weight[v] <= 0 || m.positions[v].x < 0) return;
            dvec3 mean(0.0);
            for (auto u : around[v]) mean += m.positions[u];
            mean /= static_cast<double>(around[v].size());
            dvec3 p = onto_surface(m.positions[v] + weight[v] * (mean - m.positions[v]));
            if (m.mirror[v] == v) p.x = 0;
            next[v] = p;
        });
        for (std::size_t v = 0; v < nv; ++v)
            if (weight[v] > 0 && m.positions[v].x > 0 && m.mirror[v] != v) {
                const dvec3 p = next[v];
                next[m.mirror[v]] = {-p.x, p.y, p.z};
            }
        m.positions = next;
    }
}

// Makes every triangle agree with its neighbours and the whole skin face outwards.
void orient(SkinMesh& m) {
    const std::size_t nt = m.triangles.size();
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> edges;
    for (std::size_t t = 0; t < nt; ++t)
        for (int k = 0; k < 3; ++k) {
            std::uint32_t a = m.triangles[t][k], c = m.triangles[t][(k + 1) % 3];
            edges[{std::min(a, c), std::max(a, c)}].push_back(t);
        }
    std::vector<int> state(nt, 0);  // 0 unvisited, 1 visited
    std::vector<std::size_t> stack;
    for (std::size_t seed = 0; seed < nt; ++seed) {
        if (state[seed]) continue;
        state[seed] = 1;
        stack.push_back(seed);
        while (!stack.empty()) {
            const std::size_t t = stack.back();
            stack.pop_back();
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t a = m.triangles[t][k], c = m.triangles[t][(k + 1) % 3];
                for (std::size_t u : edges[{std::min(a, c), std::max(a, c)}]) {
                    if (u == t || state[u]) continue;
                    // A consistent neighbour runs the shared edge the other way (c -> a).
                    auto& tu = m.triangles[u];
                    bool same = false;
                    for (int q = 0; q < 3; ++q)
                        if (tu[q] == a && tu[(q + 1) % 3] == c) same = true;
                    if (same) std::swap(tu[1], tu[2]);
                    state[u] = 1;
                    stack.push_back(u);
                }
            }
        }
    }
    double volume = 0;
    for (const auto& t : m.triangles)
        volume += glm::dot(m.positions[t[0]], glm::cross(m.positions[t[1]], m.positions[t[2]]));
    if (volume < 0)
        for (auto& t : m.triangles) std::swap(t[1], t[2]);
}

}  // namespace

SkinBuild build_skin(const HeadShape& shape, const SkinResolution& res) {
    Builder b{shape, {}};
    const int n = res.around_mouth;
    const MouthChart chart(shape);
    const double dmu = 2 * kPi / n;

    // Rings in order from the throat to the back of the head; each is stitched to the next.
    std::vector<std::vector<std::uint32_t>> rings;
    std::vector<Part>
        ring_part;  // part of the quads between ring r and r+1 (Skin: decided per quad)

    // Inner mouth, deepest first.
    const MouthInterior interior(shape, chart);
    const std::uint32_t throat =
        b.add(interior.throat_point(),
              {Origin::Mouth, -res.mouth_rings - 1, 0, interior.max_depth(), 0, 0});
    b.m.mirror[throat] = throat;
    for (int k = res.mouth_rings; k >= 1; --k) {
        const double depth = interior.depth_of_ring(k, res.mouth_rings);
        VertexInfo vi{Origin::Mouth, -k, 0, depth, 0, 0};
        rings.push_back(add_symmetric_ring(
            b, n, vi, [&](int j) { return interior.point(2 * kPi * j / n, depth); }));
    }
    // The lip line: upper and lower copies meet only at the corners.
    rings.push_back(add_symmetric_ring(b, n, {Origin::LipLine, 0, 0, 0, 0, 0}, [&](int j) {
        return chart.lip_line_point(2 * kPi * j / n);
    }));
    const std::size_t lip_ring = rings.size() - 1;
    const double mu_lips = chart.lip_line_mu();

    // Outer rings: elliptic coordinates about the mouth slit, square cells.
    const int full_rings = static_cast<int>(std::round(kHalvingMu / dmu));
    for (int i = 1; i <= full_rings; ++i) {
        const double mu = mu_lips + i * dmu;
        rings.push_back(add_symmetric_ring(b, n, {Origin::Face, i, 0, 0, 0, 0}, [&](int j) {
            return shape.cast(chart.direction(mu, 2 * kPi * j / n));
        }));
    }
    const std::size_t last_full = rings.size() - 1;
    const int half_rings = static_cast<int>(std::round((5.2 - kHalvingMu) / (2 * dmu)));
    for (int i = 1; i <= half_rings; ++i) {
        const double mu = full_rings * dmu + i * 2 * dmu;
        rings.push_back(add_symmetric_ring(
            b, n / 2, {Origin::Face, full_rings + i, 0, 0, 0, 0},
            [&](int j) { return shape.cast(chart.direction(mu, 4 * kPi * j / n)); }));
    }
    const std::uint32_t back_pole =
        b.add(shape.cast(-chart.axis()), {Origin::Face, 100000, 0, 0, 0, 0});
    b.m.mirror[back_pole] = back_pole;

    // Eye openings and ears: find the grid quads each patch replaces.
    EyePatch eye(shape, res.around_eye);
    EarPatch ear(shape, res.around_ear, res.ear_rings);
    std::set<std::pair<std::size_t, int>> removed;      // (ring index in `rings`, quad column)
    std::vector<char> under_ear(b.m.positions.size());  // per ring vertex, asked once
    for (std::size_t v = 0; v < under_ear.size(); ++v) under_ear[v] = ear.covers(b.m.positions[v]);
    for (std::size_t r = lip_ring + 1; r + 1 < rings.size(); ++r) {
        const auto& r0 = rings[r];
        const auto& r1 = rings[r + 1];
        const int m = static_cast<int>(r0.size());
        const auto id = [&](const std::vector<std::uint32_t>& ring, int col) {
            return ring[static_cast<std::size_t>(col % m)];
        };
        const auto p = [&](const std::vector<std::uint32_t>& ring, int col) {
            return b.m.positions[id(ring, col)];
        };
        if (r == last_full) {  // the halving stitch leaves no quad out
            for (auto v : r0)
                if (under_ear[v])
                    throw std::logic_error("the ear's patch reaches the rings' halving");
            continue;
        }
        for (int j = 0; j < m; ++j) {
            const dvec3 c = 0.25 * (p(r0, j) + p(r0, j + 1) + p(r1, j) + p(r1, j + 1));
            // The ear's patch runs out over the head's side, where the rings' quads are up to
            // 13 mm long: any of them with a corner under the patch goes (by its centre, a
            // long quad reached in over the patch's edge and crossed it).
            const bool ear_quad = under_ear[id(r0, j)] || under_ear[id(r0, j + 1)] ||
                                  under_ear[id(r1, j)] || under_ear[id(r1, j + 1)];
            const bool under_eye = r < last_full && eye.covers(c);
            if (c.x > 0 && (under_eye || ear_quad)) {
                removed.insert({r, j});
                removed.insert({r, ((m / 2 - j - 1) % m + m) % m});
            }
        }
    }

    // Stitch everything.
    fan(b, rings.front(), throat, false, Part::InnerMouth);
    for (std::size_t r = 0; r + 1 < rings.size(); ++r) {
        if (r == last_full) {
            stitch_halving(b, rings[r], rings[r + 1]);
            continue;
        }
        const auto& r0 = rings[r];
        const auto& r1 = rings[r + 1];
        stitch_rings(
            b, r0, r1,
            [&](int j) {
                return removed.count({r, j}) > 0;
            },
            [&](int j) {
                if (r < lip_ring) {
                    const double depth = b.m.info[r0[static_cast<std::size_t>(j)]].depth;
                    return depth < 2.2 ? Part::Lips : Part::InnerMouth;
                }
                const dvec3 c = (b.m.positions[r0[static_cast<std::size_t>(j)]] +
                                 b.m.positions[r1[static_cast<std::size_t>(
                                     (j + 1) % static_cast<int>(r1.size()))]]) *
                                0.5;
                return outer_part(shape, c);
            });
    }
    fan(b, rings.back(), back_pole, true, Part::Skin);
    // The halving stitch and fans were made without parts per quad: fix their parts.
    for (std::size_t t = 0; t < b.m.triangles.size(); ++t)
        if (b.m.parts[t] == Part::Skin) {
            const auto& tr = b.m.triangles[t];
            const dvec3 c =
                (b.m.positions[tr[0]] + b.m.positions[tr[1]] + b.m.positions[tr[2]]) / 3.0;
            if (b.m.info[tr[0]].origin == Origin::Face) b.m.parts[t] = outer_part(shape, c);
        }

    // Boundary of each eye hole, then the patch zipped into it (left built, right mirrored).
    const double closed =
        eye.build_and_zip(b.m, [&](const dvec3& c) { return outer_part(shape, c); });
    ear.build_and_zip(b.m);

    drop_unused_vertices(b.m);
    relax_neck(shape, b.m);
    cut_region_borders(shape, b.m);
    // Laid out on the base head, whose lips and chin stand back; brought forward here, after
    // everything that asks the base head where the skin is. (Laid out on the advanced head,
    // the grid round the mouth turned and scaled with the lips, and with it every vertex of
    // the head: the brows' and the jaw's facets changed enough to fail their checks.)
    for (auto& p : b.m.positions) p = shape.advanced(p);
    orient(b.m);
    return {std::move(b.m), closed};
}

}  // namespace yuz::headgen
