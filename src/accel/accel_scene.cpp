#include "accel/accel_scene.h"

#include <embree3/rtcore.h>
#include <emmintrin.h>
#include <fmt/core.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <glm/geometric.hpp>

#include "core/hash.h"

namespace yuz::accel {
namespace {

void check_device(RTCDevice device, const char* what) {
    RTCError error = rtcGetDeviceError(device);
    if (error != RTC_ERROR_NONE) {
        throw std::runtime_error(
            fmt::format("Embree: {} failed (error {})", what, static_cast<int>(error)));
    }
}

std::uint64_t hash_bytes(const void* data, std::size_t size, std::uint64_t h) {
    // 8 bytes at a time; the tail byte by byte. Only used to recognise unchanged rigid parts.
    const auto* bytes = static_cast<const unsigned char*>(data);
    std::size_t i = 0;
    for (; i + 8 <= size; i += 8) {
        std::uint64_t word;
        std::memcpy(&word, bytes + i, 8);
        h = hash_combine(h, word);
    }
    for (; i < size; ++i) h = hash_combine(h, bytes[i]);
    return hash_combine(h, size);
}

double bounding_diagonal(std::span<const glm::vec3> p) {
    if (p.empty()) return 0;
    glm::vec3 lo = p[0], hi = p[0];
    for (const glm::vec3& q : p) {
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    return glm::length(hi - lo);
}

// Largest vertex move between two poses, over the bounding diagonal of the reference.
double relative_change(std::span<const glm::vec3> now, const std::vector<glm::vec3>& ref,
                       double diagonal) {
    float worst = 0;
    for (std::size_t i = 0; i < now.size(); ++i) {
        glm::vec3 d = now[i] - ref[i];
        worst = std::max(worst, glm::dot(d, d));
    }
    return diagonal > 0 ? std::sqrt(static_cast<double>(worst)) / diagonal : 0;
}

void fill_triangles(RTCGeometry geom, std::span<const glm::uvec3> triangles) {
    void* index = rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                          sizeof(glm::uvec3), triangles.size());
    std::memcpy(index, triangles.data(), triangles.size_bytes());
}

void fill_vertices(RTCGeometry geom, const TriangleMeshInput& mesh, bool allocate) {
    for (std::size_t step = 0; step < mesh.positions.size(); ++step) {
        std::span<const glm::vec3> p = mesh.positions[step];
        void* dst = allocate ? rtcSetNewGeometryBuffer(
                                   geom, RTC_BUFFER_TYPE_VERTEX, static_cast<unsigned>(step),
                                   RTC_FORMAT_FLOAT3, sizeof(glm::vec3), p.size())
                             : rtcGetGeometryBufferData(geom, RTC_BUFFER_TYPE_VERTEX,
                                                        static_cast<unsigned>(step));
        std::memcpy(dst, p.data(), p.size_bytes());
        if (!allocate) {
            rtcUpdateGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, static_cast<unsigned>(step));
        }
    }
}

void fill_points(RTCGeometry geom, const std::vector<std::span<const glm::vec4>>& steps,
                 bool allocate) {
    for (std::size_t step = 0; step < steps.size(); ++step) {
        std::span<const glm::vec4> p = steps[step];
        auto slot = static_cast<unsigned>(step);
        void* dst = allocate
                        ? rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, slot,
                                                  RTC_FORMAT_FLOAT4, sizeof(glm::vec4), p.size())
                        : rtcGetGeometryBufferData(geom, RTC_BUFFER_TYPE_VERTEX, slot);
        std::memcpy(dst, p.data(), p.size_bytes());
        if (!allocate) rtcUpdateGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, slot);
    }
}

std::uint64_t curve_topology(const CurveSetInput& c, int steps) {
    std::uint64_t h =
        hash_values(c.points.empty() ? 0 : c.points[0].size(), c.segments.size(), steps);
    h = hash_bytes(c.segments.data(), c.segments.size_bytes(), h);
    return hash_bytes(c.flags.data(), c.flags.size_bytes(), h);
}

}  // namespace

