#include <gtest/gtest.h>

#include "core/error.h"
#include "core/subprocess.h"

namespace yuz {

TEST(Subprocess, CapturesOutputAndExitCode) {
    auto r = run_process({"sh", "-c", "printf 'a b'; exit 3"}, true);
    EXPECT_EQ(r.output, "a b");
    EXPECT_EQ(r.exit_code, 3);
}

TEST(Subprocess, PassesArgumentsWithoutAShell) {
    auto r = run_process({"printf", "%s|", "two words", "$HOME"}, true);
    EXPECT_EQ(r.output, "two words|$HOME|");
}

TEST(Subprocess, MissingProgramIsAClearError) {
    try {
        run_process({"yuz-no-such-program"}, false, "install it with apt-get");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("yuz-no-such-program"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("apt-get"), std::string::npos);
    }
    EXPECT_FALSE(program_available("yuz-no-such-program"));
    EXPECT_TRUE(program_available("sh"));
}

}  // namespace yuz
