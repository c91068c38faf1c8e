#include "golden/image_compare.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <fmt/core.h>

#include <algorithm>
#include <map>
#include <stdexcept>

namespace yuz::golden {

namespace OIIO = OIIO_NAMESPACE;

namespace {

enum class ChannelClass { Colour, Normal, Position, Depth, Cryptomatte };

ChannelClass classify(const std::string& channel) {
    if (channel.rfind("Crypto", 0) == 0) return ChannelClass::Cryptomatte;
    if (channel.rfind("N.", 0) == 0) return ChannelClass::Normal;
    if (channel.rfind("P.", 0) == 0) return ChannelClass::Position;
    if (channel == "Z") return ChannelClass::Depth;
    return ChannelClass::Colour;
}

const char* class_name(ChannelClass c) {
    switch (c) {
        case ChannelClass::Colour:
            return "colour";
        case ChannelClass::Normal:
            return "normal (N)";
        case ChannelClass::Position:
            return "position (P)";
        case ChannelClass::Depth:
            return "depth (Z)";
        case ChannelClass::Cryptomatte:
            return "Cryptomatte";
    }
    return "";
}

Tolerance tolerance_for(ChannelClass c) {
    switch (c) {
        case ChannelClass::Colour:
            return {0.002, 0.02, 0.05};
        case ChannelClass::Normal:
            return {1e-4, 1e-4, 0};
        case ChannelClass::Position:
            return {0.01, 0.01, 0};
        case ChannelClass::Depth:
            return {0.01, 0.01, 0};
        case ChannelClass::Cryptomatte:
            return {0, 0, 0};
    }
    return {};
}

OIIO::ImageBuf read_float(const std::filesystem::path& path) {
    OIIO::ImageBuf buf(path.string());
    if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT))
        throw std::runtime_error(fmt::format("cannot read {}: {}", path.string(), buf.geterror()));
    return buf;
}

OIIO::ImageBuf select(const OIIO::ImageBuf& src, const std::vector<int>& order) {
    OIIO::ImageBuf out = OIIO::ImageBufAlgo::channels(src, static_cast<int>(order.size()), order);
    if (out.has_error()) throw std::runtime_error(out.geterror());
    return out;
}

// |rendered - reference| scaled so the fail threshold is a mid grey, as an 8-bit RGB PNG.
void write_difference_png(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, Tolerance tol,
                          const std::filesystem::path& path) {
    OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(a, b);
    const int n = diff.nchannels();
    std::vector<int> order = n >= 3 ? std::vector<int>{0, 1, 2} : std::vector<int>{0, 0, 0};
    OIIO::ImageBuf rgb = select(diff, order);
    const float gain = tol.fail > 0 ? static_cast<float>(0.5 / tol.fail) : 1e30f;
    OIIO::ImageBuf amplified = OIIO::ImageBufAlgo::mul(rgb, gain);
    OIIO::ImageBuf clamped = OIIO::ImageBufAlgo::clamp(amplified, 0.0f, 1.0f);
    clamped.set_write_format(OIIO::TypeDesc::UINT8);
    if (!clamped.write(path.string()))
        throw std::runtime_error(fmt::format("cannot write {}", path.string()));
}

}  // namespace

Tolerance tolerance_for_channel(const std::string& channel) {
    return tolerance_for(classify(channel));
}