struct AccelScene::Impl {
    struct MeshSlot {
        RTCGeometry geometry = nullptr;  // deforming mesh in the top scene, or the instance
        RTCScene child = nullptr;        // rigid: the object-space scene the instance places
        std::uint64_t topology = 0;      // vertex/triangle counts, steps, indices (and rigid data)
        std::vector<glm::vec3> reference;  // deforming: step-0 positions at the last rebuild
        double diagonal = 0;
    };

    AccelOptions options;
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::vector<MeshSlot> meshes;
    std::vector<RTCGeometry> sphere_sets;
    struct CurveSlot {
        RTCGeometry geometry = nullptr;
        std::uint64_t topology = 0;
    };
    std::vector<CurveSlot> curve_sets;
    bool refit_scene = false;  // scene built with LOW quality and REFIT geometries

    void release_scene() {
        for (MeshSlot& m : meshes) {
            if (m.geometry) rtcReleaseGeometry(m.geometry);
            if (m.child) rtcReleaseScene(m.child);
        }
        meshes.clear();
        for (RTCGeometry g : sphere_sets) rtcReleaseGeometry(g);
        sphere_sets.clear();
        release_curves();
        if (scene) rtcReleaseScene(scene);
        scene = nullptr;
    }

    void release_curves() {
        for (CurveSlot& c : curve_sets) rtcReleaseGeometry(c.geometry);
        curve_sets.clear();
    }

    static std::uint64_t topology_of(const TriangleMeshInput& m, int steps) {
        std::uint64_t h = hash_values(m.positions.empty() ? 0 : m.positions[0].size(),
                                      m.triangles.size(), steps, m.rigid ? 1 : 0);
        h = hash_bytes(m.triangles.data(), m.triangles.size_bytes(), h);
        if (m.rigid && !m.positions.empty()) {
            h = hash_bytes(m.positions[0].data(), m.positions[0].size_bytes(), h);
        }
        return h;
    }

    RTCGeometry new_deforming(const TriangleMeshInput& m, int steps, bool refit) {
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        rtcSetGeometryTimeStepCount(g, static_cast<unsigned>(steps));
        rtcSetGeometryBuildQuality(g, refit ? RTC_BUILD_QUALITY_REFIT : RTC_BUILD_QUALITY_MEDIUM);
        fill_triangles(g, m.triangles);
        fill_vertices(g, m, true);
        rtcCommitGeometry(g);
        return g;
    }

    void set_instance(MeshSlot& slot, const TriangleMeshInput& m, int steps) {
        if (!slot.geometry) {
            slot.geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
            rtcSetGeometryInstancedScene(slot.geometry, slot.child);
            rtcSetGeometryTimeStepCount(slot.geometry, static_cast<unsigned>(steps));
        }
        for (int step = 0; step < steps; ++step) {
            rtcSetGeometryTransform(slot.geometry, static_cast<unsigned>(step),
                                    RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR,
                                    &m.transforms[static_cast<std::size_t>(step)][0][0]);
        }
        rtcCommitGeometry(slot.geometry);
    }

    RTCScene new_child(const TriangleMeshInput& m) {
        RTCScene child = rtcNewScene(device);
        rtcSetSceneBuildQuality(child, RTC_BUILD_QUALITY_HIGH);
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        fill_triangles(g, m.triangles);
        TriangleMeshInput one = m;
        one.positions.resize(1);
        fill_vertices(g, one, true);
        rtcCommitGeometry(g);
        rtcAttachGeometryByID(child, g, 0);
        rtcReleaseGeometry(g);
        rtcCommitScene(child);
        return child;
    }

