#include "ear_patch.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <utility>

#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

#include "hole_zip.h"

namespace yuz::headgen {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// The ear's plane: through a point on the side of the head, facing out and a little forward,
// its long axis tilted back 15 degrees from upright (HEAD-NOTES: 10-20).
const dvec3 kPlaneOrigin{66.5, -19.0, -11.0};
const dvec3 kFacing{1.0, 0.0, 0.22};
constexpr double kTiltBack = 0.27;  // radians
// The rim's outline in that plane: 62 mm long and 33 wide (HEAD-NOTES: 60-65 long), its
// middle 3 mm behind the plane's origin, narrowing into the lobe.
constexpr double kHalfLength = 31.0, kHalfWidth = 16.5, kOutlineBack = 3.0;
// The concha's centre, from the outline's middle: lower and further forward, as a real one.
constexpr double kConchaUp = -6.0, kConchaBack = -5.0;
// How far past the rim the patch runs on over the head's side, so the zip to the head's rings
// lies beyond the ear, in the open.
constexpr double kApron = 4.0;
constexpr int kApronPoints = 60;  // of a profile's dense points, those on the apron

// A smooth periodic interpolation of values given every so many degrees round the ear
// (degrees from up, towards the back): a normalised von Mises kernel, so the values pass
// smoothly from one knot to the next.
double round_ear(double theta, std::initializer_list<std::pair<double, double>> knots) {
    double sum = 0, weight = 0;
    for (const auto& [deg, value] : knots) {
        const double w = std::exp(6.0 * (std::cos(theta - deg * kDeg) - 1.0));
        sum += w * value;
        weight += w;
    }
    return sum / weight;
}

double gauss(double x, double sigma) {
    return std::exp(-0.5 * (x / sigma) * (x / sigma));
}

}  // namespace

EarPatch::EarPatch(const HeadShape& shape, int columns, int rings)
    : shape_(shape), columns_(columns), rings_(rings) {
    out_ = glm::normalize(kFacing);
    dvec3 up{0.0, std::cos(kTiltBack), -std::sin(kTiltBack)};
    up_ = glm::normalize(up - glm::dot(up, out_) * out_);
    back_ = -glm::cross(out_, up_);
    centre_ = kPlaneOrigin + (kOutlineBack + kConchaBack) * back_ + kConchaUp * up_;
}

EarPatch::Frame EarPatch::frame_of(const dvec3& p) const {
    const dvec3 d = p - centre_;
    const double u = glm::dot(d, up_), b = glm::dot(d, back_);
    return {std::hypot(u, b), std::atan2(b, u)};
}

