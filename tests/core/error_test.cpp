#include <gtest/gtest.h>

#include "core/error.h"

namespace yuz {

TEST(FileLoc, FormatsKnownParts) {
    EXPECT_EQ((FileLoc{"a.txt", 3, 7}).str(), "a.txt:3:7");
    EXPECT_EQ((FileLoc{"a.txt", 3, 0}).str(), "a.txt:3");
    EXPECT_EQ((FileLoc{"a.txt", 0, 0}).str(), "a.txt");
}

TEST(InputError, MessageNamesLocation) {
    InputError e(FileLoc{"s.toml", 2, 5}, "expected a number");
    EXPECT_STREQ(e.what(), "s.toml:2:5: expected a number");
    EXPECT_EQ(e.message(), "expected a number");
}

TEST(Diagnostics, CollectsAllAndThrowsFirstError) {
    Diagnostics d;
    d.warning({"f", 1, 1}, "w");
    d.error({"f", 2, 1}, "first");
    d.error({"f", 3, 1}, "second");
    EXPECT_EQ(d.error_count(), 2u);
    EXPECT_EQ(d.warning_count(), 1u);
    EXPECT_EQ(d.items()[1].str(), "f:2:1: error: first");
    try {
        d.throw_if_errors();
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.loc().line, 2);
        EXPECT_NE(std::string(e.what()).find("1 more"), std::string::npos);
    }
}

}  // namespace yuz
