#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "image/color_pipeline.h"
#include "image/frame_output.h"
#include "image/frame_paths.h"
#include "image/movie.h"
#include "image/preview.h"
#include "test_frames.h"

namespace yuz {

namespace fs = std::filesystem;

namespace {

// A mono 16-bit PCM WAV of a 440 Hz tone, written by hand.
void write_wav(const fs::path& path, double seconds, int rate = 16000) {
    const auto samples = static_cast<std::uint32_t>(seconds * rate);
    std::ofstream out(path, std::ios::binary);
    auto u32 = [&](std::uint32_t v) { out.write(reinterpret_cast<const char*>(&v), 4); };
    auto u16 = [&](std::uint16_t v) { out.write(reinterpret_cast<const char*>(&v), 2); };
    out << "RIFF";
    u32(36 + samples * 2);
    out << "WAVEfmt ";
    u32(16), u16(1), u16(1), u32(rate), u32(rate * 2), u16(2), u16(16);
    out << "data";
    u32(samples * 2);
    for (std::uint32_t i = 0; i < samples; ++i)
        u16(static_cast<std::uint16_t>(
            static_cast<std::int16_t>(8000 * std::sin(i * 2 * M_PI * 440 / rate))));
}

nlohmann::json probe(const fs::path& movie) {
    const auto report = movie.string() + ".json";
    const std::string cmd = "ffprobe -v error -count_frames -show_streams -of json '" +
                            movie.string() + "' > '" + report + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
    std::ifstream in(report);
    return nlohmann::json::parse(in);
}

}  // namespace

TEST(Movie, H264OfThePreviewsAtTheClipRateWithSound) {
    const auto dir = test::output_dir("movie");
    OutputDesc out;
    out.directory = dir;
    const ColorPipeline color{ColorDesc{}};
    // frames 7 and 8 are left from a longer render: the movie must stop at 6
    for (int f = 1; f <= 8; ++f) {
        auto frame = test::make_frame(33, 17, f);  // odd sizes: the encoder needs even ones
        for (std::size_t i = 0; i < frame.beauty.size(); i += 4) frame.beauty[i] = 0.1f * f;
        write_png_preview(preview_frame_path(out, f), frame, color);
    }
    write_wav(dir / "speech.wav", 0.24);
    const auto movie = make_preview_movie(out, 1, 6, 24, dir / "speech.wav");
    EXPECT_EQ(movie, dir / "frame.mp4");
    ASSERT_TRUE(fs::exists(movie));

    const auto info = probe(movie);
    bool video = false, audio = false;
    for (const auto& s : info["streams"]) {
        if (s["codec_type"] == "video") {
            video = true;
            EXPECT_EQ(s["codec_name"], "h264");
            EXPECT_EQ(s["r_frame_rate"], "24/1");
            EXPECT_EQ(s["nb_read_frames"], "6");
            EXPECT_EQ(s["width"], 34);
        }
        if (s["codec_type"] == "audio") {
            audio = true;
            // all of the sound, not cut where the pictures end being read
            EXPECT_NEAR(std::stod(s["duration"].get<std::string>()), 0.24, 0.03);
        }
    }
    EXPECT_TRUE(video);
    EXPECT_TRUE(audio);
}

TEST(Movie, ClearErrorsWithoutFfmpegOrAudio) {
    const auto dir = test::output_dir("movie_errors");
    MovieRequest request;
    request.frames = dir / "preview" / "frame.%04d.png";
    request.frame_count = 3;
    request.output = dir / "frame.mp4";
    request.ffmpeg = "yuz-test-no-such-ffmpeg";
    try {
        make_movie(request);
        FAIL() << "no error without ffmpeg";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("install ffmpeg"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(request.output));
    EXPECT_TRUE(fs::is_empty(dir));

    request.ffmpeg = "ffmpeg";  // real ffmpeg, but the frames are not there
    EXPECT_THROW(make_movie(request), std::runtime_error);
    EXPECT_TRUE(fs::is_empty(dir));

    request.audio = dir / "missing.wav";
    EXPECT_THROW(make_movie(request), InputError);
}

TEST(Movie, CommandIsAnArgumentVector) {
    MovieRequest r;
    r.frames = "/tmp/a dir/frame.%04d.png";  // a space needs no quoting: no shell runs
    r.frame_count = 10;
    r.fps = 25;
    const auto argv = movie_command(r, "/tmp/out.mp4");
    EXPECT_EQ(argv.front(), "ffmpeg");
    EXPECT_NE(std::find(argv.begin(), argv.end(), "/tmp/a dir/frame.%04d.png"), argv.end());
    EXPECT_NE(std::find(argv.begin(), argv.end(), "libx264"), argv.end());
    EXPECT_EQ(argv.back(), "/tmp/out.mp4");
}

}  // namespace yuz
