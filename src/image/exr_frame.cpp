#include "image/exr_frame.h"

#include <OpenEXR/ImfTimeCode.h>
#include <OpenImageIO/imageio.h>
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/error.h"
#include "image/cryptomatte.h"
#include "image/exr_parts.h"

namespace yuz {

namespace {

// OpenEXR's lossless codecs, and the lossy ones yuz allows on the beauty only.
bool is_lossless(const std::string& c) {
    return c == "none" || c == "zip" || c == "zips" || c == "piz" || c == "rle";
}
bool is_lossy(const std::string& c) {
    return c == "dwaa" || c == "dwab";
}

void check_compression(const std::string& c) {
    if (!is_lossless(c) && !is_lossy(c))
        throw InputError(fmt::format(
            "output.compression: unknown '{}' (use zip, zips, piz, rle, none, dwaa or dwab)", c));
}

// FrameBuffer matrices map column vectors (p' = M p) and are stored row by row; OpenEXR's
// Imath matrices map row vectors (p' = p M), so the file holds the transpose.
void set_matrix(OIIO::ImageSpec& spec, const char* name, const std::vector<float>& m) {
    if (m.size() != 16) return;
    float t[16];
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) t[c * 4 + r] = m[r * 4 + c];
    spec.attribute(name, OIIO::TypeMatrix44, t);
}

void set_metadata(OIIO::ImageSpec& spec, const FrameBuffer& frame, const ExrFrameInfo& info) {
    // OpenImageIO keeps oiio:ColorSpace to itself (EXR files read back as "Linear"), so the
    // name goes into a plain attribute that compositors show.
    spec.attribute("colorSpace", info.working_space);
    // OpenImageIO would stamp the wall-clock time; an empty value keeps it out, so the same
    // frame always gives the same bytes.
    spec.attribute("DateTime", "");
    if (info.chromaticities)
        spec.attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8),
                       info.chromaticities->data());
    const int fps[2] = {info.fps, 1};
    spec.attribute("FramesPerSecond", OIIO::TypeRational, fps);
    if (const auto tc = smpte_timecode(frame.frame, info.fps))
        spec.attribute("smpte:TimeCode", OIIO::TypeTimeCode, tc->data());
    set_matrix(spec, "worldToCamera", frame.world_to_camera);
    set_matrix(spec, "worldToNDC", frame.world_to_ndc);
    spec.attribute("Software", "yuz " + info.version);
    spec.attribute("yuz:version", info.version);
    spec.attribute("yuz:frame", frame.frame);
    spec.attribute("yuz:sceneHash", info.scene_hash);
    spec.attribute("yuz:graded", info.graded ? 1 : 0);
    spec.attribute("yuz:badSamples", static_cast<int>(std::min<std::uint64_t>(
                                         frame.bad_samples, std::numeric_limits<int>::max())));
    for (const auto& [key, value] : frame.string_attributes) spec.attribute("yuz:" + key, value);
    for (const auto& [key, value] : frame.number_attributes) {
        // Counts (spp) stay integers; measurements (render time) are floats.
        if (value == std::floor(value) && std::abs(value) < 2e9)
            spec.attribute("yuz:" + key, static_cast<int>(value));
        else
            spec.attribute("yuz:" + key, static_cast<float>(value));
    }
    for (const auto& crypto : frame.cryptomattes) {
        const std::string prefix = "cryptomatte/" + cryptomatte_key(crypto.name) + "/";
        spec.attribute(prefix + "name", crypto.name);
        spec.attribute(prefix + "hash", "MurmurHash3_32");
        spec.attribute(prefix + "conversion", "uint32_to_float32");
        spec.attribute(prefix + "manifest", cryptomatte_manifest(crypto.names));
    }
    // Written last in the header only by yuz's writer: a file without it is not a yuz frame
    // (for example one from an older layout), whatever its channels.
    spec.attribute("yuz:complete", 1);
}

OIIO::ImageSpec part_spec(const ExrPart& part, const FrameBuffer& frame, const OutputDesc& output,
                          const ExrFrameInfo& info, const std::string& compression) {
    const OIIO::TypeDesc base =
        output.pixel_type == ExrPixelType::Float ? OIIO::TypeFloat : OIIO::TypeHalf;
    OIIO::ImageSpec spec(frame.width, frame.height, static_cast<int>(part.channels.size()), base);
    spec.channelnames = part.channels;
    spec.channelformats.clear();
    for (bool full : part.full_float) spec.channelformats.push_back(full ? OIIO::TypeFloat : base);
    spec.alpha_channel = part.alpha_channel;
    spec.attribute("compression", compression);
    spec.attribute("oiio:subimagename", part.name);
    set_metadata(spec, frame, info);
    return spec;
}

// A light seen directly can be brighter than half float's largest value; it is written as
// that value rather than as infinity, which compositing operations would spread.
void clamp_to_half_range(const std::vector<bool>& full_float, float* pixels, std::size_t count) {
    constexpr float half_max = 65504.0f;
    const std::size_t nc = full_float.size();
    for (std::size_t c = 0; c < nc; ++c) {
        if (full_float[c]) continue;
        for (std::size_t i = c; i < count; i += nc)
            pixels[i] = std::clamp(pixels[i], -half_max, half_max);
    }
}

