#include <gtest/gtest.h>

#include <fstream>

#include "image/exr_frame.h"
#include "image/frame_check.h"
#include "image/frame_output.h"
#include "test_frames.h"

namespace yuz {

namespace fs = std::filesystem;

namespace {

ExrFrameInfo info_for(const std::string& scene_hash) {
    ExrFrameInfo info;
    info.scene_hash = scene_hash;
    info.version = "test";
    return info;
}

}  // namespace

TEST(FrameCheck, AcceptsAWholeFrameAndRejectsATruncatedOne) {
    const auto dir = test::output_dir("check");
    const auto frame = test::make_frame(64, 48, 3);
    for (bool multipart : {false, true}) {
        OutputDesc out;
        out.multipart = multipart;
        const auto path = dir / (multipart ? "multi.exr" : "single.exr");
        write_exr_frame(path, frame, out, info_for("abc"));
        const auto expected = expected_frame(frame, 3, "abc");
        EXPECT_TRUE(is_complete_frame(path, expected)) << check_frame(path, expected).reason;

        // A killed writer without the atomic rename would leave this: the header and some rows.
        const auto truncated = dir / (multipart ? "multi_cut.exr" : "single_cut.exr");
        const auto size = fs::file_size(path);
        for (const auto cut : {std::uintmax_t{200}, size / 3, size * 2 / 3, size - 1}) {
            fs::copy_file(path, truncated, fs::copy_options::overwrite_existing);
            fs::resize_file(truncated, cut);
            const auto check = check_frame(truncated, expected);
            EXPECT_FALSE(check.complete) << cut << " of " << size << " bytes";
            EXPECT_FALSE(check.reason.empty());
        }
    }
}

TEST(FrameCheck, RejectsFramesThatAreNotTheOneAskedFor) {
    const auto dir = test::output_dir("check_mismatch");
    const auto frame = test::make_frame(8, 4, 5);
    const auto path = dir / "frame.exr";
    write_exr_frame(path, frame, OutputDesc{}, info_for("scene-a"));
    EXPECT_TRUE(is_complete_frame(path, expected_frame(frame, 5, "scene-a")));
    EXPECT_TRUE(is_complete_frame(path, expected_frame(frame, 5, "")));  // hash not checked
    EXPECT_FALSE(is_complete_frame(path, expected_frame(frame, 6, "scene-a")));
    EXPECT_FALSE(is_complete_frame(path, expected_frame(frame, 5, "scene-b")));
    auto bigger = frame;
    bigger.width = 16;
    EXPECT_FALSE(is_complete_frame(path, expected_frame(bigger, 5, "scene-a")));
    auto more_aovs = frame;
    more_aovs.aovs.push_back(AovLayer{"specular_skin", {"R", "G", "B"}, false, {}});
    EXPECT_EQ(check_frame(path, expected_frame(more_aovs, 5, "")).reason,
              "lacks channel specular_skin.B");
    EXPECT_EQ(check_frame(dir / "absent.exr", expected_frame(frame, 5, "")).reason, "missing");
}

TEST(FrameCheck, RejectsFilesYuzDidNotFinish) {
    const auto dir = test::output_dir("check_foreign");
    const auto path = dir / "frame.exr";
    std::ofstream(path) << "not an exr";
    EXPECT_FALSE(is_complete_frame(path, expected_frame(test::make_frame(), 7, "")));
}

}  // namespace yuz
