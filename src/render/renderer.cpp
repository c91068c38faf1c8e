#include "render/renderer.h"

#include <fmt/core.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/hash.h"
#include "render/camera.h"
#include "render/pixel_filter.h"

namespace yuz::render {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

constexpr float kNoDepth = 1e10f;  // Z of pixels that see no surface
constexpr int kCryptoRanks = 6;
constexpr std::size_t kMaxBadReported = 8;

bool finite(const Color& c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
}

std::vector<float> row_major(const glm::mat4& m) {
    std::vector<float> out(16);
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) out[static_cast<std::size_t>(r * 4 + c)] = m[c][r];
    }
    return out;
}

struct TileResult {
    std::uint64_t paths = 0, rays = 0, bad = 0;
    std::vector<BadSample> first_bad;
    std::vector<RecordedRay> rays_recorded;
};

// Everything one pixel accumulates over its samples, in sample order.
struct PixelAccumulator {
    Color beauty{0.0f}, albedo{0.0f};
    glm::vec3 normal{0.0f}, position{0.0f};
    float alpha = 0, depth = kNoDepth;
    std::vector<Color> diffuse, specular;  // per part
    std::vector<std::uint32_t> part_hits, material_hits;

    std::vector<std::pair<std::uint32_t, std::uint32_t>> ranked;  // write_crypto's scratch

    // Only the requested layers' sums get storage (empty vectors cost nothing to clear).
    PixelAccumulator(std::size_t light_layer_parts, std::size_t crypto_parts,
                     std::size_t crypto_materials)
        : diffuse(light_layer_parts),
          specular(light_layer_parts),
          part_hits(crypto_parts),
          material_hits(crypto_materials) {}
    // Zeroes every sum, keeping the vectors' storage (one accumulator serves a whole tile).
    void clear() {
        beauty = albedo = Color(0.0f);
        normal = position = glm::vec3(0.0f);
        alpha = 0;
        depth = kNoDepth;
        std::fill(diffuse.begin(), diffuse.end(), Color(0.0f));
        std::fill(specular.begin(), specular.end(), Color(0.0f));
        std::fill(part_hits.begin(), part_hits.end(), 0u);
        std::fill(material_hits.begin(), material_hits.end(), 0u);
    }
};

