#include <gtest/gtest.h>

#include <fstream>

#include "core/subprocess.h"
#include "schedule/slurm_plan.h"

namespace yuz {

namespace fs = std::filesystem;

TEST(SlurmPlan, ChunksConsecutiveFrames) {
    EXPECT_EQ(chunk_frame_specs({1, 2, 3, 4, 5}, 2), (std::vector<std::string>{"1-2", "3-4", "5"}));
    EXPECT_EQ(chunk_frame_specs({1, 2, 7, 8, 9}, 4), (std::vector<std::string>{"1-2,7-8", "9"}));
}

TEST(SlurmPlan, QuotesWordsForBash) {
    EXPECT_EQ(shell_quote("a b"), "'a b'");
    EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
}

TEST(SlurmPlan, ScriptsRenderEachChunkAndCheckAtTheEnd) {
    SlurmRequest r;
    r.yuz = "/opt/yuz/bin/yuz";
    r.scene = "/farm/scenes/my scene.toml";
    r.output_dir = "/farm/out";
    r.script_dir = "/farm/out/slurm";
    for (int f = 1; f <= 25; ++f) r.frames.push_back(f);
    r.chunk = 10;
    r.partition = "render";
    r.render_args = {"--spp", "64"};
    auto plan = plan_slurm_job(r);
    ASSERT_EQ(plan.chunks.size(), 3u);
    EXPECT_NE(plan.render_script.find("#SBATCH --array=0-2"), std::string::npos);
    EXPECT_NE(plan.render_script.find("#SBATCH --partition=render"), std::string::npos);
    EXPECT_NE(plan.render_script.find("'1-10' '11-20' '21-25'"), std::string::npos);
    EXPECT_NE(plan.render_script.find("--resume"), std::string::npos);
    EXPECT_NE(plan.render_script.find("SLURM_CPUS_PER_TASK"), std::string::npos);
    EXPECT_NE(plan.render_script.find("'/farm/scenes/my scene.toml'"), std::string::npos);
    EXPECT_NE(plan.render_script.find("'--spp' '64'"), std::string::npos);
    EXPECT_NE(plan.finish_script.find("farm finish"), std::string::npos);
    EXPECT_NE(plan.finish_script.find("'1-10,11-20,21-25'"), std::string::npos);

    // Both scripts are valid bash.
    const fs::path dir = fs::path(YUZ_TEST_OUTPUT_DIR) / "slurm-plan";
    fs::create_directories(dir);
    for (const auto& [name, text] : {std::pair{"render.sh", plan.render_script},
                                     std::pair{"finish.sh", plan.finish_script}}) {
        std::ofstream(dir / name) << text;
        EXPECT_EQ(run_process({"bash", "-n", (dir / name).string()}, Capture::None).exit_code, 0) << name;
    }
}

}  // namespace yuz
