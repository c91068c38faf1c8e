#include <gtest/gtest.h>

#include <Imath/half.h>
#include <OpenEXR/ImfTimeCode.h>
#include <OpenImageIO/imageio.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>

#include "core/atomic_file.h"
#include "core/error.h"
#include "image/exr_frame.h"
#include "test_frames.h"

namespace yuz {

namespace fs = std::filesystem;

namespace {

struct ReadPart {
    OIIO::ImageSpec spec;
    std::vector<float> pixels;
    float at(int pixel, const std::string& channel) const {
        const int c = spec.channelindex(channel);
        EXPECT_GE(c, 0) << channel;
        return c < 0 ? NAN : pixels[static_cast<std::size_t>(pixel) * spec.nchannels + c];
    }
};

std::vector<ReadPart> read_exr(const fs::path& path) {
    auto in = OIIO::ImageInput::open(path.string());
    EXPECT_TRUE(in) << OIIO::geterror();
    std::vector<ReadPart> parts;
    if (!in) return parts;
    for (int sub = 0; in->seek_subimage(sub, 0); ++sub) {
        ReadPart p{in->spec(), {}};
        p.pixels.resize(p.spec.image_pixels() * p.spec.nchannels);
        EXPECT_TRUE(in->read_image(sub, 0, 0, p.spec.nchannels, OIIO::TypeFloat, p.pixels.data()));
        parts.push_back(std::move(p));
    }
    return parts;
}

float as_half(float x) {
    return static_cast<float>(Imath::half(x));
}

ExrFrameInfo test_info() {
    ExrFrameInfo info;
    info.fps = 25;
    info.working_space = "ACEScg";
    info.chromaticities =
        Chromaticities{0.713f, 0.293f, 0.165f, 0.830f, 0.128f, 0.044f, 0.32168f, 0.33767f};
    info.scene_hash = "0123abcd";
    info.version = "0.1.0";
    return info;
}

std::set<std::string> channel_set(const std::vector<ReadPart>& parts) {
    std::set<std::string> names;
    for (const auto& p : parts)
        names.insert(p.spec.channelnames.begin(), p.spec.channelnames.end());
    return names;
}

}  // namespace

TEST(ExrFrame, ChannelsAreNamedAsCompositorsExpect) {
    const auto names = exr_channel_names(test::make_frame());
    const std::set<std::string> want = {"R",
                                        "G",
                                        "B",
                                        "A",
                                        "albedo.R",
                                        "albedo.G",
                                        "albedo.B",
                                        "N.X",
                                        "N.Y",
                                        "N.Z",
                                        "P.X",
                                        "P.Y",
                                        "P.Z",
                                        "Z",
                                        "diffuse_skin.R",
                                        "diffuse_skin.G",
                                        "diffuse_skin.B",
                                        "CryptoObject00.R",
                                        "CryptoObject00.G",
                                        "CryptoObject00.B",
                                        "CryptoObject00.A",
                                        "CryptoObject01.R",
                                        "CryptoObject01.G",
                                        "CryptoObject01.B",
                                        "CryptoObject01.A"};
    EXPECT_EQ(std::set<std::string>(names.begin(), names.end()), want);
    EXPECT_EQ(names.size(), want.size());
}

TEST(ExrFrame, HalfRoundTripKeepsDataAndCryptomatteInFullFloat) {
    const auto dir = test::output_dir("half");
    const auto frame = test::make_frame();
    OutputDesc out;
    const auto path = dir / "frame.0007.exr";
    write_exr_frame(path, frame, out, test_info());
    const auto parts = read_exr(path);
    ASSERT_EQ(parts.size(), 1u);
    const auto& p = parts[0];
    EXPECT_EQ(channel_set(parts).size(), exr_channel_names(frame).size());
    EXPECT_EQ(p.spec.width, 5);
    EXPECT_EQ(p.spec.height, 3);
    EXPECT_EQ(p.spec.channelformat(p.spec.channelindex("R")), OIIO::TypeHalf);
    EXPECT_EQ(p.spec.channelformat(p.spec.channelindex("albedo.R")), OIIO::TypeHalf);
    EXPECT_EQ(p.spec.channelformat(p.spec.channelindex("P.X")), OIIO::TypeFloat);
    EXPECT_EQ(p.spec.channelformat(p.spec.channelindex("N.X")), OIIO::TypeFloat);
    EXPECT_EQ(p.spec.channelformat(p.spec.channelindex("Z")), OIIO::TypeFloat);
    EXPECT_EQ(p.spec.channelformat(p.spec.channelindex("CryptoObject00.R")), OIIO::TypeFloat);
    EXPECT_EQ(p.spec.get_string_attribute("compression"), "zip");
    for (int i = 0; i < 15; ++i) {
        EXPECT_EQ(p.at(i, "R"), as_half(frame.beauty[i * 4 + 0]));
        EXPECT_EQ(p.at(i, "B"), as_half(frame.beauty[i * 4 + 2]));
        EXPECT_EQ(p.at(i, "A"), as_half(frame.beauty[i * 4 + 3]));
        EXPECT_EQ(p.at(i, "albedo.B"), as_half(frame.aovs[0].pixels[i * 3 + 2]));
        EXPECT_EQ(p.at(i, "N.Y"), 0.6f);
        EXPECT_EQ(p.at(i, "P.X"), 12.5f * i);
        EXPECT_EQ(p.at(i, "Z"), 500.0f + i);
        EXPECT_EQ(p.at(i, "diffuse_skin.G"), as_half(0.1f * i));
        EXPECT_EQ(p.at(i, "CryptoObject00.G"), 0.75f);
        EXPECT_EQ(p.at(i, "CryptoObject01.A"), 0.0f);  // the padding rank
    }
}

TEST(ExrFrame, HalfClampsBrightLightsInsteadOfWritingInfinity) {
    const auto dir = test::output_dir("half_range");
    auto frame = test::make_frame();
    frame.beauty[0] = 1e6f;
    frame.aovs[0].pixels[0] = -7e4f;  // albedo.R, beyond half's range
    frame.aovs[2].pixels[0] = -7e4f;  // P.X far away: data stays exact
    write_exr_frame(dir / "bright.exr", frame, OutputDesc{}, test_info());
    const auto parts = read_exr(dir / "bright.exr");
    ASSERT_EQ(parts.size(), 1u);
    EXPECT_EQ(parts[0].at(0, "R"), 65504.0f);
    EXPECT_EQ(parts[0].at(0, "albedo.R"), -65504.0f);
    EXPECT_EQ(parts[0].at(0, "P.X"), -7e4f);
    EXPECT_EQ(parts[0].at(1, "R"), as_half(frame.beauty[4]));
}

TEST(ExrFrame, FloatOnRequestIsExact) {
    const auto dir = test::output_dir("float");
    const auto frame = test::make_frame();
    OutputDesc out;
    out.pixel_type = ExrPixelType::Float;
    const auto path = dir / "frame.0007.exr";
    write_exr_frame(path, frame, out, test_info());
    const auto parts = read_exr(path);
    ASSERT_EQ(parts.size(), 1u);
    EXPECT_EQ(parts[0].spec.channelformat(parts[0].spec.channelindex("R")), OIIO::TypeFloat);
    for (int i = 0; i < 15; ++i) {
        EXPECT_EQ(parts[0].at(i, "R"), frame.beauty[i * 4]);
        EXPECT_EQ(parts[0].at(i, "P.Z"), 601.75f);
        EXPECT_EQ(parts[0].at(i, "albedo.B"), frame.aovs[0].pixels[i * 3 + 2]);
    }
}

TEST(ExrFrame, MetadataForCompositing) {
    const auto dir = test::output_dir("metadata");
    auto frame = test::make_frame();
    frame.frame = 25 * 3661 + 7;  // 01:01:01:07 at 25 fps
    const auto path = dir / "frame.exr";
    write_exr_frame(path, frame, OutputDesc{}, test_info());
    const auto parts = read_exr(path);
    ASSERT_EQ(parts.size(), 1u);
    const auto& spec = parts[0].spec;
    EXPECT_EQ(spec.get_string_attribute("colorSpace"), "ACEScg");
    float chroma[8] = {};
    ASSERT_TRUE(
        spec.getattribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8), chroma));
    EXPECT_FLOAT_EQ(chroma[0], 0.713f);
    EXPECT_FLOAT_EQ(chroma[7], 0.33767f);
    int fps[2] = {};
    ASSERT_TRUE(spec.getattribute("FramesPerSecond", OIIO::TypeRational, fps));
    EXPECT_EQ(fps[0] / fps[1], 25);
    unsigned tc[2] = {};
    ASSERT_TRUE(spec.getattribute("smpte:TimeCode", OIIO::TypeTimeCode, tc));
    const Imf::TimeCode code(tc[0], tc[1]);
    EXPECT_EQ(code.hours(), 1);
    EXPECT_EQ(code.minutes(), 1);
    EXPECT_EQ(code.seconds(), 1);
    EXPECT_EQ(code.frame(), 7);
    float m[16] = {};
    ASSERT_TRUE(spec.getattribute("worldToCamera", OIIO::TypeMatrix44, m));
    EXPECT_EQ(m[14], -600.0f);  // translation in the last row: Imath's row-vector convention
    EXPECT_EQ(m[11], 0.0f);
    ASSERT_TRUE(spec.getattribute("worldToNDC", OIIO::TypeMatrix44, m));
    EXPECT_EQ(m[11], 1.0f);  // perspective divide by z
    EXPECT_EQ(spec.get_int_attribute("yuz:spp"), 64);
    EXPECT_FLOAT_EQ(spec.get_float_attribute("yuz:render_seconds"), 12.5f);
    EXPECT_EQ(spec.get_string_attribute("yuz:head"), "default");
    EXPECT_EQ(spec.get_string_attribute("yuz:version"), "0.1.0");
    EXPECT_EQ(spec.get_string_attribute("yuz:sceneHash"), "0123abcd");
    EXPECT_EQ(spec.get_int_attribute("yuz:frame"), frame.frame);
    EXPECT_EQ(spec.get_int_attribute("yuz:badSamples"), 3);
}