    RTCGeometry new_spheres(const SphereSetInput& s, int steps) {
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        rtcSetGeometryTimeStepCount(g, static_cast<unsigned>(steps));
        for (int step = 0; step < steps; ++step) {
            std::span<const glm::vec4> p = s.spheres[static_cast<std::size_t>(step)];
            void* dst =
                rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, static_cast<unsigned>(step),
                                        RTC_FORMAT_FLOAT4, sizeof(glm::vec4), p.size());
            std::memcpy(dst, p.data(), p.size_bytes());
        }
        rtcCommitGeometry(g);
        return g;
    }

    RTCGeometry new_curves(const CurveSetInput& c, int steps) {
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE);
        rtcSetGeometryTimeStepCount(g, static_cast<unsigned>(steps));
        // Hair is rebuilt with the fast builder every frame rather than refit: for the default
        // head's 180,000 segments that took half the time of a refit (53 against 100 ms) and
        // of a medium-quality build, with no slower traversal measured.
        rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_LOW);
        void* index = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT,
                                              sizeof(std::uint32_t), c.segments.size());
        std::memcpy(index, c.segments.data(), c.segments.size_bytes());
        void* flags = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_FLAGS, 0, RTC_FORMAT_UCHAR,
                                              sizeof(std::uint8_t), c.flags.size());
        std::memcpy(flags, c.flags.data(), c.flags.size_bytes());
        fill_points(g, c.points, true);
        rtcCommitGeometry(g);
        return g;
    }

    void validate(const GeometryInput& in) const {
        if (in.time_steps < 1) throw std::invalid_argument("accel: time_steps must be >= 1");
        auto steps = static_cast<std::size_t>(in.time_steps);
        for (const TriangleMeshInput& m : in.meshes) {
            if (m.rigid ? (m.positions.size() != 1 || m.transforms.size() != steps)
                        : m.positions.size() != steps) {
                throw std::invalid_argument("accel: mesh steps do not match time_steps");
            }
            for (const auto& p : m.positions) {
                if (p.size() != m.positions[0].size()) {
                    throw std::invalid_argument("accel: vertex count differs between steps");
                }
            }
            for (const glm::uvec3& t : m.triangles) {
                std::size_t n = m.positions[0].size();
                if (t.x >= n || t.y >= n || t.z >= n) {
                    throw std::invalid_argument("accel: triangle index out of range");
                }
            }
        }
        for (const SphereSetInput& s : in.sphere_sets) {
            if (s.spheres.size() != steps) {
                throw std::invalid_argument("accel: sphere steps do not match time_steps");
            }
        }
        for (const CurveSetInput& c : in.curve_sets) {
            if (c.points.size() != steps) {
                throw std::invalid_argument("accel: curve steps do not match time_steps");
            }
            if (c.flags.size() != c.segments.size()) {
                throw std::invalid_argument("accel: curve flags do not match the segments");
            }
            for (const auto& p : c.points) {
                if (p.size() != c.points[0].size()) {
                    throw std::invalid_argument("accel: curve point count differs between steps");
                }
            }
            for (std::uint32_t first : c.segments) {
                if (std::size_t{first} + 1 >= c.points[0].size()) {
                    throw std::invalid_argument("accel: curve segment index out of range");
                }
            }
        }
    }

    // Can this frame refit the current scene? Same meshes, same topology, small pose change.
    bool can_refit(const GeometryInput& in, double& change) const {
        change = 0;
        if (!scene || !refit_scene || in.meshes.size() != meshes.size() ||
            in.sphere_sets.size() != sphere_sets.size() ||
            in.curve_sets.size() != curve_sets.size()) {
            change = 1;
            return false;
        }
        for (std::size_t c = 0; c < in.curve_sets.size(); ++c) {
            if (curve_topology(in.curve_sets[c], in.time_steps) != curve_sets[c].topology) {
                change = 1;
                return false;
            }
        }
        for (std::size_t i = 0; i < in.meshes.size(); ++i) {
            if (topology_of(in.meshes[i], in.time_steps) != meshes[i].topology) {
                change = 1;
                return false;
            }
            if (!in.meshes[i].rigid) {
                for (const auto& p : in.meshes[i].positions) {
                    change = std::max(change,
                                      relative_change(p, meshes[i].reference, meshes[i].diagonal));
                }
            }
        }
        if (options.policy == BuildPolicy::Refit) return true;
        return change <= options.rebuild_threshold;
    }

    void refit(const GeometryInput& in) {
        for (std::size_t i = 0; i < in.meshes.size(); ++i) {
            const TriangleMeshInput& m = in.meshes[i];
            if (m.rigid) {
                set_instance(meshes[i], m, in.time_steps);
            } else {
                fill_vertices(meshes[i].geometry, m, false);
                rtcCommitGeometry(meshes[i].geometry);
            }
        }
        for (std::size_t s = 0; s < in.sphere_sets.size(); ++s) {
            for (int step = 0; step < in.time_steps; ++step) {
                auto src = in.sphere_sets[s].spheres[static_cast<std::size_t>(step)];
                void* dst = rtcGetGeometryBufferData(sphere_sets[s], RTC_BUFFER_TYPE_VERTEX,
                                                     static_cast<unsigned>(step));
                std::memcpy(dst, src.data(), src.size_bytes());
                rtcUpdateGeometryBuffer(sphere_sets[s], RTC_BUFFER_TYPE_VERTEX,
                                        static_cast<unsigned>(step));
            }
            rtcCommitGeometry(sphere_sets[s]);
        }
        // Hair follows the skin it grows on: when the skin refits, so do the strands.
        for (std::size_t c = 0; c < in.curve_sets.size(); ++c) {
            fill_points(curve_sets[c].geometry, in.curve_sets[c].points, false);
            rtcCommitGeometry(curve_sets[c].geometry);
        }
        rtcCommitScene(scene);
    }

    void rebuild(const GeometryInput& in) {
        // Rigid parts whose object-space mesh is unchanged keep their child scene.
        std::vector<MeshSlot> old = std::move(meshes);
        meshes.clear();
        for (RTCGeometry g : sphere_sets) rtcReleaseGeometry(g);
        sphere_sets.clear();
        release_curves();
        if (scene) rtcReleaseScene(scene);

        refit_scene = options.policy != BuildPolicy::Rebuild;
        scene = rtcNewScene(device);
        // Embree honours per-geometry REFIT only under a LOW-quality, dynamic scene.
        rtcSetSceneFlags(scene, refit_scene ? RTC_SCENE_FLAG_DYNAMIC : RTC_SCENE_FLAG_NONE);
        rtcSetSceneBuildQuality(scene,
                                refit_scene ? RTC_BUILD_QUALITY_LOW : RTC_BUILD_QUALITY_MEDIUM);

        auto id = [](std::size_t i) { return static_cast<unsigned>(i); };
        for (std::size_t i = 0; i < in.meshes.size(); ++i) {
            const TriangleMeshInput& m = in.meshes[i];
            MeshSlot slot;
            slot.topology = topology_of(m, in.time_steps);
            if (m.rigid) {
                if (i < old.size() && old[i].child && old[i].topology == slot.topology) {
                    slot.child = old[i].child;
                    old[i].child = nullptr;
                } else {
                    slot.child = new_child(m);
                }
                set_instance(slot, m, in.time_steps);
            } else {
                slot.geometry = new_deforming(m, in.time_steps, refit_scene);
                slot.reference.assign(m.positions[0].begin(), m.positions[0].end());
                slot.diagonal = bounding_diagonal(m.positions[0]);
            }
            rtcAttachGeometryByID(scene, slot.geometry, id(i));
            meshes.push_back(std::move(slot));
        }
        for (MeshSlot& m : old) {
            if (m.geometry) rtcReleaseGeometry(m.geometry);
            if (m.child) rtcReleaseScene(m.child);
        }
        for (std::size_t s = 0; s < in.sphere_sets.size(); ++s) {
            RTCGeometry g = new_spheres(in.sphere_sets[s], in.time_steps);
            rtcAttachGeometryByID(scene, g, id(in.meshes.size() + s));
            sphere_sets.push_back(g);
        }
        const std::size_t first_curve_id = in.meshes.size() + in.sphere_sets.size();
        for (std::size_t c = 0; c < in.curve_sets.size(); ++c) {
            CurveSlot slot;
            slot.geometry = new_curves(in.curve_sets[c], in.time_steps);
            slot.topology = curve_topology(in.curve_sets[c], in.time_steps);
            rtcAttachGeometryByID(scene, slot.geometry, id(first_curve_id + c));
            curve_sets.push_back(slot);
        }
        rtcCommitScene(scene);
    }
};

