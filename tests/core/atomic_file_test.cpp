#include <gtest/gtest.h>

#include <fstream>

#include "core/atomic_file.h"

namespace yuz {

namespace fs = std::filesystem;

TEST(AtomicFile, RenamesOnlyWhenComplete) {
    const fs::path dir = fs::path(YUZ_TEST_OUTPUT_DIR) / "atomic";
    fs::create_directories(dir);
    const fs::path target = dir / "frame.0001.exr";
    fs::remove(target);

    EXPECT_THROW(write_file_atomically(target,
                                       [](const fs::path& tmp) {
                                           std::ofstream(tmp) << "half";
                                           throw std::runtime_error("crash");
                                       }),
                 std::runtime_error);
    EXPECT_FALSE(fs::exists(target));
    EXPECT_FALSE(fs::exists(temporary_path_for(target)));

    write_file_atomically(target, [](const fs::path& tmp) {
        EXPECT_EQ(tmp.extension(), ".exr");
        std::ofstream(tmp) << "whole";
    });
    std::ifstream in(target);
    std::string s;
    in >> s;
    EXPECT_EQ(s, "whole");
}

}  // namespace yuz