TEST(ExrFrame, TimeCodeCountsFramePairsAboveThirtyFps) {
    const auto at25 = smpte_timecode(25 * 60 + 24, 25);
    ASSERT_TRUE(at25);
    const Imf::TimeCode a((*at25)[0], (*at25)[1]);
    EXPECT_EQ(a.minutes(), 1);
    EXPECT_EQ(a.frame(), 24);
    const auto at50 = smpte_timecode(50 * 2 + 33, 50);
    ASSERT_TRUE(at50);
    const Imf::TimeCode b((*at50)[0], (*at50)[1]);
    EXPECT_EQ(b.seconds(), 2);
    EXPECT_EQ(b.frame(), 16);
    EXPECT_TRUE(b.fieldPhase());
    EXPECT_FALSE(smpte_timecode(10, 120));
    EXPECT_FALSE(smpte_timecode(10, 45));
}

TEST(ExrFrame, CryptomatteIdReadBackMatchesItsManifestName) {
    const auto dir = test::output_dir("cryptomatte");
    const auto frame = test::make_frame();
    const auto path = dir / "frame.exr";
    write_exr_frame(path, frame, OutputDesc{}, test_info());
    const auto parts = read_exr(path);
    ASSERT_EQ(parts.size(), 1u);
    const auto& spec = parts[0].spec;
    // Find the layer's metadata by its name, as a decoder does.
    std::string prefix;
    for (const auto& attr : spec.extra_attribs) {
        const std::string name = attr.name().string();
        if (name.rfind("cryptomatte/", 0) == 0 && name.size() > 20 &&
            name.substr(name.size() - 5) == "/name" && attr.get_string() == "CryptoObject")
            prefix = name.substr(0, name.size() - 4);
    }
    ASSERT_FALSE(prefix.empty());
    EXPECT_EQ(prefix.size(), std::string("cryptomatte/1234567/").size());
    EXPECT_EQ(spec.get_string_attribute(prefix + "hash"), "MurmurHash3_32");
    EXPECT_EQ(spec.get_string_attribute(prefix + "conversion"), "uint32_to_float32");
    const auto manifest = nlohmann::json::parse(spec.get_string_attribute(prefix + "manifest"));
    ASSERT_EQ(manifest.size(), 3u);
    for (int pixel : {0, 1, 2, 4}) {
        for (const auto& [channel, rank] :
             {std::pair{"CryptoObject00.R", 0}, {"CryptoObject00.B", 1}}) {
            const float id = parts[0].at(pixel, channel);
            std::uint32_t bits;
            std::memcpy(&bits, &id, 4);
            char hex[9];
            std::snprintf(hex, sizeof hex, "%08x", bits);
            std::string found;
            for (const auto& [name, value] : manifest.items())
                if (value == hex) found = name;
            EXPECT_EQ(found, frame.cryptomattes[0].names[(pixel + rank) % 3]) << pixel << channel;
        }
        EXPECT_EQ(parts[0].at(pixel, "CryptoObject01.R"), 0.0f);  // empty rank: id 0
    }
}

