#include "database/pose.h"

namespace yuz {

Pose pose_at_level(const LevelDefinition& def, int level) {
    const double t = static_cast<double>(level) / 10.0;
    Pose p;
    for (const auto& [name, low] : def.low.muscles) p.muscles[name] = low;
    for (const auto& [name, high] : def.high.muscles) p.muscles.try_emplace(name, 0.0);
    for (auto& [name, value] : p.muscles) {
        auto lo = def.low.muscles.find(name);
        auto hi = def.high.muscles.find(name);
        const double a = lo == def.low.muscles.end() ? 0.0 : lo->second;
        const double b = hi == def.high.muscles.end() ? 0.0 : hi->second;
        value = a + (b - a) * t;
    }
    p.jaw_degrees = def.low.jaw_degrees + (def.high.jaw_degrees - def.low.jaw_degrees) * t;
    return p;
}

void add_pose(FaceState& state, const Pose& pose, double weight) {
    for (const auto& [name, value] : pose.muscles) state.muscles[name] += value * weight;
    state.jaw_degrees += pose.jaw_degrees * weight;
}

}  // namespace yuz
