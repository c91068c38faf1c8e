// `yuz bench`: how fast the path tracer runs here. Renders the default head (or any OBJ with
// one grey Lambert material under a sun and a constant sky) and reports paths/s and rays/s, the
// raw Embree traversal rate of the same rays without shading and the ratio, BVH build and
// refit times, and the speed-up from one thread to all.

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tiny_obj_loader.h>

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "app/command.h"
#include "app/render_options.h"
#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "core/error.h"
#include "face/head_loader.h"
#include "face/pose.h"
#include "image/exr_frame.h"
#include "render/renderer.h"

namespace yuz::app {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

// CPU time of the whole process (every thread). On a shared machine a rate per CPU second
// moves much less with the other jobs than a rate per wall second.
double process_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double median_of_three(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[1];
}

struct BenchArgs {
    std::string obj, output, make_mesh, debug_pixel;
    std::string aovs;  // comma-separated [output] aovs names, "all", or empty: beauty only
    bool cryptomatte = false;
    std::string camera_pos = "0,0,3", look_at = "0,0,0", up = "0,1,0", sun = "-1,-1,-1,3",
                size = "640,480";
    double fov = 40, ambient = 0.3;
    int spp = 16, max_depth = 4, threads = 0;
    bool only_render = false;  // one render, for timing the whole process against other tools
};

Vec3d vec3_arg(const std::string& text, const std::string& option) {
    auto v = parse_numbers(text, 3, option);
    return {v[0], v[1], v[2]};
}

// Area-weighted smooth normals, as the head's meshes have.
std::vector<glm::vec3> smooth_normals(const PosedMesh& m) {
    std::vector<glm::vec3> n(m.positions.size(), glm::vec3(0.0f));
    for (const glm::uvec3& t : m.triangles) {
        glm::vec3 c =
            glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]);
        for (int k = 0; k < 3; ++k) n[t[k]] += c;
    }
    for (glm::vec3& v : n) {
        float l = glm::length(v);
        v = l > 0 ? v / l : glm::vec3(0, 1, 0);
    }
    return n;
}

PosedHead load_obj(const std::string& file) {
    tinyobj::ObjReader reader;
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    if (!reader.ParseFromFile(file, config)) {
        throw InputError(fmt::format("{}: cannot read OBJ: {}", file, reader.Error()));
    }
    PosedHead head;
    PosedMesh mesh;
    mesh.part = "mesh";
    const auto& v = reader.GetAttrib().vertices;
    for (std::size_t i = 0; i + 2 < v.size(); i += 3)
        mesh.positions.emplace_back(v[i], v[i + 1], v[i + 2]);
    for (const auto& shape : reader.GetShapes()) {
        const auto& idx = shape.mesh.indices;
        for (std::size_t i = 0; i + 2 < idx.size(); i += 3) {
            mesh.triangles.emplace_back(idx[i].vertex_index, idx[i + 1].vertex_index,
                                        idx[i + 2].vertex_index);
        }
    }
    if (mesh.triangles.empty()) throw InputError(fmt::format("{}: no triangles", file));
    mesh.normals = smooth_normals(mesh);
    mesh.triangle_material.assign(mesh.triangles.size(), 0);
    head.meshes.push_back(std::move(mesh));
    MaterialParams grey;
    grey.name = "grey";
    grey.albedo = glm::vec3(0.8f);
    grey.specular = 0;
    grey.roughness = 1;
    head.materials.push_back(grey);
    return head;
}