TEST(ExrFrame, MultipartKeepsDwaaOnTheBeautyOnly) {
    const auto dir = test::output_dir("multipart");
    OutputDesc out;
    out.multipart = true;
    out.compression = "dwaa";
    const auto path = dir / "frame.exr";
    const auto result = write_exr_frame(path, test::make_frame(), out, test_info());
    EXPECT_TRUE(result.notes.empty());
    const auto parts = read_exr(path);
    ASSERT_EQ(parts.size(), 7u);  // rgba, five AOVs, one Cryptomatte
    EXPECT_EQ(channel_set(parts).size(), exr_channel_names(test::make_frame()).size());
    for (const auto& p : parts) {
        const std::string name = p.spec.get_string_attribute("oiio:subimagename");
        const std::string compression = p.spec.get_string_attribute("compression");
        if (name == "rgba")
            EXPECT_EQ(compression.substr(0, 4), "dwaa");
        else
            EXPECT_EQ(compression, "zip") << name;
        // Every part carries the metadata a compositor may read from it.
        EXPECT_EQ(p.spec.get_string_attribute("colorSpace"), "ACEScg") << name;
        EXPECT_EQ(p.spec.get_int_attribute("yuz:frame"), 7) << name;
    }
    EXPECT_EQ(parts[3].at(2, "P.X"), as_half(25.0f));
}

