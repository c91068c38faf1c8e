#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "image/cryptomatte.h"

namespace yuz {

// Known answers published in the Cryptomatte 1.1 specification's metadata examples.
TEST(Cryptomatte, ManifestMatchesTheSpecificationExample) {
    EXPECT_EQ(cryptomatte_manifest({"default", "bunny"}),
              R"({"bunny":"13851a76","default":"42c9679f"})");
    EXPECT_EQ(cryptomatte_manifest({"bunny_porcelain_mat"}),
              R"({"bunny_porcelain_mat":"b24b26d4"})");
}

TEST(Cryptomatte, KeyIsSevenHexDigitsStableForAName) {
    const auto key = cryptomatte_key("CryptoObject");
    EXPECT_EQ(key.size(), 7u);
    EXPECT_EQ(key.find_first_not_of("0123456789abcdef"), std::string::npos);
    EXPECT_EQ(key, cryptomatte_key("CryptoObject"));
    EXPECT_NE(key, cryptomatte_key("CryptoMaterial"));
}

TEST(Cryptomatte, IdsNeverBecomeDenormalInfiniteOrNan) {
    for (std::uint32_t id : {0x00001234u, 0x80000001u, 0x7f800000u, 0xffffffffu, 0x7fc00000u}) {
        const float f = cryptomatte_id_to_float(id);
        EXPECT_TRUE(std::isnormal(f)) << std::hex << id;
        EXPECT_EQ(cryptomatte_float_bits(cryptomatte_float_bits(id)), cryptomatte_float_bits(id));
        // Sign and mantissa survive; only the exponent moves.
        std::uint32_t bits;
        std::memcpy(&bits, &f, 4);
        EXPECT_EQ(bits & 0x807fffffu, id & 0x807fffffu);
    }
    EXPECT_EQ(cryptomatte_float_bits(0x3f800000u), 0x3f800000u);  // an ordinary id is untouched
}

TEST(Cryptomatte, TwoRanksPerLayer) {
    EXPECT_EQ(cryptomatte_channel_layers("CryptoObject", 6),
              (std::vector<std::string>{"CryptoObject00", "CryptoObject01", "CryptoObject02"}));
    EXPECT_EQ(cryptomatte_channel_layers("CryptoMaterial", 3).size(), 2u);
}

}  // namespace yuz