// A bumpy UV sphere of 63,000 triangles on nothing: a stand-in mesh for comparisons.
void write_test_mesh(const std::string& file) {
    const int rings = 126, segments = 252;
    write_file_atomically(file, [&](const std::filesystem::path& tmp) {
        std::ofstream out(tmp);
        out << "# bumpy sphere, " << 2 * segments * (rings - 1) << " triangles\n";
        out << "v 0 1 0\n";
        for (int r = 1; r < rings; ++r) {
            for (int s = 0; s < segments; ++s) {
                double theta = M_PI * r / rings, phi = 2 * M_PI * s / segments;
                double bump = 1 + 0.04 * std::sin(9 * theta) * std::sin(7 * phi);
                out << fmt::format("v {:.6f} {:.6f} {:.6f}\n",
                                   bump * std::sin(theta) * std::cos(phi), bump * std::cos(theta),
                                   bump * std::sin(theta) * std::sin(phi));
            }
        }
        out << "v 0 -1 0\n";
        auto at = [&](int r, int s) { return 2 + (r - 1) * segments + (s % segments); };
        int bottom = 2 + (rings - 1) * segments;
        for (int s = 0; s < segments; ++s) {
            out << fmt::format("f 1 {} {}\n", at(1, s + 1), at(1, s));
            out << fmt::format("f {} {} {}\n", bottom, at(rings - 1, s), at(rings - 1, s + 1));
        }
        for (int r = 1; r + 1 < rings; ++r) {
            for (int s = 0; s < segments; ++s) {
                out << fmt::format("f {} {} {}\n", at(r, s), at(r, s + 1), at(r + 1, s + 1));
                out << fmt::format("f {} {} {}\n", at(r, s), at(r + 1, s + 1), at(r + 1, s));
            }
        }
        if (!out) throw std::runtime_error("cannot write " + tmp.string());
    });
}

// Every recorded ray traced again with nothing else: the kernel's own rate on this workload.
struct RawRates {
    double intersect = 0, occluded = 0, combined = 0;
    double combined_per_cpu_second = 0;
};
RawRates raw_traversal(const accel::AccelScene& accel, const std::vector<render::RecordedRay>& rays,
                       int threads) {
    std::vector<accel::Ray> primary, shadow;
    for (const auto& r : rays) (r.shadow ? shadow : primary).push_back(r.ray);
    std::atomic<std::uint64_t> sink{0};
    auto time = [&](const std::vector<accel::Ray>& list, bool occlusion) {
        auto start = Clock::now();
        tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
        arena.execute([&] {
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, list.size(), 4096),
                              [&](const tbb::blocked_range<std::size_t>& range) {
                                  std::uint64_t hits = 0;
                                  for (std::size_t i = range.begin(); i != range.end(); ++i) {
                                      hits += occlusion ? accel.occluded(list[i])
                                                        : accel.intersect(list[i]).hit();
                                  }
                                  sink += hits;
                              });
        });
        return seconds_since(start);
    };
    const double cpu_start = process_cpu_seconds();
    double ti = time(primary, false), to = time(shadow, true);
    const double cpu = process_cpu_seconds() - cpu_start;
    RawRates r;
    r.combined_per_cpu_second = (primary.size() + shadow.size()) / cpu;
    r.intersect = primary.size() / ti;
    r.occluded = shadow.size() / to;
    r.combined = (primary.size() + shadow.size()) / (ti + to);
    return r;
}

SceneDesc default_head_scene() {
    SceneDesc s;  // the scene defaults: camera at +z 600 mm looking at the head, 85 mm lens
    LightDesc key;
    key.type = LightType::Rect;
    key.name = "key";
    key.position = {250, 200, 400};
    key.u = {150, 0, -90};
    key.v = {0, 150, 0};
    key.intensity = 8;
    s.lights.push_back(key);
    LightDesc sky;
    sky.type = LightType::Environment;
    sky.name = "sky";
    sky.intensity = 0.25;
    s.lights.push_back(sky);
    return s;
}