TEST(ExrFrame, SinglePartWithDataChannelsRefusesDwaa) {
    const auto dir = test::output_dir("dwaa_single");
    OutputDesc out;
    out.compression = "dwab";
    const auto result = write_exr_frame(dir / "mixed.exr", test::make_frame(), out, test_info());
    ASSERT_EQ(result.notes.size(), 1u);
    EXPECT_NE(result.notes[0].find("zip"), std::string::npos);
    EXPECT_EQ(read_exr(dir / "mixed.exr")[0].spec.get_string_attribute("compression"), "zip");

    auto beauty_only = test::make_frame();
    beauty_only.aovs.clear();
    beauty_only.cryptomattes.clear();
    EXPECT_TRUE(write_exr_frame(dir / "beauty.exr", beauty_only, out, test_info()).notes.empty());
    EXPECT_EQ(read_exr(dir / "beauty.exr")[0].spec.get_string_attribute("compression").substr(0, 4),
              "dwab");

    out.compression = "jpeg";
    EXPECT_THROW(write_exr_frame(dir / "bad.exr", beauty_only, out, test_info()), InputError);
    EXPECT_FALSE(fs::exists(dir / "bad.exr"));
}

TEST(ExrFrame, TheSameFrameGivesTheSameBytes) {
    const auto dir = test::output_dir("deterministic");
    OutputDesc out;
    out.multipart = true;
    write_exr_frame(dir / "a.exr", test::make_frame(), out, test_info());
    write_exr_frame(dir / "b.exr", test::make_frame(), out, test_info());
    auto bytes = [](const fs::path& p) {
        std::ifstream in(p, std::ios::binary);
        return std::string((std::istreambuf_iterator<char>(in)), {});
    };
    EXPECT_EQ(bytes(dir / "a.exr"), bytes(dir / "b.exr"));  // no wall-clock stamp inside
    EXPECT_EQ(read_exr(dir / "a.exr")[0].spec.get_string_attribute("DateTime"), "");
}

