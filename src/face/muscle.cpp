#include "face/muscle.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace yuz {

std::optional<MuscleFormula> parse_muscle_formula(std::string_view text) {
    if (text == "waters1987") return MuscleFormula::Waters1987;
    if (text == "parke-waters-1996") return MuscleFormula::ParkeWaters1996;
    if (text == "smooth") return MuscleFormula::Smooth;
    return std::nullopt;
}

std::string_view muscle_formula_name(MuscleFormula formula) {
    switch (formula) {
        case MuscleFormula::Waters1987:
            return "waters1987";
        case MuscleFormula::ParkeWaters1996:
            return "parke-waters-1996";
        case MuscleFormula::Smooth:
            return "smooth";
    }
    return "parke-waters-1996";
}

std::string muscle_problem(const Muscle& m) {
    if (!(m.zone_degrees > 0 && m.zone_degrees < 180))
        return "the zone must be between 0 and 180 degrees";
    if (!(m.fall_start >= 0)) return "the fall start must not be negative";
    if (!(m.fall_finish > m.fall_start)) return "the fall finish must be beyond the fall start";
    if (!(m.clamp >= 0)) return "the clamp must not be negative";
    if (glm::length(m.insertion - m.attachment) <= 0)
        return "the attachment and the insertion are the same point";
    return {};
}

glm::vec3 muscle_displacement(const Muscle& m, const glm::vec3& p) {
    constexpr double kHalfPi = 1.57079632679489661923;
    // Double precision: the tests compare with hand-computed values to 1e-6.
    const glm::dvec3 v1(m.attachment), v2(m.insertion), pd(p);
    const glm::dvec3 to_p = pd - v1;
    const double distance = glm::length(to_p);
    const double axis_length = glm::length(v2 - v1);
    if (distance <= 0 || axis_length <= 0 || distance > m.fall_finish) return glm::vec3(0.0f);
    const double cos_alpha = glm::dot(to_p, v2 - v1) / (distance * axis_length);
    const double cos_theta = std::cos(glm::radians(static_cast<double>(m.zone_degrees)));
    if (cos_alpha < cos_theta) return glm::vec3(0.0f);
    const double rs = m.fall_start, rf = m.fall_finish;
    const glm::dvec3 towards_v1 = -to_p;

    if (m.formula == MuscleFormula::Waters1987) {
        // Radial fall-off: rises from V1 to the fall start, falls to zero at the fall finish.
        double r;
        if (distance < rs)
            r = std::cos((1.0 - distance / rs) * kHalfPi);
        else
            r = rf > rs ? std::cos((distance - rs) / (rf - rs) * kHalfPi) : 0.0;
        return glm::vec3(cos_alpha * r * towards_v1 / distance);
    }
    if (m.formula == MuscleFormula::Smooth) {
        // Value and slope reach zero on the zone's edge (t = 0) and at the fall finish (x = 1),
        // and the fall starts with zero slope, so the field has no kink anywhere.
        const double t = (cos_alpha - cos_theta) / (1.0 - cos_theta);
        const double angular = t * t * (3.0 - 2.0 * t);
        // The book's pull on the axis (as its factor below), so a head tuned for it keeps
        // its strengths.
        const double on_axis = cos_theta > 1e-6 ? 1.0 / cos_theta - 1.0 : std::sqrt(2.0) - 1.0;
        double g = 1.0;
        if (distance >= rs) {
            const double c = std::cos((distance - rs) / (rf - rs) * kHalfPi);
            g = c * c;
        }
        return glm::vec3(on_axis * angular * g * towards_v1);
    }
    // Parke-Waters 1996: flat inside the fall start, cosine fall-off to the finish, and an
    // angular factor that is zero on the zone's edge; proportional to D.
    double f = 1.0;
    if (distance >= rs) f = rf > rs ? std::cos((distance - rs) / (rf - rs) * kHalfPi) : 0.0;
    // The book's factor divides by cos(theta), which breaks for the thesis's 140-degree zones
    // of Orbicularis Oris (the book has none as wide as 90). For such zones the factor falls
    // linearly in cos(alpha) from the book's axis value for a 45-degree zone (sqrt 2 - 1) to
    // 0 on the edge.
    double angular;
    if (cos_theta > 1e-6)
        angular = cos_alpha / cos_theta - 1.0;
    else
        angular = (cos_alpha - cos_theta) / (1.0 - cos_theta) * (std::sqrt(2.0) - 1.0);
    return glm::vec3(angular * f * towards_v1);
}

}  // namespace yuz
