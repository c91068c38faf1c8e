#include "golden/golden_render.h"

#include <fmt/core.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>

#include "golden/image_compare.h"
#include "schedule/clip.h"
#include "schedule/clip_frames.h"
#include "schedule/progress.h"

namespace yuz::golden {

namespace fs = std::filesystem;

fs::path golden_dir() {
    return fs::path(YUZ_SOURCE_DIR) / "tests" / "golden";
}

fs::path output_dir(const std::string& name) {
    return fs::path(YUZ_TEST_OUTPUT_DIR) / "golden" / name;
}

bool updating_references() {
    const char* v = std::getenv("YUZ_UPDATE_GOLDEN");
    return v && std::string(v) == "1";
}

std::vector<fs::path> render_case(const GoldenCase& c, const fs::path& out) {
    fs::remove_all(out);
    ClipOverrides overrides;
    overrides.output = out;
    const Clip clip = load_clip(c.scene, overrides);
    ClipFrameSettings settings;
    settings.threads = 0;  // the pixels do not depend on it
    settings.scene_hash = clip.scene_hash;
    settings.version = "golden";
    ClipFrames frames(clip.scene, clip.animation.timeline, clip.head, *clip.color, settings);
    ProgressReporter progress(stderr, false, static_cast<int>(c.frames.size()),
                              frames.samples_per_frame());
    const std::atomic<bool> cancel{false};
    for (int f : c.frames) {
        auto job = frames.prepare(f);
        job->render(progress, cancel);
        job->write();
    }
    std::vector<fs::path> written;
    for (const auto& e : fs::recursive_directory_iterator(out))
        if (e.is_regular_file()) written.push_back(fs::relative(e.path(), out));
    std::sort(written.begin(), written.end());
    return written;
}

namespace {

// The main sequence's EXRs keep R G B A unless the case keeps everything; graded EXRs keep
// R G B A; PNG previews are kept whole.
std::vector<std::string> channels_to_keep(const GoldenCase& c, const fs::path& file) {
    if (file.extension() != ".exr") return {};
    if (c.all_channels && file.parent_path().empty()) return {};
    return {"R", "G", "B", "A"};
}

std::string check(const GoldenCase& c, const std::string& reference_case, bool update,
                  bool every_reference) {
    const fs::path out = output_dir(c.name) / "render";
    const fs::path refs = golden_dir() / "ref" / reference_case;
    const auto written = render_case(c, out);
    if (written.empty()) return fmt::format("{}: the render wrote no file\n", c.name);
    if (update) {
        // Only references that no longer match are rewritten: the files carry a render time,
        // so rewriting the rest would show every reference as changed in version control.
        if (fs::exists(refs))
            for (const auto& e : fs::recursive_directory_iterator(refs))
                if (e.is_regular_file() && std::find(written.begin(), written.end(),
                                                     fs::relative(e.path(), refs)) == written.end())
                    fs::remove(e.path());
        int rewritten = 0;
        for (const auto& f : written) {
            if (fs::exists(refs / f) &&
                compare_to_reference(out / f, refs / f, output_dir(c.name) / "failed" / f).ok)
                continue;
            write_reference(out / f, refs / f, channels_to_keep(c, f));
            ++rewritten;
        }
        std::fprintf(stderr, "golden %s: %d of %zu references rewritten in %s\n", c.name.c_str(),
                     rewritten, written.size(), refs.string().c_str());
        return "";
    }
    std::string failures;
    for (const auto& f : written) {
        const fs::path ref = refs / f;
        if (!fs::exists(ref)) {
            failures +=
                fmt::format("{}: no reference {} (YUZ_UPDATE_GOLDEN=1 ctest -R golden makes it)\n",
                            (out / f).string(), ref.string());
            continue;
        }
        const auto r = compare_to_reference(out / f, ref, output_dir(c.name) / "failed" / f);
        if (!r.ok) failures += r.message;
    }
    // A reference the render no longer writes is a change too.
    if (every_reference && fs::exists(refs))
        for (const auto& e : fs::recursive_directory_iterator(refs))
            if (e.is_regular_file() && std::find(written.begin(), written.end(),
                                                 fs::relative(e.path(), refs)) == written.end())
                failures += fmt::format("{}: reference not rendered any more\n", e.path().string());
    return failures;
}

}  // namespace

std::string check_case(const GoldenCase& c) {
    return check(c, c.name, updating_references(), true);
}

std::string check_against(const GoldenCase& c, const std::string& reference_case) {
    return check(c, reference_case, false, false);
}

}  // namespace yuz::golden
