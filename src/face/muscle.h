#pragma once
// Linear muscles (thesis 4.3; Waters 1987; Parke & Waters 1996). A muscle runs from its
// attachment to bone V1 (the apex of its cone of influence; never moves) to its insertion into
// the skin V2, and pulls mesh nodes inside the cone towards V1.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "core/file_loc.h"
#include "face/region_tag.h"
#include "face/side.h"

namespace yuz {

enum class MuscleFormula {
    // The thesis's text (Waters, SIGGRAPH 1987): P' = P + k a r (V1 - P)/|V1 - P|.
    Waters1987,
    // The book's software (Parke & Waters 1996, Appendix 1), for which the classic muscle.dat
    // is tuned: P' = P + k (cos(alpha)/cos(theta) - 1) f(D) (V1 - P).
    ParkeWaters1996,
    // Not in the thesis: Parke-Waters's pull on the axis, but with fall-offs whose value and
    // slope both reach zero where the field ends, so a contraction bends the skin there
    // without a crease (both classic formulas' fields stop with a kink, and a kink in the
    // displacement is a kink in the skin: a line in its shading). With t = (cos(alpha) -
    // cos(theta)) / (1 - cos(theta)) (1 on the axis, 0 on the zone's edge) and x = (D - Rs) /
    // (Rf - Rs): P' = P + k A smoothstep(t) g(x) (V1 - P), where A is the book's axis factor
    // 1/cos(theta) - 1 (sqrt 2 - 1 for zones of 90 degrees or more, as the
    // Parke-Waters factor's), and g is 1 inside the
    // fall start and cos^2(x pi/2) from it to the finish.
    Smooth,
};

std::optional<MuscleFormula> parse_muscle_formula(std::string_view text);
std::string_view muscle_formula_name(MuscleFormula formula);

struct Muscle {
    std::string name;
    glm::vec3 attachment{0.0f};  // V1
    glm::vec3 insertion{0.0f};   // V2
    float fall_start = 0;        // Rs
    float fall_finish = 0;       // Rf
    float zone_degrees = 0;      // theta: half-angle of the cone of influence
    float clamp = 1;             // |contraction| never exceeds this
    ActionTag tag = ActionTag::Both;
    MuscleFormula formula = MuscleFormula::ParkeWaters1996;
    // A lower lid's raiser: as that eye blinks the muscle relaxes (fully when the eye is
    // closed), so the upper lid, which closes onto the lower lid at rest, meets it there.
    std::optional<Side> yields_to_blink;
    FileLoc loc;  // where it was defined, for messages
};

// What is wrong with a muscle's parameters ("" if nothing): zone outside (0, 180) degrees,
// fall finish not beyond the fall start, a negative clamp, attachment = insertion.
std::string muscle_problem(const Muscle& muscle);

// The displacement of mesh node p for a unit contraction (k = 1): zero outside the cone, beyond
// the fall finish, or at V1 itself. All the formulas are linear in k, so a contraction k moves p
// by k times this.
glm::vec3 muscle_displacement(const Muscle& muscle, const glm::vec3& p);

}  // namespace yuz
