#pragma once
// WAV files: yuz writes the synthesized speech as mono 16-bit PCM (what espeak-ng produces),
// and reads a recorded WAV's format and length (any PCM or float WAV) to time a clip by it.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/ticks.h"

namespace yuz {

struct WavInfo {
    int sample_rate = 0;
    int channels = 0;
    int bits_per_sample = 0;
    bool is_float = false;
    std::int64_t frames = 0;  // samples per channel

    // The length in ticks (exact when the rate divides kTicksPerSecond, as 22050 and 48000 do).
    Ticks duration() const;
};

// Writes `samples` as a mono 16-bit PCM WAV, atomically (core/atomic_file.h).
void write_wav_mono16(const std::filesystem::path& path, const std::vector<std::int16_t>& samples,
                      int sample_rate);

// Reads a WAV's header. Not a RIFF WAVE file, a truncated header, or an unsupported encoding
// is an InputError naming the file.
WavInfo read_wav_info(const std::filesystem::path& path);

// Reads a mono 16-bit PCM WAV's samples (as write_wav_mono16 writes them).
std::vector<std::int16_t> read_wav_mono16(const std::filesystem::path& path, int* sample_rate);

}  // namespace yuz