CompareResult compare_to_reference(const std::filesystem::path& rendered,
                                   const std::filesystem::path& reference,
                                   const std::filesystem::path& failure_dir) {
    CompareResult result;
    const OIIO::ImageBuf ren = read_float(rendered), ref = read_float(reference);
    const auto& rs = ren.spec();
    const auto& fs = ref.spec();
    if (rs.width != fs.width || rs.height != fs.height) {
        result.ok = false;
        result.message = fmt::format("{}: {}x{}, the reference {} is {}x{}\n", rendered.string(),
                                     rs.width, rs.height, reference.string(), fs.width, fs.height);
        return result;
    }
    // Reference channels grouped by class, with their index in each image.
    std::map<ChannelClass, std::pair<std::vector<int>, std::vector<int>>> groups;
    for (int c = 0; c < fs.nchannels; ++c) {
        const std::string name = fs.channel_name(c);
        const int in_rendered = rs.channelindex(name);
        if (in_rendered < 0) {
            result.ok = false;
            result.message +=
                fmt::format("{}: no channel {} (the reference has it)\n", rendered.string(), name);
            continue;
        }
        auto& g = groups[classify(name)];
        g.first.push_back(in_rendered);
        g.second.push_back(c);
    }
    const double pixels = static_cast<double>(fs.width) * fs.height;
    std::vector<std::pair<OIIO::ImageBuf, OIIO::ImageBuf>> failed;
    std::vector<Tolerance> failed_tol;
    for (const auto& [cls, indices] : groups) {
        const Tolerance tol = tolerance_for(cls);
        OIIO::ImageBuf a = select(ren, indices.first), b = select(ref, indices.second);
        const auto cr = OIIO::ImageBufAlgo::compare(a, b, static_cast<float>(tol.fail),
                                                    static_cast<float>(tol.fail));
        const double over_percent = 100.0 * static_cast<double>(cr.nfail) / pixels;
        const bool ok =
            !cr.error && cr.maxerror <= tol.hard_fail && over_percent <= tol.fail_percent;
        if (ok) continue;
        result.ok = false;
        result.message += fmt::format(
            "{} channels of {}: {} pixels ({:.3f}%) differ by more than {} (allowed {}%), "
            "largest difference {:.6g} at pixel ({}, {}) channel {} (hard limit {}), mean {:.3g}\n",
            class_name(cls), rendered.filename().string(), cr.nfail, over_percent, tol.fail,
            tol.fail_percent, cr.maxerror, cr.maxx, cr.maxy,
            fs.channel_name(indices.second[std::max(0, cr.maxc)]), tol.hard_fail, cr.meanerror);
        failed.emplace_back(std::move(a), std::move(b));
        failed_tol.push_back(tol);
    }
    if (result.ok) return result;

    std::filesystem::create_directories(failure_dir);
    const auto ext = rendered.extension().string();
    const auto kept_render = failure_dir / ("rendered" + ext);
    const auto kept_ref = failure_dir / ("reference" + ext);
    std::filesystem::copy_file(rendered, kept_render,
                               std::filesystem::copy_options::overwrite_existing);
    std::filesystem::copy_file(reference, kept_ref,
                               std::filesystem::copy_options::overwrite_existing);
    result.message +=
        fmt::format("rendered: {}\nreference: {}\n", kept_render.string(), kept_ref.string());
    for (std::size_t i = 0; i < failed.size(); ++i) {
        const auto diff = failure_dir / fmt::format("difference-{}.png", i);
        write_difference_png(failed[i].first, failed[i].second, failed_tol[i], diff);
        result.message +=
            fmt::format("difference (x{:.0f}): {}\n",
                        failed_tol[i].fail > 0 ? 0.5 / failed_tol[i].fail : 1e30, diff.string());
    }
    return result;
}

void write_reference(const std::filesystem::path& rendered, const std::filesystem::path& reference,
                     const std::vector<std::string>& keep) {
    std::filesystem::create_directories(reference.parent_path());
    if (keep.empty()) {
        std::filesystem::copy_file(rendered, reference,
                                   std::filesystem::copy_options::overwrite_existing);
        return;
    }
    const OIIO::ImageBuf src = read_float(rendered);
    std::vector<int> order;
    for (const auto& name : keep) {
        const int c = src.spec().channelindex(name);
        if (c < 0)
            throw std::runtime_error(fmt::format("{} has no channel {}", rendered.string(), name));
        order.push_back(c);
    }
    OIIO::ImageBuf out = select(src, order);
    out.set_write_format(OIIO::TypeDesc::HALF);
    out.specmod().attribute("compression", "zip");
    if (!out.write(reference.string()))
        throw std::runtime_error(
            fmt::format("cannot write {}: {}", reference.string(), out.geterror()));
}

}  // namespace yuz::golden
