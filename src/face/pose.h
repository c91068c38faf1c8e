#pragma once
// Posing: a pure function of a head and a face state. Muscles (summed displacements prepared
// once per head), then the jaw, then the eyelids move the skin; smooth normals are recomputed;
// the lower teeth and the tongue ride on the jaw; the eyes turn with the gaze.

#include <memory>
#include <string>
#include <vector>

#include "face/head.h"
#include "face/loop_subdivision.h"
#include "face/posed_head.h"
#include "state/face_state.h"

namespace yuz {

// Loop subdivision of a head's face and tongue, built once for a level (refinement topology
// depends only on the head), reusable across poses and threads.
struct HeadRefinement {
    int levels = 0;
    std::unique_ptr<LoopRefiner> face, tongue;
};
HeadRefinement make_refinement(const Head& head, int levels);

struct PoseOptions {
    // Loop subdivision levels for the face and the tongue; 0 is the exact construction.
    int refine = 0;
    // If set (and of `refine` levels), used instead of building the refinement per call.
    const HeadRefinement* refinement = nullptr;
    // A state naming a muscle the head lacks is an InputError unless this is set; then the
    // muscle is ignored (see unknown_muscles() to warn about it).
    bool lenient_muscles = false;
};

// The names in state.muscles that `head` has no muscle for.
std::vector<std::string> unknown_muscles(const Head& head, const FaceState& state);

// The contraction of each of the head's muscles (parallel to head.muscles), clamped to
// [-clamp, clamp].
std::vector<float> resolve_contractions(const Head& head, const FaceState& state,
                                        bool lenient_muscles);

PosedHead pose(const Head& head, const FaceState& state, const PoseOptions& options = {});

// The jaw angle actually applied (clamped to 0..max_degrees; 0 without a jaw).
float applied_jaw_degrees(const Head& head, const FaceState& state);

}  // namespace yuz