double EarPatch::outline(double theta) const {
    // Broad and round over the top (a superellipse), narrower into the lobe.
    const auto inside = [&](double r) {
        const double u = kConchaUp + r * std::cos(theta);
        const double b = kConchaBack + r * std::sin(theta);
        const double half_width = kHalfWidth - 3.5 * smoothstep(-8.0, -kHalfLength, u);
        const double p = u > 0 ? 2.6 : 2.2;
        return std::pow(std::abs(u) / kHalfLength, p) + std::pow(std::abs(b) / half_width, p) < 1.0;
    };
    double lo = 0, hi = 2 * kHalfLength;
    for (int i = 0; i < 50; ++i) {
        const double mid = 0.5 * (lo + hi);
        (inside(mid) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

dvec3 EarPatch::on_head(double r, double theta) const {
    const dvec3 q = centre_ + r * (std::cos(theta) * up_ + std::sin(theta) * back_);
    double lo = -40, hi = 40;  // inside, outside
    for (int i = 0; i < 50; ++i) {
        const double mid = 0.5 * (lo + hi);
        (shape_.value(q + mid * out_) < 0 ? lo : hi) = mid;
    }
    return q + 0.5 * (lo + hi) * out_;
}

dvec3 EarPatch::place(double theta, const glm::dvec2& rh) const {
    return on_head(rh.x, theta) + rh.y * out_;
}

bool EarPatch::covers(const dvec3& p) const {
    if (p.x <= 0 || std::abs(glm::dot(p - centre_, out_)) > 30.0) return false;
    const Frame f = frame_of(p);
    return f.r < outline(f.theta) + kApron + 0.5;
}

std::vector<glm::dvec2> EarPatch::profile(double theta) const {
    using glm::dvec2;
    const double R = outline(theta);
    // The rim's height off the head (the ear stands out most at the back, HEAD-NOTES' 15-20
    // degrees of the ear from the head), how far in from the rim the ear is attached, and
    // the helix's roll.
    const double H = round_ear(
        theta, {{0, 4}, {45, 8}, {90, 13}, {135, 9}, {180, 3}, {225, 3}, {270, 2.5}, {315, 4}});
    const double free = round_ear(
        theta, {{0, 7}, {45, 10}, {90, 9}, {135, 6}, {180, 5}, {225, 4}, {270, 2.5}, {315, 3}});
    const double rho = round_ear(theta, {{0, 1.8}, {90, 1.8}, {180, 2.0}, {270, 0.8}, {315, 1.5}});
    const double rb = std::max(R - free, 0.6 * R);
    const double rim = R - rho;
    // The front: the concha's edge, the scapha's groove inside the helix (none in the lobe),
    // the antihelix's ridge (the antitragus's below the concha, the crura's above it) and the
    // tragus in front of the canal.
    // The concha's edge: an egg about its centre, taller above it, shallow in front.
    const double cu = std::cos(theta) / (std::cos(theta) > 0 ? 11.0 : 8.5);
    const double cb = std::sin(theta) / (std::sin(theta) > 0 ? 9.0 : 5.5);
    const double rc = 1.0 / std::sqrt(cu * cu + cb * cb);
    const double scapha = round_ear(
        theta, {{0, 3}, {45, 4.5}, {90, 5}, {135, 3}, {180, 0}, {225, 0}, {270, 0}, {315, 1}});
    const double antihelix = round_ear(
        theta,
        {{0, 4.5}, {45, 4.5}, {90, 4.2}, {135, 2.8}, {180, 0.5}, {225, 1.5}, {270, 0}, {315, 0}});
    const double rah =
        rc +
        round_ear(theta,
                  {{0, 9}, {45, 5}, {90, 3}, {135, 3}, {180, 2}, {225, 2}, {270, 2}, {315, 6}});
    const auto near_angle = [&](double deg, double width) {
        return std::exp(-std::pow(std::remainder(theta - deg * kDeg, 2 * kPi) / (width * kDeg), 2));
    };
    // The tragus in front of the canal and the antitragus below and behind it, with the
    // intertragic notch between them, where the concha opens forwards and down.
    const double tragus = 6.0 * near_angle(272, 18);
    const double antitragus = 4.0 * near_angle(205, 18);
    // The triangular fossa, between the antihelix's two crura above the concha.
    const double fossa = 3.0 * near_angle(20, 22);
    const double rs = rim - rho - 2.2;
    const double top = H + 2 * rho;
    const double inner = 0.7 * top + 0.5;
    constexpr double kFloor = 1.5, kCanal = 5.0;
    // The canal opens at the concha's front, half behind the tragus; the crus of the helix
    // runs back into the concha above it from the helix's front.
    const dvec2 dir{std::cos(theta), std::sin(theta)}, canal{-0.5, -3.2};
    const dvec2 crus_front{4.0, -7.0}, crus_end{4.0, 3.0};
    const auto crus = [&](double r) {
        const dvec2 q = r * dir, d = crus_end - crus_front;
        const double t = std::clamp(glm::dot(q - crus_front, d) / glm::dot(d, d), 0.0, 1.0);
        return 4.5 * gauss(glm::length(q - (crus_front + t * d)), 1.6) * smoothstep(1.0, 0.6, t);
    };
    const auto front = [&](double r) {
        const double plate = lerp(inner, top, smoothstep(rc, rim, r));
        const double wall = smoothstep(rc - 2.5, rc + 1.0, r);
        const double off_rim = smoothstep(rim, rim - 1.5, r);
        return kFloor + (plate - kFloor) * wall +
               (antihelix * gauss(r - rah, 2.0) - scapha * gauss(r - rs, 1.9) -
                fossa * gauss(r - (rah + 5.5), 2.3)) *
                   wall * off_rim +
               tragus * gauss(r - (rc + 1.5), 1.8) + antitragus * gauss(r - (rc + 1.5), 1.8) +
               crus(r) -
               kCanal * smoothstep(2.6, 0.6, glm::length(r * dir - canal));
    };
    const auto back = [&](double r) {
        const double q = (r - rb) / (rim - rb);
        // Steep off the head at first, so the fold where the ear leaves the head is not so
        // sharp that neighbouring columns' rings cross in it.
        return H * q * (1.6 - 0.6 * q);
    };
    for (double r = rb; r < rim; r += 0.05)
        if (front(r) < back(r) + 0.8)
            throw std::logic_error("the ear's shell is thinner than 0.8 mm");

    std::vector<dvec2> pts;
    for (int i = 0; i < kApronPoints; ++i)
        pts.push_back({lerp(R + kApron, rb, double(i) / kApronPoints), 0});
    constexpr int kDense = 60;
    for (int i = 0; i < kDense; ++i) {
        const double r = lerp(rb, rim, double(i) / kDense);
        pts.push_back({r, back(r)});
    }
    for (int i = 0; i < kDense; ++i) {
        const double a = lerp(-0.5 * kPi, 0.5 * kPi, double(i) / kDense);
        pts.push_back({rim + rho * std::cos(a), H + rho + rho * std::sin(a)});
    }
    for (int i = 0; i <= 4 * kDense; ++i) {
        const double r = lerp(rim, 0.0, double(i) / (4 * kDense));
        pts.push_back({r, front(r)});
    }
    return pts;
}

void EarPatch::build_and_zip(SkinMesh& mesh) const {
    const int n = columns_, rings = rings_;
    // Each column's rings at equal steps of length along its profile; the last point of every
    // profile is the canal's bottom, shared by all.
    std::vector<std::vector<dvec3>> pos(static_cast<std::size_t>(rings),
                                        std::vector<dvec3>(static_cast<std::size_t>(n)));
    std::vector<std::vector<char>> on_ear(static_cast<std::size_t>(rings),
                                          std::vector<char>(static_cast<std::size_t>(n), 0));
    dvec3 canal(0.0);
    tbb::parallel_for(0, n, [&](int j) {
        const double theta = 2 * kPi * j / n;
        const std::vector<glm::dvec2> pts = profile(theta);
        std::vector<double> along(pts.size(), 0.0);
        for (std::size_t i = 1; i < pts.size(); ++i)
            along[i] = along[i - 1] + glm::length(pts[i] - pts[i - 1]);
        std::size_t i = 0;
        for (int k = 0; k < rings; ++k) {
            const double s = along.back() * k / rings;
            while (i + 2 < pts.size() && along[i + 1] < s) ++i;
            const double w = (s - along[i]) / std::max(along[i + 1] - along[i], 1e-12);
            pos[k][j] = place(theta, pts[i] + w * (pts[i + 1] - pts[i]));
            on_ear[k][j] = i >= kApronPoints;
        }
        if (j == 0) canal = place(theta, pts.back());
    });

    std::vector<std::vector<std::uint32_t>> left(static_cast<std::size_t>(rings));
    std::uint32_t centre[2] = {0, 0};
    for (int side = 0; side < 2; ++side) {
        for (int k = 0; k < rings; ++k)
            for (int j = 0; j < n; ++j) {
                dvec3 p = pos[k][j];
                if (side == 1) p.x = -p.x;
                mesh.positions.push_back(p);
                mesh.info.push_back({Origin::Face, 0, 2 * kPi * j / n, 0, 0, 0});
                mesh.mirror.push_back(UINT32_MAX);
                if (side == 0)
                    left[k].push_back(static_cast<std::uint32_t>(mesh.positions.size() - 1));
            }
        dvec3 p = canal;
        if (side == 1) p.x = -p.x;
        mesh.positions.push_back(p);
        mesh.info.push_back({Origin::Face, 0, 0, 0, 0, 0});
        mesh.mirror.push_back(UINT32_MAX);
        centre[side] = static_cast<std::uint32_t>(mesh.positions.size() - 1);
    }
    // Each side's block is its rings and then its centre.
    for (int k = 0; k < rings; ++k)
        for (int j = 0; j < n; ++j) {
            const std::uint32_t l = left[k][j], r = l + static_cast<std::uint32_t>(rings * n + 1);
            mesh.mirror[l] = r;
            mesh.mirror[r] = l;
        }
    mesh.mirror[centre[0]] = centre[1];
    mesh.mirror[centre[1]] = centre[0];

    std::vector<std::array<std::uint32_t, 3>> tris;
    for (int k = 0; k + 1 < rings; ++k)
        for (int j = 0; j < n; ++j) {
            const std::uint32_t a = left[k][j], b = left[k][(j + 1) % n];
            const std::uint32_t c = left[k + 1][j], d = left[k + 1][(j + 1) % n];
            tris.push_back({a, c, d});
            tris.push_back({a, d, b});
        }
    for (int j = 0; j < n; ++j)
        tris.push_back({left[rings - 1][j], centre[0], left[rings - 1][(j + 1) % n]});
    const std::vector<std::uint32_t> hole = left_hole_near(mesh, centre_);
    for (const auto& tr :
         zip_loops(mesh, left[0], hole, [&](const dvec3& p) { return frame_of(p).theta; }))
        tris.push_back(tr);
    // The apron over the head's side is skin; from the attachment on it is the ear.
    std::vector<char> is_ear(mesh.positions.size(), 0);
    is_ear[centre[0]] = 1;
    for (int k = 0; k < rings; ++k)
        for (int j = 0; j < n; ++j) is_ear[left[k][j]] = on_ear[k][j];
    std::vector<Part> parts;
    for (const auto& tr : tris)
        parts.push_back(is_ear[tr[0]] && is_ear[tr[1]] && is_ear[tr[2]] ? Part::Ear : Part::Skin);
    add_mirrored(mesh, tris, parts);
}

}  // namespace yuz::headgen
