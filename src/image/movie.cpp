#include "image/movie.h"

#include <fmt/core.h>

#include <stdexcept>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/subprocess.h"

namespace yuz {

std::vector<std::string> movie_command(const MovieRequest& r, const std::filesystem::path& output) {
    std::vector<std::string> argv = {r.ffmpeg,
                                     "-nostdin",
                                     "-hide_banner",
                                     "-loglevel",
                                     "error",
                                     "-y",
                                     "-framerate",
                                     std::to_string(r.fps),
                                     "-start_number",
                                     std::to_string(r.first_frame),
                                     // Read frame_count frames (stop half a frame before the
                                     // next). An output -frames:v limit would instead end the
                                     // whole file there and cut the sound short.
                                     "-t",
                                     fmt::format("{:.6f}", (r.frame_count - 0.5) / r.fps),
                                     "-i",
                                     r.frames.string()};
    if (!r.audio.empty()) argv.insert(argv.end(), {"-i", r.audio.string()});
    argv.insert(argv.end(),
                {// yuv420p needs even sizes; the PNGs are sRGB so convert with and tag BT.709.
                 "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2,scale=out_color_matrix=bt709:out_range=tv",
                 "-c:v", "libx264", "-preset", "medium", "-crf", "18", "-pix_fmt", "yuv420p",
                 "-color_primaries", "bt709", "-color_trc", "iec61966-2-1", "-colorspace", "bt709",
                 "-r", std::to_string(r.fps)});
    if (!r.audio.empty()) argv.insert(argv.end(), {"-c:a", "aac", "-b:a", "192k"});
    argv.insert(argv.end(), {"-movflags", "+faststart", "-f", "mp4", output.string()});
    return argv;
}

void make_movie(const MovieRequest& request) {
    if (request.frame_count <= 0) throw std::invalid_argument("a movie needs at least one frame");
    if (!request.audio.empty() && !std::filesystem::is_regular_file(request.audio))
        throw InputError(FileLoc{request.audio.string()}, "audio file not found");
    std::filesystem::create_directories(
        request.output.parent_path().empty() ? "." : request.output.parent_path());
    write_file_atomically(request.output, [&](const std::filesystem::path& tmp) {
        const ProcessResult result = run_process(movie_command(request, tmp), Capture::Errors,
                                                 "install ffmpeg: apt-get install ffmpeg");
        if (result.exit_code != 0)
            throw std::runtime_error(fmt::format("ffmpeg failed making {} (exit {}): {}",
                                                 request.output.string(), result.exit_code,
                                                 result.errors));
    });
}

}  // namespace yuz