// The ranks with the most coverage, most first (ties: smaller ID first, for determinism).
void write_crypto(CryptomatteLayer& layer, std::size_t pixel,
                  const std::vector<std::uint32_t>& hits, const std::vector<std::uint32_t>& ids,
                  float inv_spp, std::vector<std::pair<std::uint32_t, std::uint32_t>>& ranked) {
    ranked.clear();  // (hits, id)
    for (std::size_t i = 0; i < hits.size(); ++i) {
        if (hits[i] > 0) ranked.emplace_back(hits[i], ids[i]);
    }
    std::sort(ranked.begin(), ranked.end(), [](auto a, auto b) {
        return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    for (int r = 0; r < layer.ranks && r < static_cast<int>(ranked.size()); ++r) {
        std::size_t k = pixel * static_cast<std::size_t>(layer.ranks) + static_cast<std::size_t>(r);
        layer.ids[k] = ranked[static_cast<std::size_t>(r)].second;
        layer.coverage[k] = static_cast<float>(ranked[static_cast<std::size_t>(r)].first) * inv_spp;
    }
}

}  // namespace

Renderer::Renderer(accel::AccelOptions accel_options) : accel_(accel_options) {}

void Renderer::prepare(std::span<const PosedHead> poses, const SceneDesc& scene) {
    auto start = Clock::now();
    FrameScene frame = make_frame_scene(poses, scene, environments_);
    double scene_seconds = seconds_since(start);
    prepare(std::move(frame), scene.camera, scene.render, LayerRequest::from(scene.output));
    stats_.scene_seconds = scene_seconds;
}

void Renderer::prepare(FrameScene scene, const CameraDesc& camera, const RenderDesc& render,
                       const LayerRequest& layers) {
    scene_ = std::move(scene);
    camera_ = camera;
    render_ = render;
    layers_ = layers;
    stats_ = {};
    stats_.build = accel_.update(geometry_input(scene_));
}

FrameBuffer Renderer::render_frame(std::span<const PosedHead> poses, const SceneDesc& scene,
                                   int frame, const RenderOptions& options) {
    prepare(poses, scene);
    return render(frame, options);
}

LayerRequest LayerRequest::from(const OutputDesc& output) {
    auto asked = [&](const char* name) {
        return std::find(output.aovs.begin(), output.aovs.end(), name) != output.aovs.end();
    };
    LayerRequest r;
    r.albedo = asked("albedo");
    r.normal = asked("N");
    r.position = asked("P");
    r.depth = asked("Z");
    r.diffuse = asked("diffuse");
    r.specular = asked("specular");
    r.cryptomatte = output.cryptomatte;
    return r;
}

namespace {

// Where each requested layer sits in FrameBuffer::aovs (-1: not requested).
struct LayerIndex {
    int albedo = -1, normal = -1, position = -1, depth = -1, diffuse = -1, specular = -1;
};

LayerIndex layer_index(const LayerRequest& layers, std::size_t parts) {
    LayerIndex at;
    int next = 0;
    auto place = [&](bool requested, int count) {
        if (!requested) return -1;
        int first = next;
        next += count;
        return first;
    };
    const int p = static_cast<int>(parts);
    at.albedo = place(layers.albedo, 1);
    at.normal = place(layers.normal, 1);
    at.position = place(layers.position, 1);
    at.depth = place(layers.depth, 1);
    at.diffuse = place(layers.diffuse, p);
    at.specular = place(layers.specular, p);
    return at;
}

}  // namespace

FrameBuffer make_frame_layout(const FrameScene& scene, int width, int height, int frame,
                              const LayerRequest& layers) {
    const std::size_t pixels = static_cast<std::size_t>(width) * height;
    FrameBuffer fb;
    fb.width = width;
    fb.height = height;
    fb.frame = frame;
    fb.beauty.assign(pixels * 4, 0.0f);
    auto add_layer = [&](std::string name, std::vector<std::string> channels, bool data,
                         float fill = 0.0f) {
        AovLayer layer{std::move(name), std::move(channels), data, {}};
        layer.pixels.assign(pixels * layer.channels.size(), fill);
        fb.aovs.push_back(std::move(layer));
    };
    if (layers.albedo) add_layer("albedo", {"R", "G", "B"}, false);
    if (layers.normal) add_layer("N", {"X", "Y", "Z"}, true);
    if (layers.position) add_layer("P", {"X", "Y", "Z"}, true);
    if (layers.depth) add_layer("Z", {"Z"}, true, kNoDepth);
    if (layers.diffuse) {
        for (const std::string& p : scene.parts) add_layer("diffuse_" + p, {"R", "G", "B"}, false);
    }
    if (layers.specular) {
        for (const std::string& p : scene.parts) add_layer("specular_" + p, {"R", "G", "B"}, false);
    }
    if (!layers.cryptomatte) return fb;

    std::vector<std::string> material_names;
    for (const Material& m : scene.materials) {
        if (std::find(material_names.begin(), material_names.end(), m.name) ==
            material_names.end()) {
            material_names.push_back(m.name);
        }
    }
    for (auto [name, names] :
         {std::pair{"CryptoObject", scene.parts}, std::pair{"CryptoMaterial", material_names}}) {
        CryptomatteLayer c;
        c.name = name;
        c.names = names;
        c.ranks = kCryptoRanks;
        c.ids.assign(pixels * kCryptoRanks, 0);
        c.coverage.assign(pixels * kCryptoRanks, 0.0f);
        fb.cryptomattes.push_back(std::move(c));
    }
    return fb;
}

FrameBuffer Renderer::render(int frame_number, const RenderOptions& options) {
    const int width = render_.width, height = render_.height;
    const int spp = std::max(1, render_.spp);
    Camera camera(camera_, width, height);
    PixelFilterSampler filter(render_.filter, static_cast<float>(render_.filter_radius));
    const std::size_t parts = scene_.parts.size();
    const LayerRequest& layers = layers_;
    const LayerIndex at = layer_index(layers, parts);
    const bool light_layers = layers.light_layers();
    const bool crypto = layers.cryptomatte;
    const std::size_t acc_parts = light_layers ? parts : 0;
    const std::size_t crypto_parts = crypto ? parts : 0;
    const std::size_t crypto_materials = crypto ? scene_.materials.size() : 0;
    auto make_accumulator = [&] {
        return PixelAccumulator(acc_parts, crypto_parts, crypto_materials);
    };

    FrameBuffer fb = make_frame_layout(scene_, width, height, frame_number, layers);

    std::vector<std::uint32_t> part_ids, material_ids;
    for (const std::string& p : scene_.parts) part_ids.push_back(murmur3_32(p));
    for (const Material& m : scene_.materials) material_ids.push_back(murmur3_32(m.name));

    TraceContext base;
    base.scene = &scene_;
    base.accel = &accel_;
    base.settings.max_depth = std::max(1, render_.max_depth);
    base.settings.strategy = options.strategy;
    base.split_lobes = light_layers;
    base.area_lights = std::any_of(scene_.lights.begin(), scene_.lights.end(),
                                   [](const Light& l) { return !l.infinite(); });

    const float inv_spp = 1.0f / static_cast<float>(spp);
    const float time_scale = scene_.time_steps > 1 ? 1.0f : 0.0f;
    glm::vec3 cam_pos = camera.position(), cam_fwd = camera.forward();

    const bool lens_used = camera.has_lens();

    auto render_pixel = [&](int x, int y, PixelAccumulator& acc, TileResult& tile, std::FILE* log) {
        acc.clear();
        TraceContext ctx = base;
        ctx.log = log;
        const std::uint64_t pixel_hash = PixelSampler::pixel_hash(render_.seed, frame_number, x, y);
        std::uint64_t rays = 0;
        // The pixel's camera rays go to the kernel in packets: they start from one point (or one
        // lens) toward one pixel, so they share most of their way through the tree.
        constexpr int kPacket = accel::AccelScene::kPacketSize;
        PixelSampler samplers[kPacket];
        accel::Ray camera_rays[kPacket];
        accel::Hit camera_hits[kPacket];
        FirstVertex first_vertices[kPacket];
        bool prepared[kPacket] = {};
        for (int s = 0; s < spp; ++s) {
            const int k = s % kPacket;
            if (k == 0) {
                const int count = std::min(kPacket, spp - s);
                for (int j = 0; j < count; ++j) {
                    PixelSampler& sampler = samplers[j];
                    sampler = PixelSampler(pixel_hash, static_cast<std::uint32_t>(s + j));
                    glm::vec2 offset = filter.sample(sampler.get_2d());
                    // Dimensions 2-4 are the lens and the shutter time, whether the frame uses
                    // them or not.
                    const glm::vec2 lens = sampler.get_2d_if(lens_used);
                    const float time = sampler.get_1d_if(time_scale > 0) * time_scale;
                    CameraRay cr = camera.generate(
                        glm::vec2(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f) +
                            offset,
                        lens);
                    accel::Ray& ray = camera_rays[j];
                    ray = accel::Ray{};
                    ray.origin = cr.origin;
                    ray.direction = cr.direction;
                    ray.time = time;
                }
                accel_.intersect_packet(camera_rays, count, camera_hits);
                // Not for a logged pixel or recorded samples: their paths print or keep every
                // ray they trace, one by one.
                for (int j = 0; j < count; ++j) {
                    prepared[j] = !log && s + j >= options.record_samples && camera_hits[j].hit();
                }
                rays += prepare_first_vertices(ctx, camera_rays, camera_hits, prepared, count,
                                               first_vertices);
            }
            PixelSampler& sampler = samplers[k];
            const accel::Ray& ray = camera_rays[k];
            ctx.record = s < options.record_samples ? &tile.rays_recorded : nullptr;
            if (log) fmt::print(log, "sample {} (time {:.3f}):\n", s, ray.time);
            PathResult r = trace_camera_path(ctx, ray, sampler, camera_hits[k],
                                             prepared[k] ? &first_vertices[k] : nullptr);
            rays += r.rays;
            bool good =
                finite(r.radiance) && (!light_layers || (finite(r.diffuse) && finite(r.specular)));
            if (log) {
                fmt::print(log, "  radiance ({:.6g} {:.6g} {:.6g}){}\n", r.radiance.r, r.radiance.g,
                           r.radiance.b, good ? "" : "  BAD SAMPLE: dropped");
            }
            if (!good) {
                ++tile.bad;
                if (tile.first_bad.size() < kMaxBadReported) tile.first_bad.push_back({x, y, s});
            } else {
                acc.beauty += r.radiance;
                if (r.surface && light_layers) {
                    acc.diffuse[r.part] += r.diffuse;
                    acc.specular[r.part] += r.specular;
                }
            }
            if (r.hit) acc.alpha += 1;
            if (r.surface) {
                acc.albedo += r.albedo;
                acc.normal += r.normal;
                acc.position += r.position;
                acc.depth = std::min(acc.depth, glm::dot(r.position - cam_pos, cam_fwd));
                if (crypto) {
                    ++acc.part_hits[r.part];
                    ++acc.material_hits[r.material];
                }
            }
        }
        std::size_t i = static_cast<std::size_t>(y) * width + x;
        auto layer = [&](int index) -> float* {
            return fb.aovs[static_cast<std::size_t>(index)].pixels.data();
        };
        for (int c = 0; c < 3; ++c) fb.beauty[4 * i + c] = acc.beauty[c] * inv_spp;
        fb.beauty[4 * i + 3] = acc.alpha * inv_spp;
        auto put3 = [&](int index, const auto& sum) {
            if (index < 0) return;
            float* out = layer(index) + 3 * i;
            for (int c = 0; c < 3; ++c) out[c] = sum[c] * inv_spp;
        };
        put3(at.albedo, acc.albedo);
        put3(at.normal, acc.normal);
        put3(at.position, acc.position);
        if (at.depth >= 0) layer(at.depth)[i] = acc.depth;
        for (std::size_t p = 0; p < acc.diffuse.size(); ++p) {
            if (at.diffuse >= 0) put3(at.diffuse + static_cast<int>(p), acc.diffuse[p]);
            if (at.specular >= 0) put3(at.specular + static_cast<int>(p), acc.specular[p]);
        }
        if (crypto) {
            write_crypto(fb.cryptomattes[0], i, acc.part_hits, part_ids, inv_spp, acc.ranked);
            write_crypto(fb.cryptomattes[1], i, acc.material_hits, material_ids, inv_spp,
                         acc.ranked);
        }
        // Counted once per pixel: the tiles' counters sit side by side in one array.
        tile.paths += static_cast<std::uint64_t>(spp);
        tile.rays += rays;
    };

    auto start = Clock::now();
    const int ts = std::max(1, options.tile_size);
    const int tiles_x = (width + ts - 1) / ts, tiles_y = (height + ts - 1) / ts;
    std::vector<TileResult> tiles(static_cast<std::size_t>(tiles_x) * tiles_y);
    if (options.debug_pixel) {
        glm::ivec2 d = *options.debug_pixel;
        if (d.x < 0 || d.y < 0 || d.x >= width || d.y >= height) {
            throw std::invalid_argument(fmt::format("debug pixel {},{} is outside the {}x{} image",
                                                    d.x, d.y, width, height));
        }
        PixelAccumulator acc = make_accumulator();
        fmt::print(options.debug_log, "pixel {},{} of frame {}:\n", d.x, d.y, frame_number);
        render_pixel(d.x, d.y, acc, tiles[0], options.debug_log);
    } else {
        auto run = [&] {
            tbb::parallel_for(
                tbb::blocked_range<int>(0, tiles_x * tiles_y, 1),
                [&](const tbb::blocked_range<int>& range) {
                    PixelAccumulator acc = make_accumulator();
                    for (int t = range.begin(); t != range.end(); ++t) {
                        int x0 = (t % tiles_x) * ts, y0 = (t / tiles_x) * ts;
                        TileResult& tile = tiles[static_cast<std::size_t>(t)];
                        for (int y = y0; y < std::min(y0 + ts, height); ++y) {
                            for (int x = x0; x < std::min(x0 + ts, width); ++x) {
                                render_pixel(x, y, acc, tile, nullptr);
                            }
                        }
                    }
                },
                tbb::simple_partitioner());
        };
        if (options.threads > 0) {
            tbb::task_arena arena(options.threads);
            arena.execute(run);
        } else {
            run();
        }
    }
    stats_.render_seconds = seconds_since(start);
    stats_.paths = stats_.rays = stats_.bad_samples = 0;
    stats_.first_bad.clear();
    for (TileResult& t : tiles) {
        stats_.paths += t.paths;
        stats_.rays += t.rays;
        stats_.bad_samples += t.bad;
        for (const BadSample& b : t.first_bad) stats_.first_bad.push_back(b);
        if (options.recorded) {
            options.recorded->insert(options.recorded->end(), t.rays_recorded.begin(),
                                     t.rays_recorded.end());
        }
    }
    std::sort(stats_.first_bad.begin(), stats_.first_bad.end(), [](auto a, auto b) {
        return a.y != b.y ? a.y < b.y : a.x != b.x ? a.x < b.x : a.sample < b.sample;
    });
    if (stats_.first_bad.size() > kMaxBadReported) stats_.first_bad.resize(kMaxBadReported);

    fb.bad_samples = stats_.bad_samples;
    fb.world_to_camera = row_major(camera.world_to_camera());
    fb.world_to_ndc = row_major(camera.world_to_ndc());
    fb.number_attributes["spp"] = spp;
    fb.number_attributes["max_depth"] = base.settings.max_depth;
    fb.number_attributes["render_seconds"] = stats_.render_seconds;
    fb.number_attributes["fov_degrees"] = camera.vertical_fov_radians() * 180.0 / kPi;
    fb.string_attributes["renderer"] = "yuz path tracer (Embree 3)";
    return fb;
}

std::string describe_bad_samples(const RenderStats& stats) {
    if (stats.bad_samples == 0) return {};
    std::string s = fmt::format("{} bad samples (NaN or infinite) were dropped", stats.bad_samples);
    for (const BadSample& b : stats.first_bad) {
        s += fmt::format("\n  pixel {},{} sample {}", b.x, b.y, b.sample);
    }
    const BadSample& first = stats.first_bad.front();
    s += fmt::format("\nrepro: --debug-pixel {},{}", first.x, first.y);
    return s;
}

}  // namespace yuz::render