AccelScene::AccelScene(AccelOptions options) : impl_(std::make_unique<Impl>()) {
    impl_->options = options;
    impl_->device = rtcNewDevice(nullptr);
    if (!impl_->device) throw std::runtime_error("Embree: could not create a device");
    if (!rtcGetDeviceProperty(impl_->device, RTC_DEVICE_PROPERTY_POINT_GEOMETRY_SUPPORTED)) {
        rtcReleaseDevice(impl_->device);
        throw std::runtime_error("Embree was built without point (sphere) geometry");
    }
}

AccelScene::~AccelScene() {
    impl_->release_scene();
    rtcReleaseDevice(impl_->device);
}

BuildStats AccelScene::update(const GeometryInput& input) {
    impl_->validate(input);
    auto start = std::chrono::steady_clock::now();
    BuildStats stats;
    if (impl_->options.policy != BuildPolicy::Rebuild &&
        impl_->can_refit(input, stats.pose_change)) {
        impl_->refit(input);
        stats.refit = true;
    } else {
        impl_->rebuild(input);
    }
    check_device(impl_->device, stats.refit ? "refit" : "build");
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return stats;
}

namespace {

// The ray is written as four 16-byte stores: Embree reads it back as 16-byte vectors at once,
// and a vector load of a line written by scalar stores waits until they retire (a stall of
// about a dozen cycles on every ray).
void to_embree(const Ray& r, RTCRay& e) {
    static_assert(sizeof(RTCRay) == 48 && alignof(RTCRay) >= 16);
    auto* out = reinterpret_cast<float*>(&e);
    _mm_store_ps(out, _mm_setr_ps(r.origin.x, r.origin.y, r.origin.z, r.tnear));
    _mm_store_ps(out + 4, _mm_setr_ps(r.direction.x, r.direction.y, r.direction.z, r.time));
    // tfar, every mask bit, id 0, flags 0
    _mm_store_si128(reinterpret_cast<__m128i*>(out + 8),
                    _mm_setr_epi32(std::bit_cast<int>(r.tfar), -1, 0, 0));
}

// A packet's rays start from one point toward one pixel (or one hit point toward one light):
// Embree is told so, and traces them together.
RTCIntersectContext coherent_context() {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    return context;
}

// Writes `ray` into lane k of a packet.
void put_lane(RTCRay8& r, int k, const Ray& ray) {
    r.org_x[k] = ray.origin.x;
    r.org_y[k] = ray.origin.y;
    r.org_z[k] = ray.origin.z;
    r.dir_x[k] = ray.direction.x;
    r.dir_y[k] = ray.direction.y;
    r.dir_z[k] = ray.direction.z;
    r.tnear[k] = ray.tnear;
    r.tfar[k] = ray.tfar;
    r.time[k] = ray.time;
    r.mask[k] = 0xffffffffu;
    r.id[k] = static_cast<unsigned>(k);
    r.flags[k] = 0;
}

// The kernel's hit record in the input's terms (geometry IDs: meshes, then spheres, then curves),
// written field by field where the caller keeps it: a Hit built aside and copied over is read
// back as 16-byte vectors right after its scalar stores, which stalls (see to_embree).
void fill_hit(Hit& hit, unsigned geom_id, unsigned inst_id, unsigned prim_id, float t, float u,
              float v, glm::vec3 ng, std::size_t mesh_count, std::size_t sphere_count) {
    hit = Hit{};
    if (geom_id == RTC_INVALID_GEOMETRY_ID) return;
    unsigned id = inst_id != RTC_INVALID_GEOMETRY_ID ? inst_id : geom_id;
    const std::size_t sphere_end = mesh_count + sphere_count;
    if (id < mesh_count) {
        hit.kind = HitKind::Mesh;
        hit.index = id;
    } else if (id < sphere_end) {
        hit.kind = HitKind::Sphere;
        hit.index = static_cast<std::uint32_t>(id - mesh_count);
    } else {
        hit.kind = HitKind::Curve;
        hit.index = static_cast<std::uint32_t>(id - sphere_end);
        hit.ng = ng;
    }
    hit.primitive = prim_id;
    hit.t = t;
    hit.u = u;
    hit.v = v;
}

}  // namespace

