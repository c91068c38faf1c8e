// Pose time for a head of about 50k skin vertices (a synthetic 220 x 220 grid with 30 muscles),
// one core. Build target bench_pose; not run as a test.

#include <benchmark/benchmark.h>

#include "face/head_loader.h"
#include "face/pose.h"
#include "face/synthetic_head.h"

namespace {

const yuz::Head& big_head() {
    static const yuz::Head head = [] {
        yuz::test::SyntheticHead options;
        options.columns = options.rows = 220;
        options.muscles = 12;  // 2 x (3 + 12) = 30 muscles
        return yuz::load_head(
            yuz::test::write_synthetic_head(yuz::test::fresh_dir("bench"), options));
    }();
    return head;
}

yuz::FaceState speaking() {
    yuz::FaceState s;
    for (const auto& m : big_head().muscles) s.muscles[m.name] = 0.4;
    s.jaw_degrees = 8;
    s.blink_left = s.blink_right = 0.3;
    s.gaze_yaw_degrees = 10;
    return s;
}

void BM_Pose(benchmark::State& state) {
    const yuz::Head& head = big_head();
    const yuz::FaceState face = speaking();
    for (auto _ : state) benchmark::DoNotOptimize(yuz::pose(head, face));
    state.counters["vertices"] = static_cast<double>(head.skin.positions.size());
}
BENCHMARK(BM_Pose)->Unit(benchmark::kMillisecond)->Repetitions(9)->ReportAggregatesOnly(true);

void BM_PoseRefined(benchmark::State& state) {
    const yuz::Head& head = big_head();
    const yuz::HeadRefinement refinement = yuz::make_refinement(head, 1);
    yuz::PoseOptions options;
    options.refine = 1;
    options.refinement = &refinement;
    const yuz::FaceState face = speaking();
    for (auto _ : state) benchmark::DoNotOptimize(yuz::pose(head, face, options));
}
BENCHMARK(BM_PoseRefined)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// The shipped default head, if it has been generated.
void BM_PoseDefaultHead(benchmark::State& state) {
    const std::filesystem::path dir = std::filesystem::path(YUZ_SOURCE_DIR) / "data/heads/default";
    if (!std::filesystem::exists(dir / "head.toml")) {
        state.SkipWithError("no data/heads/default");
        return;
    }
    const yuz::Head head = yuz::load_head(dir);
    yuz::FaceState face;
    for (const auto& m : head.muscles) face.muscles[m.name] = 0.3;
    face.jaw_degrees = 8;
    face.blink_left = face.blink_right = 0.5;
    for (auto _ : state) benchmark::DoNotOptimize(yuz::pose(head, face));
    state.counters["vertices"] = static_cast<double>(head.skin.positions.size());
}
BENCHMARK(BM_PoseDefaultHead)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
