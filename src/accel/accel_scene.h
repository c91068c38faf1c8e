#pragma once
// The ray-tracing kernel: one Embree device, and a scene updated once per frame. Deforming
// meshes are refit when the pose moved little since the last full build and rebuilt when it
// moved a lot (a refit keeps the old tree shape, which slows traversal after big changes);
// rigid meshes are instances of scenes built once; eyes are exact spheres; hair strands are
// round linear curves that refit with the skin. Thread-safe for
// concurrent intersect/occluded calls between updates.

#include <cstdint>
#include <memory>
#include <span>

#include "accel/accel_input.h"
#include "accel/ray_query.h"

namespace yuz::accel {

enum class BuildPolicy {
    Auto,     // refit while the pose stays close to the last built one, else rebuild
    Refit,    // always refit when the topology allows it
    Rebuild,  // always build a new tree
};

struct BuildStats {
    bool refit = false;      // the update refit the previous tree instead of rebuilding
    double seconds = 0;      // wall time of the update (copy + commit)
    double pose_change = 0;  // max vertex move since the last rebuild / bounding diagonal
};

struct AccelOptions {
    BuildPolicy policy = BuildPolicy::Auto;
    // Auto rebuilds once any deforming vertex has moved more than this fraction of its mesh's
    // bounding-box diagonal since the last rebuild (see README "Benchmarks" for the measure).
    double rebuild_threshold = 0.05;
};

class AccelScene {
  public:
    explicit AccelScene(AccelOptions options = {});
    ~AccelScene();
    AccelScene(const AccelScene&) = delete;
    AccelScene& operator=(const AccelScene&) = delete;

    // Replaces the geometry with this frame's. Spans are copied; they need not outlive the call.
    BuildStats update(const GeometryInput& input);

    Hit intersect(const Ray& ray) const;
    // Up to kPacketSize rays traced together (Embree's packet traversal), each hit as
    // intersect() gives it: for coherent rays, such as one pixel's camera rays.
    static constexpr int kPacketSize = 8;
    void intersect_packet(const Ray* rays, int count, Hit* hits) const;
    bool occluded(const Ray& ray) const;
    // occluded() of the rays whose `active` is set, traced together: for coherent shadow rays,
    // such as those of one pixel's first vertices toward one distant light. blocked[k] is set
    // for every lane (false where inactive).
    void occluded_packet(const Ray* rays, const bool* active, int count, bool* blocked) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace yuz::accel