// One part from bands of rows, so no copy of the whole frame is ever made.
void write_merged(const std::filesystem::path& tmp, const MergedRows& rows,
                  const OIIO::ImageSpec& spec, bool half) {
    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out) throw std::runtime_error("cannot write EXR: " + OIIO::geterror());
    auto fail = [&](const char* what) {
        throw std::runtime_error(
            fmt::format("{}: {} failed: {}", tmp.string(), what, out->geterror()));
    };
    if (!out->open(tmp.string(), spec)) fail("open");
    constexpr int kBand = 32;  // rows: a multiple of every codec's block (zip 16, piz 32)
    const std::size_t row_values =
        static_cast<std::size_t>(spec.width) * rows.part().channels.size();
    std::vector<float> band(kBand * row_values);
    for (int y0 = 0; y0 < spec.height; y0 += kBand) {
        const int y1 = std::min(y0 + kBand, spec.height);
        const std::size_t count = static_cast<std::size_t>(y1 - y0) * row_values;
        rows.fill(y0, y1, band.data());
        if (half) clamp_to_half_range(rows.part().full_float, band.data(), count);
        if (!out->write_scanlines(y0, y1, 0, OIIO::TypeFloat, band.data())) fail("writing pixels");
    }
    if (!out->close()) fail("close");
}

void write_parts(const std::filesystem::path& tmp, const std::vector<ExrPart>& parts,
                 const std::vector<OIIO::ImageSpec>& specs) {
    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out) throw std::runtime_error("cannot write EXR: " + OIIO::geterror());
    auto fail = [&](const char* what) {
        throw std::runtime_error(
            fmt::format("{}: {} failed: {}", tmp.string(), what, out->geterror()));
    };
    if (parts.size() > 1 && !out->supports("multiimage"))
        throw std::runtime_error("this OpenImageIO cannot write multi-part EXR files");
    if (!out->open(tmp.string(), static_cast<int>(specs.size()), specs.data())) fail("open");
    for (std::size_t i = 0; i < parts.size(); ++i) {
        if (i > 0 && !out->open(tmp.string(), specs[i], OIIO::ImageOutput::AppendSubimage))
            fail("opening a part");
        if (!out->write_image(OIIO::TypeFloat, parts[i].pixels.data())) fail("writing pixels");
    }
    if (!out->close()) fail("close");
}

}  // namespace

std::optional<std::array<unsigned, 2>> smpte_timecode(int frame, int fps) {
    if (fps <= 0) throw std::invalid_argument("time code needs a positive frame rate");
    // SMPTE 12M counts at most 30 frames a second; 50 and 60 fps count frame pairs, the
    // field-phase flag telling the two apart. Other rates have no time code.
    const int pairs = fps > 30 ? 2 : 1;
    if (fps > 60 || fps % pairs != 0) return std::nullopt;
    const int f = std::max(frame, 0);
    const int frames = f % fps, seconds = (f / fps) % 60, minutes = (f / fps / 60) % 60,
              hours = (f / fps / 3600) % 24;
    Imf::TimeCode tc(hours, minutes, seconds, frames / pairs);
    if (pairs == 2) tc.setFieldPhase(frames % 2 == 1);
    return std::array<unsigned, 2>{tc.timeAndFlags(), tc.userData()};
}

std::vector<std::string> exr_channel_names(const FrameBuffer& layout) {
    std::vector<std::string> names;
    for (const auto& part : split_into_parts(layout, false))
        names.insert(names.end(), part.channels.begin(), part.channels.end());
    return names;
}

ExrWriteResult write_exr_frame(const std::filesystem::path& path, const FrameBuffer& frame,
                               const OutputDesc& output, const ExrFrameInfo& info) {
    check_compression(output.compression);
    if (frame.width <= 0 || frame.height <= 0)
        throw std::invalid_argument("frame buffer has no pixels");
    ExrWriteResult result;
    const std::size_t part_count = 1 + frame.aovs.size() + frame.cryptomattes.size();
    const bool half = output.pixel_type == ExrPixelType::Half;
    std::string data_compression = output.compression;
    if (is_lossy(output.compression)) {
        data_compression = "zip";
        if (!output.multipart && part_count > 1) {
            result.notes.push_back(fmt::format(
                "{} compresses lossily and this single-part file holds data and ID channels: "
                "written with zip instead (set output.multipart to keep {} on the beauty)",
                output.compression, output.compression));
        }
    }
    auto make_directories = [&] {
        std::filesystem::create_directories(path.parent_path().empty() ? "." : path.parent_path());
    };

    if (!output.multipart) {
        const MergedRows rows(frame);
        make_directories();
        const bool lossy_ok = part_count == 1;
        const auto spec = part_spec(rows.part(), frame, output, info,
                                    lossy_ok ? output.compression : data_compression);
        write_file_atomically(
            path, [&](const std::filesystem::path& tmp) { write_merged(tmp, rows, spec, half); });
        return result;
    }
    auto parts = split_into_parts(frame, true);
    if (half)
        for (auto& part : parts)
            clamp_to_half_range(part.full_float, part.pixels.data(), part.pixels.size());
    std::vector<OIIO::ImageSpec> specs;
    for (const auto& part : parts)
        specs.push_back(part_spec(part, frame, output, info,
                                  part.beauty_only ? output.compression : data_compression));
    make_directories();
    write_file_atomically(
        path, [&](const std::filesystem::path& tmp) { write_parts(tmp, parts, specs); });
    return result;
}

}  // namespace yuz