Hit AccelScene::intersect(const Ray& ray) const {
    // Every return is of `hit`, so it is built in the caller's place: with a second return of a
    // temporary GCC built it aside and copied it out, a 16-byte reload of scalar stores.
    Hit hit;
    if (!impl_->scene) return hit;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh;
    to_embree(ray, rh.ray);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(impl_->scene, &context, &rh);
    fill_hit(hit, rh.hit.geomID, rh.hit.instID[0], rh.hit.primID, rh.ray.tfar, rh.hit.u, rh.hit.v,
             {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z}, impl_->meshes.size(),
             impl_->sphere_sets.size());
    return hit;
}

void AccelScene::intersect_packet(const Ray* rays, int count, Hit* hits) const {
    if (count <= 0) return;
    if (!impl_->scene) {
        std::fill(hits, hits + count, Hit{});
        return;
    }
    RTCIntersectContext context = coherent_context();
    alignas(32) int valid[kPacketSize];
    alignas(32) RTCRayHit8 rh;
    for (int k = 0; k < kPacketSize; ++k) {
        valid[k] = k < count ? -1 : 0;
        put_lane(rh.ray, k, rays[std::min(k, count - 1)]);
        rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect8(valid, impl_->scene, &context, &rh);
    for (int k = 0; k < count; ++k) {
        fill_hit(hits[k], rh.hit.geomID[k], rh.hit.instID[0][k], rh.hit.primID[k], rh.ray.tfar[k],
                 rh.hit.u[k], rh.hit.v[k], {rh.hit.Ng_x[k], rh.hit.Ng_y[k], rh.hit.Ng_z[k]},
                 impl_->meshes.size(), impl_->sphere_sets.size());
    }
}

void AccelScene::occluded_packet(const Ray* rays, const bool* active, int count,
                                 bool* blocked) const {
    std::fill(blocked, blocked + count, false);
    if (count <= 0 || !impl_->scene) return;
    RTCIntersectContext context = coherent_context();
    alignas(32) int valid[kPacketSize];
    alignas(32) RTCRay8 r;
    for (int k = 0; k < kPacketSize; ++k) {
        valid[k] = k < count && active[k] ? -1 : 0;
        put_lane(r, k, rays[std::min(k, count - 1)]);
    }
    rtcOccluded8(valid, impl_->scene, &context, &r);
    for (int k = 0; k < count; ++k) blocked[k] = active[k] && r.tfar[k] < 0;
}

bool AccelScene::occluded(const Ray& ray) const {
    if (!impl_->scene) return false;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r;
    to_embree(ray, r);
    rtcOccluded1(impl_->scene, &context, &r);
    return r.tfar < 0;  // Embree sets tfar to -inf on a hit
}

}  // namespace yuz::accel