int run_bench(const BenchArgs& a) {
    if (!a.make_mesh.empty()) {
        write_test_mesh(a.make_mesh);
        fmt::print("wrote {}\n", a.make_mesh);
        return 0;
    }
    SceneDesc scene;
    std::vector<PosedHead> poses;
    PosedHead moved;  // the next frame's pose: a small change, for the refit measurement
    PosedHead large;  // a big pose change, to see what refitting does to traversal
    double pose_seconds = 0;
    if (!a.obj.empty()) {
        poses.push_back(load_obj(a.obj));
        moved = large = poses[0];
        for (glm::vec3& p : moved.meshes[0].positions) p *= 1.002f;
        // A twist about +y, up to 60 degrees at the top and bottom of the mesh.
        float top = 0;
        for (const glm::vec3& p : large.meshes[0].positions) top = std::max(top, std::abs(p.y));
        for (glm::vec3& p : large.meshes[0].positions) {
            float angle = 1.05f * p.y / std::max(top, 1e-6f);
            float c = std::cos(angle), s = std::sin(angle);
            p = {c * p.x + s * p.z, p.y, -s * p.x + c * p.z};
        }
        scene.camera.position = vec3_arg(a.camera_pos, "--camera-pos");
        scene.camera.look_at = vec3_arg(a.look_at, "--look-at");
        scene.camera.up = vec3_arg(a.up, "--up");
        scene.camera.fov_degrees = a.fov;
        auto sun = parse_numbers(a.sun, 4, "--sun");
        LightDesc d;
        d.type = LightType::Distant;
        d.name = "sun";
        d.direction = {sun[0], sun[1], sun[2]};
        d.intensity = sun[3];
        d.angle_degrees = 0;  // a delta direction, as Embree's tutorial's light
        scene.lights.push_back(d);
        LightDesc amb;
        amb.type = LightType::Environment;
        amb.name = "ambient";
        amb.intensity = a.ambient;
        scene.lights.push_back(amb);
        scene.render.filter = PixelFilter::Box;
        scene.render.filter_radius = 0.5;
    } else {
        Head head = load_head(data_dir() / "heads" / "default");
        scene = default_head_scene();
        auto start = Clock::now();
        poses.push_back(pose(head, FaceState{}));
        pose_seconds = seconds_since(start);
        FaceState next_frame;
        next_frame.jaw_degrees = 1;
        moved = pose(head, next_frame);
        FaceState open;
        open.jaw_degrees = 20;
        large = pose(head, open);
    }
    auto size = parse_numbers(a.size, 2, "--size");
    scene.render.width = static_cast<int>(size[0]);
    scene.render.height = static_cast<int>(size[1]);
    scene.render.spp = a.spp;
    scene.render.max_depth = a.max_depth;
    scene.render.shutter_degrees = 0;
    if (scene.render.width < 1 || scene.render.height < 1 || a.spp < 1 || a.max_depth < 1) {
        throw UsageError("--size, --spp and --max-depth must be positive");
    }
    // The layers the frame computes: only the beauty unless asked, as the renderers it is
    // compared with.
    scene.output.aovs.clear();
    if (a.aovs == "all") {
        scene.output.aovs = kAovNames;
    } else if (!a.aovs.empty()) {
        std::stringstream in(a.aovs);
        for (std::string name; std::getline(in, name, ',');) {
            if (std::find(kAovNames.begin(), kAovNames.end(), name) == kAovNames.end()) {
                throw UsageError(fmt::format("--aovs: unknown layer '{}' (known: {}, or all)", name,
                                             fmt::join(kAovNames, ", ")));
            }
            scene.output.aovs.push_back(name);
        }
    }
    scene.output.cryptomatte = a.cryptomatte;

    std::size_t triangles = 0;
    for (const auto& m : poses[0].meshes) triangles += m.triangles.size();
    fmt::print("scene {}: {} triangles, {} spheres, {}x{}, {} spp, path length {}\n",
               a.obj.empty() ? "default head" : a.obj, triangles, poses[0].spheres.size(),
               scene.render.width, scene.render.height, a.spp, a.max_depth);

    render::Renderer renderer;
    renderer.prepare(poses, scene);
    fmt::print("pose ms {:.3f}\n", pose_seconds * 1e3);
    fmt::print("first build ms {:.3f}\n", renderer.stats().build.seconds * 1e3);
    render::RenderOptions options;
    options.threads = a.threads;
    if (!a.debug_pixel.empty()) {
        auto p = parse_numbers(a.debug_pixel, 2, "--debug-pixel");
        options.debug_pixel = glm::ivec2(static_cast<int>(p[0]), static_cast<int>(p[1]));
        renderer.render(0, options);
        return 0;
    }
    const double cpu_start = process_cpu_seconds();
    FrameBuffer fb = renderer.render(0, options);
    const double render_cpu_seconds = process_cpu_seconds() - cpu_start;
    render::RenderStats stats = renderer.stats();
    auto write_frame = [&](const FrameBuffer& frame) {
        ExrFrameInfo info;
        info.version = YUZ_VERSION;
        write_exr_frame(a.output, frame, scene.output, info);
        fmt::print("wrote {}\n", a.output);
    };
    double paths_per_s = stats.paths / stats.render_seconds;
    double rays_per_s = stats.rays / stats.render_seconds;
    fmt::print("render s {:.3f} (CPU s {:.3f})\n", stats.render_seconds, render_cpu_seconds);
    fmt::print("paths/s {:.0f}\n", paths_per_s);
    fmt::print("rays/s {:.0f}\n", rays_per_s);
    fmt::print("paths per CPU s {:.0f}\n", stats.paths / render_cpu_seconds);
    if (a.only_render) {
        if (!a.output.empty()) write_frame(fb);
        return 0;
    }

    // The same rays again, without shading: sample 0 of every pixel.
    std::vector<render::RecordedRay> recorded;
    render::RenderOptions record = options;
    record.record_samples = 1;
    record.recorded = &recorded;
    renderer.render(0, record);
    RawRates raw = raw_traversal(renderer.accel(), recorded, a.threads);
    fmt::print("raw rays/s {:.0f} (rtcIntersect1 {:.0f}, rtcOccluded1 {:.0f}, {} rays)\n",
               raw.combined, raw.intersect, raw.occluded, recorded.size());
    fmt::print("ratio {:.3f}\n", rays_per_s / raw.combined);
    {
        // The ratio again from three alternating pairs (render, then the raw rays), each pair's
        // own ratio, by wall time and by CPU time: the median of each is what other jobs on a
        // shared machine move least.
        std::vector<double> by_wall, by_cpu;
        for (int pair = 0; pair < 3; ++pair) {
            const double cpu0 = process_cpu_seconds();
            renderer.render(0, options);
            const double cpu = process_cpu_seconds() - cpu0;
            const render::RenderStats& s = renderer.stats();
            RawRates r = raw_traversal(renderer.accel(), recorded, a.threads);
            by_wall.push_back(s.rays / s.render_seconds / r.combined);
            by_cpu.push_back(s.rays / cpu / r.combined_per_cpu_second);
        }
        fmt::print("ratio, median of 3 pairs: by wall time {:.3f}, by CPU time {:.3f}\n",
                   median_of_three(by_wall), median_of_three(by_cpu));
    }
    {
        // The same rays through a static (non-refittable) tree of the same frame: what the
        // refit-capable tree costs traversal.
        render::EnvironmentCache env;
        render::FrameScene same = render::make_frame_scene(poses, scene, env);
        accel::AccelScene fixed({accel::BuildPolicy::Rebuild});
        fixed.update(render::geometry_input(same));
        fmt::print("raw rays/s in a static tree {:.0f}\n",
                   raw_traversal(fixed, recorded, a.threads).combined);
    }

    // BVH: a refit after a small pose change, and a full rebuild of the same pose.
    std::vector<PosedHead> next{moved};
    renderer.prepare(next, scene);
    const accel::BuildStats refit = renderer.stats().build;
    accel::AccelScene rebuild_only({accel::BuildPolicy::Rebuild});
    render::EnvironmentCache environments;
    render::FrameScene frozen = render::make_frame_scene(next, scene, environments);
    auto rebuilt = rebuild_only.update(render::geometry_input(frozen));
    fmt::print("{} ms {:.3f} (pose change {:.4f})\n", refit.refit ? "refit" : "rebuild (auto)",
               refit.seconds * 1e3, refit.pose_change);
    fmt::print("rebuild ms {:.3f}\n", rebuilt.seconds * 1e3);

    // A big pose change: traversal of the first frame's rays through a refit tree and a
    // rebuilt one (what the auto policy's rebuild threshold trades).
    {
        accel::AccelScene refit_only({accel::BuildPolicy::Refit});
        render::FrameScene base = render::make_frame_scene(poses, scene, environments);
        refit_only.update(render::geometry_input(base));
        std::vector<PosedHead> big{large};
        render::FrameScene far = render::make_frame_scene(big, scene, environments);
        auto r = refit_only.update(render::geometry_input(far));
        accel::AccelScene fresh({accel::BuildPolicy::Rebuild});
        fresh.update(render::geometry_input(far));
        RawRates after_refit = raw_traversal(refit_only, recorded, a.threads);
        RawRates after_rebuild = raw_traversal(fresh, recorded, a.threads);
        fmt::print(
            "large pose change {:.3f}: refit ms {:.3f}, rays/s after refit {:.0f}, after "
            "rebuild {:.0f}\n",
            r.pose_change, r.seconds * 1e3, after_refit.combined, after_rebuild.combined);
    }

    // Thread scaling on the same frame: three alternating pairs (1 thread, then N), the median
    // of their ratios, so that other work on a shared machine moves the figure less.
    if (a.threads != 1) {
        renderer.prepare(poses, scene);
        render::RenderOptions one = options;
        one.threads = 1;
        std::vector<double> ratios;
        for (int pair = 0; pair < 3; ++pair) {
            renderer.render(0, one);
            double t1 = renderer.stats().render_seconds;
            renderer.render(0, options);
            ratios.push_back(t1 / renderer.stats().render_seconds);
        }
        std::sort(ratios.begin(), ratios.end());
        fmt::print("speed-up 1 to {} threads {:.2f} (pairs {:.2f} to {:.2f})\n",
                   a.threads > 0 ? a.threads : tbb::this_task_arena::max_concurrency(), ratios[1],
                   ratios[0], ratios[2]);
    }
    if (stats.bad_samples) fmt::print("{}\n", render::describe_bad_samples(stats));
    if (!a.output.empty()) write_frame(fb);
    return 0;
}

}  // namespace

