#pragma once
// Chi-square goodness of fit of a direction sampler against its claimed density, Mitsuba-style:
// directions binned in (cos theta, phi) about an axis, expected counts from integrating the pdf
// over each bin, small bins pooled.

#include <cmath>
#include <functional>
#include <optional>
#include <random>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "render/sampling.h"

namespace yuz::test {

struct ChiSquareResult {
    double statistic = 0;
    int dof = 0;
    double p_value = 1;
    double sampled_fraction = 0;  // samples that produced a direction
    double integrated_pdf = 0;    // integral of the pdf over the binned region
};

// Upper tail of the chi-square distribution (Wilson-Hilferty cube-root normal approximation,
// good for the tens of degrees of freedom used here).
inline double chi_square_upper_tail(double x, int k) {
    double t = (std::cbrt(x / k) - (1 - 2.0 / (9 * k))) / std::sqrt(2.0 / (9 * k));
    return 0.5 * std::erfc(t / std::sqrt(2.0));
}

inline ChiSquareResult chi_square_test(
    const std::function<std::optional<glm::vec3>(glm::vec2)>& sample,
    const std::function<double(const glm::vec3&)>& pdf, const glm::vec3& axis, double z_min,
    int z_bins, int phi_bins, int samples, int subdivisions = 12, unsigned seed = 7) {
    render::Frame frame(glm::normalize(axis));
    std::vector<double> observed(static_cast<std::size_t>(z_bins * phi_bins), 0.0);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> uni(0.0f, 1.0f);
    int produced = 0;
    auto bin_of = [&](const glm::vec3& w) -> int {
        glm::vec3 l = frame.to_local(w);
        if (l.z < z_min) return -1;
        int zi = std::min(z_bins - 1, static_cast<int>((l.z - z_min) / (1 - z_min) * z_bins));
        double phi = std::atan2(l.y, l.x);
        if (phi < 0) phi += 2 * M_PI;
        int pi = std::min(phi_bins - 1, static_cast<int>(phi / (2 * M_PI) * phi_bins));
        return zi * phi_bins + pi;
    };
    for (int i = 0; i < samples; ++i) {
        auto w = sample({uni(rng), uni(rng)});
        if (!w) continue;
        ++produced;
        int b = bin_of(*w);
        if (b >= 0) observed[static_cast<std::size_t>(b)] += 1;
    }
    // Expected counts: the pdf integrated over each bin (z and phi are area-preserving).
    const int kSub = subdivisions;
    std::vector<double> expected(observed.size(), 0.0);
    double dz = (1 - z_min) / z_bins, dphi = 2 * M_PI / phi_bins;
    double total = 0;
    for (int zi = 0; zi < z_bins; ++zi) {
        for (int pi = 0; pi < phi_bins; ++pi) {
            double sum = 0;
            for (int a = 0; a < kSub; ++a) {
                for (int b = 0; b < kSub; ++b) {
                    double z = z_min + (zi + (a + 0.5) / kSub) * dz;
                    double phi = (pi + (b + 0.5) / kSub) * dphi;
                    double r = std::sqrt(std::max(0.0, 1 - z * z));
                    glm::vec3 l(static_cast<float>(r * std::cos(phi)),
                                static_cast<float>(r * std::sin(phi)), static_cast<float>(z));
                    sum += pdf(frame.to_world(l));
                }
            }
            double integral = sum / (kSub * kSub) * dz * dphi;
            expected[static_cast<std::size_t>(zi * phi_bins + pi)] = integral * samples;
            total += integral;
        }
    }
    ChiSquareResult r;
    r.sampled_fraction = static_cast<double>(produced) / samples;
    r.integrated_pdf = total;
    // Pool bins expecting fewer than 5 samples into one.
    double pooled_obs = 0, pooled_exp = 0;
    for (std::size_t i = 0; i < observed.size(); ++i) {
        if (expected[i] < 5) {
            pooled_obs += observed[i];
            pooled_exp += expected[i];
            continue;
        }
        double d = observed[i] - expected[i];
        r.statistic += d * d / expected[i];
        ++r.dof;
    }
    if (pooled_exp > 5) {
        double d = pooled_obs - pooled_exp;
        r.statistic += d * d / pooled_exp;
        ++r.dof;
    } else if (pooled_obs > 20) {
        r.statistic = 1e30;  // samples where the pdf says there can be none
    }
    r.dof = std::max(1, r.dof - 1);
    r.p_value = chi_square_upper_tail(r.statistic, r.dof);
    return r;
}

}  // namespace yuz::test
