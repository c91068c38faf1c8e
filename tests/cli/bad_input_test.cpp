// The corpus in tests/bad-input: each bad input gives exactly its expected messages, exit 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "cli/run_yuz.h"

namespace yuz {

namespace {

const std::filesystem::path kCorpus = std::filesystem::path(YUZ_SOURCE_DIR) / "tests/bad-input";

std::vector<std::string> corpus() {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(kCorpus)) {
        const auto ext = e.path().extension();
        if (ext == ".txt" || ext == ".toml") names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace

class BadInput : public ::testing::TestWithParam<std::string> {};

TEST_P(BadInput, GivesItsExpectedMessages) {
    const std::string name = GetParam();
    const auto expected_file = kCorpus / (name + ".expected");
    ASSERT_TRUE(std::filesystem::exists(expected_file)) << "no " << expected_file;
    const bool ascii = name.ends_with(".ascii.txt");
    const auto r = test::run_yuz(std::string("check ") + (ascii ? "--ascii " : "") + name, kCorpus);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.out, test::slurp(expected_file));
    EXPECT_NE(r.err.find(name + ": "), std::string::npos) << r.err;  // the error count
}

TEST(BadInputCorpus, IsLargeAndEveryCaseHasItsMessages) {
    const auto names = corpus();
    EXPECT_GE(names.size(), 30u);
    for (const auto& e : std::filesystem::directory_iterator(kCorpus)) {
        if (e.path().extension() != ".expected") continue;
        const auto input = e.path().parent_path() / e.path().stem();
        EXPECT_TRUE(std::filesystem::exists(input)) << "stale " << e.path();
        EXPECT_FALSE(test::slurp(e.path()).empty()) << e.path();
    }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string n = info.param;
                             for (char& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });

}  // namespace yuz
