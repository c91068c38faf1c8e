// End-to-end tests of `yuz render` as a farm or an overnight user runs it: frames split across
// runs, thread counts, a killed render resumed, a damaged frame re-rendered, Ctrl-C, and a bad
// scene. Pixels and channel lists are compared, never file bytes (headers carry a render time).

#include <OpenImageIO/imagebuf.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace yuz {
namespace {

namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;

fs::path scene(const std::string& name) {
    return fs::path(YUZ_SOURCE_DIR) / "tests/render_cli/scenes" / name;
}

fs::path work_dir(const std::string& name) {
    const auto dir = fs::path(YUZ_TEST_OUTPUT_DIR) / "render_cli" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// A running `yuz` with its standard error in a file.
class Yuz {
  public:
    explicit Yuz(std::vector<std::string> args, const fs::path& err) : err_(err) {
        args.insert(args.begin(), YUZ_EXECUTABLE);
        pid_ = ::fork();
        if (pid_ == 0) {
            const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            ::dup2(fd, 2);
            ::dup2(fd, 1);
            std::vector<char*> argv;
            for (auto& a : args) argv.push_back(a.data());
            argv.push_back(nullptr);
            ::execv(argv[0], argv.data());
            ::_exit(127);
        }
    }
    void signal(int sig) const { ::kill(pid_, sig); }
    // The exit code, or 128 + the signal that ended it.
    int wait() {
        int status = 0;
        ::waitpid(pid_, &status, 0);
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    std::string log() const { return slurp(err_); }

  private:
    pid_t pid_ = -1;
    fs::path err_;
};

struct Run {
    int exit_code;
    std::string log;
};

Run render(const fs::path& scene_file, const fs::path& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"render", scene_file.string(), "-o", out.string(), "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    const fs::path err = out.string() + ".log";
    Yuz yuz(args, err);
    const int code = yuz.wait();
    return {code, yuz.log()};
}

// Every channel's name and every pixel of an EXR, as float.
struct Pixels {
    std::vector<std::string> channels;
    std::vector<float> values;
    int width = 0, height = 0;
};

Pixels read_pixels(const fs::path& p) {
    OIIO::ImageBuf buf(p.string());
    Pixels px;
    if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
        ADD_FAILURE() << "cannot read " << p << ": " << buf.geterror();
        return px;
    }
    px.channels = buf.spec().channelnames;
    px.width = buf.spec().width;
    px.height = buf.spec().height;
    px.values.resize(buf.spec().image_pixels() * buf.nchannels());
    buf.get_pixels(buf.roi(), OIIO::TypeDesc::FLOAT, px.values.data());
    return px;
}

// Bit-identical pixels and the same channel list; NaN-free data compared as bytes.
void expect_same_pixels(const fs::path& a, const fs::path& b) {
    const Pixels pa = read_pixels(a), pb = read_pixels(b);
    EXPECT_EQ(pa.channels, pb.channels) << a << " vs " << b;
    ASSERT_EQ(pa.values.size(), pb.values.size()) << a << " vs " << b;
    ASSERT_FALSE(pa.values.empty()) << a;
    EXPECT_EQ(std::memcmp(pa.values.data(), pb.values.data(), pa.values.size() * sizeof(float)), 0)
        << a << " and " << b << " differ";
}

std::vector<std::string> files_in(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.is_regular_file()) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::string frame_name(const std::string& stem, int frame) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s.%04d.exr", stem.c_str(), frame);
    return buf;
}

// Waits (up to a minute) until `dir` holds `count` frames under their real names.
bool wait_for_frames(const fs::path& dir, const std::string& stem, int count) {
    for (int i = 0; i < 6000; ++i) {
        int n = 0;
        for (int f = 1; f <= 8; ++f) n += fs::exists(dir / frame_name(stem, f)) ? 1 : 0;
        if (n >= count) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
}

TEST(render_cli, FramesSplitAcrossRunsMatchOneRun) {
    const auto one = work_dir("split_one"), split = work_dir("split_two");
    const auto whole = render(scene("tiny.toml"), one);
    ASSERT_EQ(whole.exit_code, 0) << whole.log;
    // Two "machines": frames 1-2 and 3-4, into the same folder.
    const auto first = render(scene("tiny.toml"), split, {"--frames", "1-2"});
    const auto second = render(scene("tiny.toml"), split, {"--frames", "3-4"});
    ASSERT_EQ(first.exit_code, 0) << first.log;
    ASSERT_EQ(second.exit_code, 0) << second.log;
    EXPECT_EQ(files_in(split), files_in(one));
    for (int f = 1; f <= 4; ++f)
        expect_same_pixels(one / frame_name("tiny", f), split / frame_name("tiny", f));
}

TEST(render_cli, OneThreadAndTwoThreadsGiveIdenticalPixels) {
    const auto a = work_dir("threads_1"), b = work_dir("threads_2");
    const auto r1 = render(scene("tiny.toml"), a, {"--threads", "1", "--frames", "2-3"});
    const auto r2 = render(scene("tiny.toml"), b, {"--threads", "2", "--frames", "2-3"});
    ASSERT_EQ(r1.exit_code, 0) << r1.log;
    ASSERT_EQ(r2.exit_code, 0) << r2.log;
    for (int f = 2; f <= 3; ++f)
        expect_same_pixels(a / frame_name("tiny", f), b / frame_name("tiny", f));
}

TEST(render_cli, KilledRenderResumesToIdenticalFrames) {
    const auto reference = work_dir("kill_reference"), killed = work_dir("kill_resumed");
    const auto ref = render(scene("long.toml"), reference, {"--threads", "2"});
    ASSERT_EQ(ref.exit_code, 0) << ref.log;

    // SIGKILL once the first frame is written, while the next ones are being rendered.
    Yuz yuz({"render", scene("long.toml").string(), "-o", killed.string(), "--quiet", "--threads",
             "2", "--frames-in-flight", "2"},
            killed.string() + ".log");
    ASSERT_TRUE(wait_for_frames(killed, "long", 1)) << yuz.log();
    yuz.signal(SIGKILL);
    EXPECT_EQ(yuz.wait(), 128 + SIGKILL);
    int written = 0;
    for (int f = 1; f <= 8; ++f) {
        const auto p = killed / frame_name("long", f);
        if (!fs::exists(p)) continue;
        ++written;
        // Whatever has a real name is a whole frame.
        expect_same_pixels(reference / frame_name("long", f), p);
    }
    EXPECT_LT(written, 8) << "the render finished before it could be killed";

    const auto resumed = render(scene("long.toml"), killed, {"--resume", "--threads", "2"});
    ASSERT_EQ(resumed.exit_code, 0) << resumed.log;
    EXPECT_NE(resumed.log.find(", " + std::to_string(written) + " skipped"), std::string::npos)
        << resumed.log;
    for (int f = 1; f <= 8; ++f)
        expect_same_pixels(reference / frame_name("long", f), killed / frame_name("long", f));
    // Only the frames under their real names (a killed process's temporary file may remain,
    // never under a frame's name).
    for (const auto& name : files_in(killed))
        EXPECT_TRUE(name.rfind("long.", 0) == 0 || name.rfind(".tmp-", 0) == 0) << name;
}

TEST(render_cli, ResumeRerendersATruncatedFrame) {
    const auto dir = work_dir("truncated");
    const auto first = render(scene("tiny.toml"), dir, {"--frames", "1-2"});
    ASSERT_EQ(first.exit_code, 0) << first.log;
    const auto kept = dir / "kept.exr";
    fs::copy_file(dir / frame_name("tiny", 2), kept);
    const auto size = fs::file_size(dir / frame_name("tiny", 2));
    fs::resize_file(dir / frame_name("tiny", 2), size / 2);
    const auto untouched_time = fs::last_write_time(dir / frame_name("tiny", 1));

    const auto resumed = render(scene("tiny.toml"), dir, {"--frames", "1-2", "--resume"});
    ASSERT_EQ(resumed.exit_code, 0) << resumed.log;
    EXPECT_NE(resumed.log.find("1 frames rendered, 1 skipped"), std::string::npos) << resumed.log;
    EXPECT_EQ(fs::last_write_time(dir / frame_name("tiny", 1)), untouched_time);
    expect_same_pixels(kept, dir / frame_name("tiny", 2));
}

TEST(render_cli, InterruptStopsCleanlyAndSaysHowToResume) {
    const auto reference = work_dir("sigint_reference"), dir = work_dir("sigint");
    const auto ref = render(scene("long.toml"), reference, {"--threads", "2"});
    ASSERT_EQ(ref.exit_code, 0) << ref.log;
    Yuz yuz(
        {"render", scene("long.toml").string(), "-o", dir.string(), "--quiet", "--threads", "2"},
        dir.string() + ".log");
    ASSERT_TRUE(wait_for_frames(dir, "long", 1)) << yuz.log();
    yuz.signal(SIGINT);
    const int code = yuz.wait();
    const std::string log = yuz.log();
    EXPECT_EQ(code, 1) << log;
    EXPECT_NE(log.find("--resume"), std::string::npos) << log;
    int written = 0;
    for (const auto& name : files_in(dir)) {
        // No temporary file survives a clean stop, and every frame there is whole.
        ASSERT_EQ(name.rfind("long.", 0), 0u) << name;
        ++written;
        expect_same_pixels(reference / name, dir / name);
    }
    EXPECT_LT(written, 8) << log;
}

TEST(render_cli, BadSceneNamesFileLineColumnAndExitsOne) {
    const auto dir = work_dir("bad_scene");
    const auto bad = dir / "bad.toml";
    std::ofstream(bad) << "[script]\ntext = 'a'\n\n[render]\nwidth = \"wide\"\n";
    const auto r = render(bad, dir / "out");
    EXPECT_EQ(r.exit_code, 1) << r.log;
    EXPECT_NE(r.log.find(bad.string() + ":5:9:"), std::string::npos) << r.log;
    EXPECT_FALSE(fs::exists(dir / "out" / frame_name("frame", 1)));
}

TEST(render_cli, DebugPixelLogsThatPixelsPathsAndWritesNothing) {
    // The repro that a bad-sample report names: one pixel of one frame, its paths logged.
    const auto dir = work_dir("debug_pixel");
    const auto r =
        render(scene("tiny.toml"), dir / "out", {"--frame", "2", "--debug-pixel", "3,2"});
    ASSERT_EQ(r.exit_code, 0) << r.log;
    EXPECT_NE(r.log.find("pixel 3,2 of frame 2:"), std::string::npos) << r.log;
    EXPECT_NE(r.log.find("vertex 0:"), std::string::npos) << r.log;
    EXPECT_NE(r.log.find("radiance ("), std::string::npos) << r.log;
    EXPECT_FALSE(fs::exists(dir / "out" / frame_name("tiny", 2)));
    // Without one frame, or outside the frame: a usage error.
    EXPECT_EQ(render(scene("tiny.toml"), dir / "out", {"--debug-pixel", "3,2"}).exit_code, 2);
    const auto outside =
        render(scene("tiny.toml"), dir / "out", {"--frame", "2", "--debug-pixel", "3,9999"});
    EXPECT_EQ(outside.exit_code, 2);
    EXPECT_NE(outside.log.find("outside the"), std::string::npos) << outside.log;
}

// What ffprobe says of one stream kind of a movie: its duration in seconds, or -1 if the movie
// has no such stream.
double stream_seconds(const fs::path& movie, const std::string& kind) {
    const std::string cmd = "ffprobe -v error -select_streams " + kind.substr(0, 1) +
                            " -show_entries stream=duration -of csv=p=0 '" + movie.string() + "'";
    FILE* pipe = ::popen(cmd.c_str(), "r");
    if (!pipe) return -1;
    char line[128] = {0};
    const bool got = std::fgets(line, sizeof line, pipe) != nullptr;
    ::pclose(pipe);
    return got && line[0] != '\n' ? std::atof(line) : -1;
}

// A clip timed by espeak-ng: the sound is written beside the frames and muxed into the movie,
// and the picture lasts as long as the sound: frames cover [0, the sound's end], the last one
// showing the end, so the video is at most two frame periods longer than the sound.
TEST(render_cli, SpokenClipMovieCarriesItsSound) {
    const auto dir = work_dir("spoken");
    const auto r = render(scene("spoken.toml"), dir / "out");
    ASSERT_EQ(r.exit_code, 0) << r.log;
    const fs::path wav = dir / "out" / "spoken.wav", movie = dir / "out" / "spoken.mp4";
    ASSERT_TRUE(fs::exists(wav)) << r.log;
    ASSERT_TRUE(fs::exists(movie)) << r.log;
    const double video = stream_seconds(movie, "video"), audio = stream_seconds(movie, "audio");
    ASSERT_GT(video, 0.3) << "no video stream in " << movie;
    ASSERT_GT(audio, 0.3) << "no audio stream in " << movie;
    EXPECT_GE(video + 0.005, audio);
    EXPECT_LE(video - audio, 2 / 25.0 + 0.005);
    int frames = 0;
    for (const auto& name : files_in(dir / "out")) frames += name.ends_with(".exr");
    EXPECT_NEAR(frames / 25.0, video, 0.041);
}

}  // namespace
}  // namespace yuz
