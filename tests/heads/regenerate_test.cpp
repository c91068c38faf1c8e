// The committed default head is exactly what the generator makes: running it again gives the
// same bytes (the generator is the source of truth and is deterministic).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "heads/head_files.h"

namespace yuz::test {
namespace {

TEST(DefaultHeadGenerator, ReproducesTheCommittedFilesByteForByte) {
    const std::filesystem::path out =
        std::filesystem::path(YUZ_TEST_OUTPUT_DIR) / "heads" / "regenerated";
    std::filesystem::remove_all(out);
    std::filesystem::create_directories(out);
    const std::string cmd =
        std::string("\"") + YUZ_HEADGEN + "\" --out \"" + out.string() + "\" > /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    for (const char* name : {"head.toml", "skin.obj", "skin.attr"}) {
        const std::string made = read_bytes(out / name);
        const std::string committed = read_bytes(default_head_dir() / name);
        EXPECT_EQ(made.size(), committed.size()) << name;
        EXPECT_TRUE(made == committed)
            << name << " differs: run yuz-headgen --out data/heads/default";
    }
}

}  // namespace
}  // namespace yuz::test