void add_bench_command(CLI::App& app, CommandSlot& slot) {
    auto args = std::make_shared<BenchArgs>();
    CLI::App* cmd = app.add_subcommand("bench", "Measure the path tracer's speed");
    cmd->add_option("--obj", args->obj, "Render this OBJ (grey Lambert) instead of the head");
    cmd->add_option("--camera-pos", args->camera_pos, "X,Y,Z")->capture_default_str();
    cmd->add_option("--look-at", args->look_at, "X,Y,Z")->capture_default_str();
    cmd->add_option("--up", args->up, "X,Y,Z")->capture_default_str();
    cmd->add_option("--fov", args->fov, "Vertical field of view, degrees")->capture_default_str();
    cmd->add_option("--sun", args->sun, "DX,DY,DZ,E: direction the light travels, irradiance")
        ->capture_default_str();
    cmd->add_option("--ambient", args->ambient, "Constant sky radiance")->capture_default_str();
    cmd->add_option("--size", args->size, "W,H")->capture_default_str();
    cmd->add_option("--spp", args->spp, "Samples per pixel")->capture_default_str();
    cmd->add_option("--max-depth", args->max_depth, "Path length (1 = direct light only)")
        ->capture_default_str();
    cmd->add_option("--threads", args->threads, "Threads (0 = all cores)")->capture_default_str();
    cmd->add_option("--debug-pixel", args->debug_pixel, "X,Y: trace one pixel and log its paths");
    cmd->add_option("-o,--output", args->output, "Write the frame as EXR");
    cmd->add_option("--aovs", args->aovs,
                    "Layers to compute beside the beauty: albedo,N,P,Z,diffuse,specular or all "
                    "(default: none)");
    cmd->add_flag("--cryptomatte", args->cryptomatte, "Compute the Cryptomatte layers too");
    cmd->add_flag("--only-render", args->only_render,
                  "Render once and print paths/s and rays/s only (to time the whole process)");
    cmd->add_option("--make-mesh", args->make_mesh,
                    "Write a 63k-triangle test mesh (OBJ) to compare renderers on");
    cmd->callback([args, &slot] { slot.run = [args] { return run_bench(*args); }; });
}

}  // namespace yuz::app
