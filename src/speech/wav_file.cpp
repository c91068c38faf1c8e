#include "speech/wav_file.h"

#include <fmt/format.h>

#include <array>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"

namespace yuz {

namespace {

void put_u32(std::string& s, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
void put_u16(std::string& s, std::uint16_t v) {
    for (int i = 0; i < 2; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
std::uint32_t get_u32(const char* p) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(p[i]);
    return v;
}
std::uint16_t get_u16(const char* p) {
    return static_cast<std::uint16_t>(static_cast<unsigned char>(p[0]) |
                                      (static_cast<unsigned char>(p[1]) << 8));
}

struct ParsedWav {
    WavInfo info;
    std::streamoff data_offset = 0;
    std::uint32_t data_bytes = 0;
};

ParsedWav parse_wav(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open the audio file", path.string()));
    auto fail = [&](const std::string& why) {
        return InputError(fmt::format("{}: {}", path.string(), why));
    };
    std::array<char, 12> riff{};
    if (!in.read(riff.data(), riff.size()) || std::memcmp(riff.data(), "RIFF", 4) != 0 ||
        std::memcmp(riff.data() + 8, "WAVE", 4) != 0) {
        throw fail("not a RIFF WAVE file");
    }
    ParsedWav w;
    bool have_fmt = false;
    std::array<char, 8> chunk{};
    while (in.read(chunk.data(), chunk.size())) {
        const std::uint32_t size = get_u32(chunk.data() + 4);
        const std::streamoff body = in.tellg();
        if (std::memcmp(chunk.data(), "fmt ", 4) == 0) {
            if (size < 16) throw fail("the fmt chunk is too short");
            std::array<char, 16> f{};
            if (!in.read(f.data(), f.size())) throw fail("the fmt chunk is truncated");
            std::uint16_t format = get_u16(f.data());
            w.info.channels = get_u16(f.data() + 2);
            w.info.sample_rate = static_cast<int>(get_u32(f.data() + 4));
            w.info.bits_per_sample = get_u16(f.data() + 14);
            if (format == 0xFFFE && size >= 40) {  // WAVE_FORMAT_EXTENSIBLE: the sub-format decides
                std::array<char, 24> ext{};
                if (!in.read(ext.data(), ext.size())) throw fail("the fmt chunk is truncated");
                format = get_u16(ext.data() + 8);
            }
            if (format != 1 && format != 3)
                throw fail(fmt::format("unsupported WAV encoding {} (PCM or float only)", format));
            w.info.is_float = format == 3;
            if (w.info.channels < 1 || w.info.sample_rate < 1 || w.info.bits_per_sample % 8 != 0 ||
                w.info.bits_per_sample < 8 || w.info.bits_per_sample > 64) {
                throw fail("the fmt chunk describes no usable audio");
            }
            have_fmt = true;
        } else if (std::memcmp(chunk.data(), "data", 4) == 0) {
            if (!have_fmt) throw fail("the data chunk comes before the fmt chunk");
            w.data_offset = body;
            w.data_bytes = size;
            const std::int64_t frame_bytes = w.info.channels * (w.info.bits_per_sample / 8);
            in.seekg(0, std::ios::end);
            const std::streamoff available = in.tellg() - body;
            if (available < static_cast<std::streamoff>(size))
                throw fail("the data chunk is truncated");
            w.info.frames = size / frame_bytes;
            return w;
        }
        in.clear();
        in.seekg(body + static_cast<std::streamoff>(size + (size & 1)));
    }
    throw fail(have_fmt ? "no data chunk" : "no fmt chunk");
}

}  // namespace

Ticks WavInfo::duration() const {
    if (sample_rate <= 0) return 0;
    return frames * kTicksPerSecond / sample_rate;
}

void write_wav_mono16(const std::filesystem::path& path, const std::vector<std::int16_t>& samples,
                      int sample_rate) {
    std::string bytes;
    const auto data_bytes = static_cast<std::uint32_t>(samples.size() * 2);
    bytes += "RIFF";
    put_u32(bytes, 36 + data_bytes);
    bytes += "WAVEfmt ";
    put_u32(bytes, 16);
    put_u16(bytes, 1);  // PCM
    put_u16(bytes, 1);  // mono
    put_u32(bytes, static_cast<std::uint32_t>(sample_rate));
    put_u32(bytes, static_cast<std::uint32_t>(sample_rate * 2));
    put_u16(bytes, 2);
    put_u16(bytes, 16);
    bytes += "data";
    put_u32(bytes, data_bytes);
    for (std::int16_t s : samples) put_u16(bytes, static_cast<std::uint16_t>(s));
    write_file_atomically(path, [&](const std::filesystem::path& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        if (!out)
            throw std::runtime_error(fmt::format("{}: cannot write the audio file", path.string()));
    });
}

WavInfo read_wav_info(const std::filesystem::path& path) {
    return parse_wav(path).info;
}

std::vector<std::int16_t> read_wav_mono16(const std::filesystem::path& path, int* sample_rate) {
    const ParsedWav w = parse_wav(path);
    if (w.info.channels != 1 || w.info.bits_per_sample != 16 || w.info.is_float) {
        throw InputError(fmt::format("{}: not a mono 16-bit PCM WAV", path.string()));
    }
    std::ifstream in(path, std::ios::binary);
    in.seekg(w.data_offset);
    std::string raw(static_cast<std::size_t>(w.info.frames) * 2, '\0');
    in.read(raw.data(), static_cast<std::streamsize>(raw.size()));
    std::vector<std::int16_t> samples(static_cast<std::size_t>(w.info.frames));
    for (std::size_t i = 0; i < samples.size(); ++i) {
        samples[i] = static_cast<std::int16_t>(get_u16(raw.data() + 2 * i));
    }
    if (sample_rate) *sample_rate = w.info.sample_rate;
    return samples;
}

}  // namespace yuz
