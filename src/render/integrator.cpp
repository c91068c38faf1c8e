#include "render/integrator.h"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "render/bsdf.h"
#include "render/subsurface.h"
#include "render/surface.h"

namespace yuz::render {
namespace {

struct AreaHit {
    const Light* light = nullptr;
    float t = std::numeric_limits<float>::infinity();
};

// The light of the infinite, non-delta lights along a ray that left the scene, one call of
// add(radiance, pdf) a light (pdf: the light sampler's, for MIS; n: where the ray left).
template <class Add>
void for_each_escaped_light(const FrameScene& scene, const accel::Ray& ray, const glm::vec3& n,
                            Add&& add) {
    for (const Light& l : scene.lights) {
        if (!l.infinite() || l.delta()) continue;
        float pdf;
        Color Le = l.radiance_toward(ray.origin, n, ray.direction, &pdf);
        if (Le != Color(0.0f)) add(Le, pdf);
    }
}

AreaHit nearest_area_light(const FrameScene& scene, const accel::Ray& ray) {
    AreaHit best;
    for (const Light& l : scene.lights) {
        if (l.infinite()) continue;
        if (auto t = l.intersect(ray.origin, ray.direction); t && *t < best.t) {
            best.light = &l;
            best.t = *t;
        }
    }
    return best;
}

// A reflection must stay on the side of the real surface it started from; only the wrapped
// diffuse lobe may pass behind it (a stand-in for light scattered under the skin).
bool side_allowed(const SurfacePoint& sp, const glm::vec3& wi, const Material& m) {
    return glm::dot(wi, sp.ng) > 0 || m.wrap > 0;
}

// Whether a light's sample can light the surface at all, before its BSDF value and its
// shadow ray are asked for.
bool may_light(const SurfacePoint& sp, const LightSample& ls, const Material& m) {
    return ls.pdf > 0 && ls.radiance != Color(0.0f) && side_allowed(sp, ls.wi, m);
}

// Where light that went under the skin comes out: a white Lambert surface, the colour and
// the share of energy being in the path's weight already.
const Material& exit_lambert() {
    static const Material m = [] {
        Material w;
        w.name = "subsurface_exit";
        w.albedo = Color(1.0f);
        w.specular = 0;
        return w;
    }();
    return m;
}

// The bench's ray recording and --debug-pixel's lines, kept out of line: trace_path inlines
// everything else it calls.
[[gnu::noinline]] void record_ray(std::vector<RecordedRay>& record, const accel::Ray& ray,
                                  bool shadow) {
    record.push_back({ray, shadow});
}
[[gnu::noinline]] void log_escaped(std::FILE* log, int depth) {
    fmt::print(log, "  vertex {}: escaped\n", depth);
}
[[gnu::noinline]] void log_vertex(std::FILE* log, int depth, const SurfacePoint& sp,
                                  const Material& material, const Color& beta) {
    fmt::print(log,
               "  vertex {}: p ({:.4f} {:.4f} {:.4f}) ns ({:.3f} {:.3f} {:.3f}) {} beta "
               "({:.4g} {:.4g} {:.4g})\n",
               depth, sp.p.x, sp.p.y, sp.p.z, sp.ns.x, sp.ns.y, sp.ns.z, material.name, beta.r,
               beta.g, beta.b);
}

}  // namespace

// Flattened: the surface point, BSDF, lights and sampler are inlined into the path loop (the
// same translation unit, see CMakeLists.txt), which GCC otherwise left as calls that pass glm
// vectors through the stack.
[[gnu::flatten]] std::uint32_t prepare_first_vertices(const TraceContext& ctx,
                                                      const accel::Ray* camera_rays,
                                                      const accel::Hit* camera_hits,
                                                      const bool* use, int count,
                                                      FirstVertex* first) {
    constexpr int kPacket = accel::AccelScene::kPacketSize;
    const FrameScene& scene = *ctx.scene;
    bool lit[kPacket] = {};
    for (int k = 0; k < count; ++k) {
        first[k].shadow_known = first[k].shadow_blocked = 0;
        if (!use[k] || !camera_hits[k].hit()) continue;
        SurfacePoint& sp = first[k].sp;
        sp = surface_point(scene, camera_hits[k], camera_rays[k]);
        // As trace_path does at every vertex (so its test there finds nothing left to change).
        if (glm::dot(-camera_rays[k].direction, sp.ns) <= 1e-4f) sp.ns = sp.ng;
        const Material& m = scene.materials[sp.material];
        lit[k] = !(m.scatters_below() && camera_hits[k].kind == accel::HitKind::Mesh);
    }
    std::uint32_t traced = 0;
    if (ctx.settings.strategy == Strategy::BsdfOnly) return traced;
    const std::size_t lights = std::min<std::size_t>(scene.lights.size(), 32);
    for (std::size_t i = 0; i < lights; ++i) {
        const Light& light = scene.lights[i];
        if (!light.delta()) continue;
        accel::Ray shadows[kPacket];
        bool active[kPacket] = {}, blocked[kPacket];
        int n = 0;
        for (int k = 0; k < count; ++k) {
            if (!lit[k]) continue;
            const SurfacePoint& sp = first[k].sp;
            // The tests trace_path makes before it traces this ray, but the BSDF's value: a
            // ray traced here that the path then does not ask for is only wasted, and one not
            // traced here the path traces itself.
            const LightSample ls = light.sample(sp.lifted, sp.ns, glm::vec2(0.0f));
            const Material& m = scene.materials[sp.material];
            if (!may_light(sp, ls, m) || (glm::dot(ls.wi, sp.ns) <= 0 && m.wrap <= 0)) {
                continue;
            }
            shadows[k] = spawn_shadow_ray(sp, ls.wi, ls.distance, camera_rays[k].time);
            active[k] = true;
            ++n;
        }
        if (n == 0) continue;
        ctx.accel->occluded_packet(shadows, active, count, blocked);
        traced += static_cast<std::uint32_t>(n);
        for (int k = 0; k < count; ++k) {
            if (!active[k]) continue;
            first[k].shadow_known |= 1u << i;
            if (blocked[k]) first[k].shadow_blocked |= 1u << i;
        }
    }
    return traced;
}

[[gnu::flatten]] PathResult trace_path(const TraceContext& ctx, const accel::Ray& camera_ray,
                                       PixelSampler& sampler, const accel::Hit* first_hit,
                                       const FirstVertex* first) {
    const FrameScene& scene = *ctx.scene;
    const IntegratorSettings& settings = ctx.settings;
    const bool use_nee = settings.strategy != Strategy::BsdfOnly;
    const bool use_hits = settings.strategy != Strategy::LightOnly;

    PathResult result;
    Color beta(1.0f);
    Color split_diffuse(0.0f), split_specular(0.0f);  // first-vertex lobe fractions
    accel::Ray ray = camera_ray;
    float prev_pdf = 0;                            // pdf of the BSDF sample that made `ray`
    glm::vec3 prev_normal = camera_ray.direction;  // shading normal where `ray` left (lights' pdf)
    const bool split = ctx.split_lobes;
    auto add = [&](int depth, const Color& c) {
        result.radiance += c;
        if (split && depth >= 1) {
            result.diffuse += c * split_diffuse;
            result.specular += c * split_specular;
        }
    };
    // Emission found by a BSDF-sampled ray, weighted against the light sampler.
    auto emitted_weight = [&](int depth, float light_pdf) {
        if (depth == 0) return 1.0f;
        if (!use_hits) return 0.0f;
        if (!use_nee) return 1.0f;
        return power_heuristic(prev_pdf, light_pdf);
    };

    for (int depth = 0;; ++depth) {
        // The kernel's answer is returned straight into `hit`: a returned Hit copied over is
        // read back as 16-byte vectors right after its scalar stores, which stalls.
        const accel::Hit hit = [&] {
            if (depth == 0 && first_hit) return *first_hit;
            return ctx.accel->intersect(ray);
        }();
        ++result.rays;
        if (ctx.record) record_ray(*ctx.record, ray, false);
        float t_hit = hit.hit() ? hit.t : std::numeric_limits<float>::infinity();
        AreaHit area = ctx.area_lights ? nearest_area_light(scene, ray) : AreaHit{};
        if (area.light && area.t < t_hit) {
            float pdf;
            Color Le = area.light->radiance_toward(ray.origin, prev_normal, ray.direction, &pdf);
            add(depth, beta * Le * emitted_weight(depth, pdf));
            if (depth == 0) result.hit = true;
            break;
        }
        if (!hit.hit()) {
            for_each_escaped_light(scene, ray, prev_normal, [&](const Color& Le, float pdf) {
                add(depth, beta * Le * emitted_weight(depth, pdf));
            });
            if (ctx.log) log_escaped(ctx.log, depth);
            break;
        }

        SurfacePoint sp = depth == 0 && first ? first->sp : surface_point(scene, hit, ray);
        // Shadow rays of this vertex traced already, in the pixel's packet.
        const std::uint32_t shadow_known = depth == 0 && first ? first->shadow_known : 0;
        const Material* material = &scene.materials[sp.material];
        glm::vec3 wo = -ray.direction;
        // A shading normal bent away from the viewer cannot shade: fall back to the true one.
        if (glm::dot(wo, sp.ns) <= 1e-4f) sp.ns = sp.ng;
        Frame frame(sp.ns);
        Bsdf bsdf(*material, frame.to_local(wo), sp.tint, sp.coat);
        if (depth == 0) {
            result.hit = result.surface = true;
            result.albedo = bsdf.albedo();
            result.normal = sp.ns;
            result.position = sp.p;
            result.part = sp.part;
            result.material = sp.material;
        }
        bool last = depth + 1 >= settings.max_depth;

        // Next-event estimation: every light, each with its own 2D sample and shadow ray. Picking
        // one light at random instead saves rays but turns a dominant light (the sun) into
        // either twice its light or none, which is most of the noise of a sunlit frame.
        // pdf_scale: the chance that the BSDF sample taken at this vertex is b's (MIS weighs
        // the light's density against the BSDF's times that chance).
        auto direct_light = [&](const SurfacePoint& at, const Frame& fr, const Bsdf& b,
                                const Material& m, const Color& weight, float pdf_scale) {
            for (std::size_t li = 0; li < scene.lights.size(); ++li) {
                const Light& light = scene.lights[li];
                // A delta light has one direction: its pair of dimensions is passed over.
                const glm::vec2 u_light_pos = sampler.get_2d_if(!light.delta());
                if (!use_nee) continue;
                LightSample ls = light.sample(at.lifted, at.ns, u_light_pos);
                if (!may_light(at, ls, m)) {
                    continue;
                }
                BsdfEval e = b.evaluate(fr.to_local(ls.wi));
                if (e.total() == Color(0.0f)) continue;
                accel::Ray shadow = spawn_shadow_ray(at, ls.wi, ls.distance, ray.time);
                const bool known = &at == &sp && li < 32 && (shadow_known >> li & 1u);
                bool blocked;
                if (known) {
                    blocked = first->shadow_blocked >> li & 1u;
                } else {
                    ++result.rays;
                    if (ctx.record) record_ray(*ctx.record, shadow, true);
                    blocked = ctx.accel->occluded(shadow);
                }
                if (blocked ||
                    (ctx.area_lights && nearest_area_light(scene, shadow).t < shadow.tfar)) {
                    continue;
                }
                float w = ls.delta || last || !use_hits
                              ? 1.0f
                              : power_heuristic(ls.pdf, e.pdf * pdf_scale);
                Color scale = weight * ls.radiance * (w / ls.pdf);
                if (depth == 0 && split) {
                    result.radiance += scale * e.total();
                    result.diffuse += scale * e.diffuse;
                    result.specular += scale * e.specular;
                } else {
                    add(depth, scale * e.total());
                }
            }
        };

        // Light under the skin: the diffuse lobe's share leaves from other points of the same
        // mesh, lit there as a Lambert surface; the surface's own specular lobes are lit here,
        // in every sample (left to the samples that pick the lobe, a highlight would be a few
        // bright pixels). The path goes on from an exit or by a specular lobe, picked as
        // sample() would pick the lobe.
        float pdf_scale = 1;  // the chance that this vertex's BSDF sample is the one taken
        bool lit = false;
        if (material->scatters_below() && hit.kind == accel::HitKind::Mesh) {
            const float p_under = bsdf.diffuse_probability();
            const Bsdf surface = bsdf.without_diffuse();
            const bool go_under = sampler.get_1d() < p_under;
            const SubsurfaceQuery query{.scene = &scene,
                                        .accel = ctx.accel,
                                        .mesh = hit.index,
                                        .albedo = bsdf.albedo(),
                                        .mean_free_path = material->subsurface,
                                        .time = ray.time,
                                        .triangle = hit.primitive,
                                        .channel_weight = depth == 0 ? Color(1.0f)
                                                                     : beta * bsdf.albedo()};
            const Color under = Color(bsdf.diffuse_weight());
            const Bsdf lambert(exit_lambert(), glm::vec3(0, 0, 1));
            auto light_exit = [&](const SubsurfaceExit& e, const Color& weight, float scale) {
                direct_light(e.sp, Frame(e.sp.ns), lambert, exit_lambert(), weight, scale);
            };
            if (p_under < 1) direct_light(sp, frame, surface, *material, beta, 1 - p_under);
            lit = true;
            std::optional<SubsurfaceExit> exit;
            float pick_scale = 1;  // the exit's share of the estimate over its chance of the pick
            if (depth == 0) {
                // What the camera sees directly gets one exit per colour channel, each lit:
                // the channels' profiles differ several times in reach, and one random channel
                // a sample is most of the colour noise of skin.
                std::array<std::optional<SubsurfaceExit>, 3> exits;
                for (int c = 0; c < 3; ++c) {
                    const glm::vec2 u1 = sampler.get_2d(), u2 = sampler.get_2d();
                    exits[static_cast<std::size_t>(c)] =
                        sample_subsurface_exit(query, sp, c, u1, u2, result.rays);
                }
                for (const auto& e : exits)
                    if (e) light_exit(*e, beta * under * e->weight / 3.0f, p_under / 3);
                // The path goes on from one of them, picked in proportion to the largest channel
                // of its weight, so the throughput does not jump with the pick: picked evenly,
                // the path from a red channel's far exit went on with up to three times the red,
                // and the light it found there drew red specks over the lips.
                std::array<float, 3> carried{};
                for (std::size_t c = 0; c < 3; ++c)
                    if (exits[c]) carried[c] = max_component(exits[c]->weight);
                const float u_pick = sampler.get_1d();
                const float total = carried[0] + carried[1] + carried[2];
                if (total > 0) {
                    const auto pick = static_cast<std::size_t>(pick_in_proportion(carried, u_pick));
                    exit = exits[pick];
                    pick_scale = total / (3 * carried[pick]);
                }
                pdf_scale = p_under / 3;
            } else if (go_under) {
                const glm::vec2 u1 = sampler.get_2d(), u2 = sampler.get_2d();
                exit = sample_subsurface_exit(query, sp, kAnyChannel, u1, u2, result.rays);
                if (exit) light_exit(*exit, beta * under * exit->weight / p_under, 1);
            }
            if (go_under) {
                if (!exit) break;
                beta *= under * exit->weight * (pick_scale / p_under);
                sp = exit->sp;
                material = &exit_lambert();
                frame = Frame(sp.ns);
                bsdf = lambert;
            } else {
                beta /= 1.0f - p_under;
                bsdf = surface;
                pdf_scale = 1 - p_under;
            }
        }
        if (ctx.log) log_vertex(ctx.log, depth, sp, *material, beta);
        if (!lit) direct_light(sp, frame, bsdf, *material, beta, 1);
        if (last) break;

        // Four dimensions per bounce (lobe, direction, roulette); those this vertex does not
        // need are skipped, not drawn, which leaves every later dimension unchanged.
        const float u_lobe = sampler.get_1d_if(!bsdf.single_lobe());
        glm::vec2 u_dir = sampler.get_2d();
        const bool roulette = depth + 1 >= settings.roulette_depth;
        const float u_roulette = sampler.get_1d_if(roulette);
        BsdfSample bs = bsdf.sample(u_lobe, u_dir);
        if (!bs.valid) break;
        glm::vec3 wi = frame.to_world(bs.wi);
        if (!side_allowed(sp, wi, *material)) break;
        Color f = bs.eval.total();
        if (depth == 0 && split) {
            for (int c = 0; c < 3; ++c) {
                split_diffuse[c] = f[c] > 0 ? bs.eval.diffuse[c] / f[c] : 0.0f;
                split_specular[c] = f[c] > 0 ? bs.eval.specular[c] / f[c] : 0.0f;
            }
        }
        beta *= f / bs.eval.pdf;
        prev_pdf = bs.eval.pdf * pdf_scale;
        if (roulette) {
            float q = std::min(0.95f, max_component(beta));
            if (u_roulette >= q) break;
            beta /= q;
        }
        prev_normal = sp.ns;
        ray = spawn_ray(sp, wi, ray.time);
    }
    return result;
}

namespace {

// trace_path's result for a camera ray that met nothing. Built in place: one named result and
// one return, so it is the caller's own (a copy out of a local is read back as 16-byte loads
// right after its scalar stores, which stalls).
PathResult escaped_camera_path(const FrameScene& scene, const accel::Ray& camera_ray) {
    PathResult result;
    result.rays = 1;
    // As trace_path's first vertex: every weight is 1 there, so each light's radiance is added
    // as it is, in the same order, and the sum is the same to the bit.
    for_each_escaped_light(scene, camera_ray, camera_ray.direction,
                           [&](const Color& Le, float) { result.radiance += Le; });
    return result;
}

}  // namespace

PathResult trace_camera_path(const TraceContext& ctx, const accel::Ray& camera_ray,
                             PixelSampler& sampler, const accel::Hit& camera_hit,
                             const FirstVertex* first) {
    if (camera_hit.hit() || ctx.log || ctx.record ||
        (ctx.area_lights && nearest_area_light(*ctx.scene, camera_ray).light)) {
        return trace_path(ctx, camera_ray, sampler, &camera_hit, first);
    }
    return escaped_camera_path(*ctx.scene, camera_ray);
}

}  // namespace yuz::render
