#include <gtest/gtest.h>

#include "core/error.h"
#include "image/frame_paths.h"

namespace yuz {

TEST(FramePaths, HashesAreTheZeroPaddedFrameNumber) {
    EXPECT_EQ(expand_frame_pattern("frame.####.exr", 7), "frame.0007.exr");
    EXPECT_EQ(expand_frame_pattern("shot_#.exr", 1234), "shot_1234.exr");
    EXPECT_EQ(expand_frame_pattern("f######.exr", 1001), "f001001.exr");
    EXPECT_THROW(expand_frame_pattern("frame.exr", 1), InputError);
    EXPECT_THROW(expand_frame_pattern("a##b##.exr", 1), InputError);
    EXPECT_THROW(expand_frame_pattern("sub/frame.####.exr", 1), InputError);
}

TEST(FramePaths, SequencesShareTheNameInSubfolders) {
    OutputDesc out;
    out.directory = "/renders/shot";
    EXPECT_EQ(frame_path(out, 12), "/renders/shot/frame.0012.exr");
    EXPECT_EQ(graded_frame_path(out, 12), "/renders/shot/graded/frame.0012.exr");
    EXPECT_EQ(preview_frame_path(out, 12), "/renders/shot/preview/frame.0012.png");
    EXPECT_EQ(preview_sequence_pattern(out), "/renders/shot/preview/frame.%04d.png");
    EXPECT_EQ(movie_path(out), "/renders/shot/frame.mp4");
    out.pattern = "100%_##.exr";
    EXPECT_EQ(preview_sequence_pattern(out), "/renders/shot/preview/100%%_%02d.png");
}

}  // namespace yuz
