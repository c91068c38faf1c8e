#include <gtest/gtest.h>

#include "core/error.h"
#include "core/subprocess.h"

namespace yuz {

TEST(Subprocess, CapturesOutputAndExitCode) {
    auto r = run_process({"sh", "-c", "printf 'a b'; exit 3"}, Capture::Output);
    EXPECT_EQ(r.output, "a b");
    EXPECT_EQ(r.exit_code, 3);
}

TEST(Subprocess, PassesArgumentsWithoutAShell) {
    auto r = run_process({"printf", "%s|", "two words", "$HOME"}, Capture::Output);
    EXPECT_EQ(r.output, "two words|$HOME|");
}

TEST(Subprocess, CapturesTheEndOfErrorOutputAndDiscardsOutput) {
    auto r = run_process({"sh", "-c", "echo out; i=0; while [ $i -lt 2000 ]; do echo err$i >&2; "
                                      "i=$((i+1)); done; exit 1"},
                         Capture::Errors);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(r.output.empty());
    EXPECT_LE(r.errors.size(), 4000u);
    EXPECT_NE(r.errors.find("err1999"), std::string::npos);
    EXPECT_EQ(r.errors.find("out"), std::string::npos);
}

TEST(Subprocess, StandardInputIsEmpty) {
    auto r = run_process({"sh", "-c", "cat; echo done"}, Capture::Output);
    EXPECT_EQ(r.output, "done\n");
}

TEST(Subprocess, MissingProgramIsAClearError) {
    try {
        run_process({"yuz-no-such-program"}, Capture::None, "install it with apt-get");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("yuz-no-such-program"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("apt-get"), std::string::npos);
    }
    EXPECT_FALSE(program_available("yuz-no-such-program"));
    EXPECT_TRUE(program_available("sh"));
}

}  // namespace yuz
