#include <gtest/gtest.h>

#include "core/hash.h"

namespace yuz {

// Reference values of MurmurHash3_x86_32 (Appleby's SMHasher) that Cryptomatte relies on.
TEST(Murmur3, MatchesReferenceValues) {
    EXPECT_EQ(murmur3_32("", 0), 0u);
    EXPECT_EQ(murmur3_32("", 1), 0x514E28B7u);
    EXPECT_EQ(murmur3_32("hello", 0), 613153351u);
    EXPECT_EQ(murmur3_32("The quick brown fox jumps over the lazy dog", 0), 0x2E4FF723u);
}

TEST(HashValues, DependsOnEveryInputAndOrder) {
    EXPECT_NE(hash_values(1, 2, 3), hash_values(1, 2, 4));
    EXPECT_NE(hash_values(1, 2, 3), hash_values(3, 2, 1));
    EXPECT_EQ(hash_values(7, 8), hash_values(7, 8));
}

}  // namespace yuz
