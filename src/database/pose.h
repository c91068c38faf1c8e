#pragma once
// A pose of the face's controls as the database stores it: muscle contractions by name, the jaw
// angle and (for letters) the tongue. Letters, expressions and overlays are poses; a face state
// is their sum.

#include <map>
#include <optional>
#include <string>

#include "state/face_state.h"

namespace yuz {

struct Pose {
    std::map<std::string, double> muscles;  // absent = 0
    double jaw_degrees = 0;                 // positive opens the mouth
    std::optional<TongueShape> tongue;      // letters only; empty = the head's rest tongue
    bool operator==(const Pose&) const = default;
};

// A definition with a lowest and a highest intensity (7.1.2): level n of 1..10 is
// low + (high - low) * n / 10 for every parameter (SEED-NOTES: 0.3 / 1.3 at level 4 is 0.7).
struct LevelDefinition {
    Pose low, high;
};

Pose pose_at_level(const LevelDefinition& def, int level);

// Adds `pose` (muscles and jaw) into a face state. The tongue is not summed: a letter sets it.
void add_pose(FaceState& state, const Pose& pose, double weight = 1.0);

}  // namespace yuz