TEST(ExrFrame, SinglePartHoldsTheSameValuesAsMultipart) {
    // The single-part file interleaves every layer into one part; each of its channels must
    // hold exactly what the multipart file's part of that name holds.
    const auto dir = test::output_dir("single_vs_multi");
    OutputDesc out;
    out.pixel_type = ExrPixelType::Float;
    const FrameBuffer frame = test::make_frame(7, 4);
    write_exr_frame(dir / "single.exr", frame, out, test_info());
    out.multipart = true;
    write_exr_frame(dir / "multi.exr", frame, out, test_info());
    const auto single = read_exr(dir / "single.exr");
    const auto multi = read_exr(dir / "multi.exr");
    ASSERT_EQ(single.size(), 1u);
    ASSERT_EQ(multi.size(), 1 + frame.aovs.size() + frame.cryptomattes.size());
    EXPECT_EQ(channel_set(single), channel_set(multi));
    int compared = 0;
    for (const auto& part : multi)
        for (const auto& channel : part.spec.channelnames)
            for (int pixel = 0; pixel < 7 * 4; ++pixel, ++compared)
                ASSERT_EQ(single[0].at(pixel, channel), part.at(pixel, channel))
                    << channel << " pixel " << pixel;
    EXPECT_EQ(compared, 7 * 4 * static_cast<int>(channel_set(multi).size()));
}

TEST(ExrFrame, FailedWriteLeavesNoPartialFile) {
    const auto dir = test::output_dir("atomic");
    const auto path = dir / "frame.0007.exr";
    write_exr_frame(path, test::make_frame(), OutputDesc{}, test_info());
    // Only the finished file: no temporary left behind.
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
    std::ifstream before_in(path, std::ios::binary);
    const std::string before((std::istreambuf_iterator<char>(before_in)), {});

    // The writer cannot create its temporary file: the write fails, the old frame survives.
    fs::create_directory(temporary_path_for(path));
    auto other = test::make_frame();
    other.beauty[0] = 42;
    EXPECT_ANY_THROW(write_exr_frame(path, other, OutputDesc{}, test_info()));
    fs::remove(temporary_path_for(path));
    std::ifstream after_in(path, std::ios::binary);
    const std::string after((std::istreambuf_iterator<char>(after_in)), {});
    EXPECT_EQ(before, after);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);

    // A frame buffer whose sizes disagree never reaches the disk.
    auto broken = test::make_frame();
    broken.aovs[1].pixels.pop_back();
    EXPECT_THROW(write_exr_frame(dir / "broken.exr", broken, OutputDesc{}, test_info()),
                 std::invalid_argument);
    EXPECT_FALSE(fs::exists(dir / "broken.exr"));
}

}  // namespace yuz
