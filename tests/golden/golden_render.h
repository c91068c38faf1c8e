#pragma once
// Renders a few frames of a golden scene in-process, exactly as `yuz render` writes them
// (load_clip, ClipFrames jobs: pose, render, write the EXR, graded EXR and PNG preview), and
// checks every file written against its reference under tests/golden/ref/<case>/.

#include <filesystem>
#include <string>
#include <vector>

namespace yuz::golden {

struct GoldenCase {
    std::string name;             // reference folder tests/golden/ref/<name>/
    std::filesystem::path scene;  // a scene file
    std::vector<int> frames;      // clip frames (numbered from 1)
    bool all_channels = false;    // keep every AOV and Cryptomatte channel, not just R G B A
};

std::filesystem::path golden_dir();                         // tests/golden in the source tree
std::filesystem::path output_dir(const std::string& name);  // build/test-output/golden/<name>

// Renders the case's frames into `out` (emptied first); returns the files written, relative
// to `out`, sorted.
std::vector<std::filesystem::path> render_case(const GoldenCase& c,
                                               const std::filesystem::path& out);

// YUZ_UPDATE_GOLDEN=1 in the environment.
bool updating_references();

// Renders the case and compares every written file with its reference; with
// YUZ_UPDATE_GOLDEN=1 rewrites the references that differ instead. Returns "" on success, else the
// failure messages (naming the files a person should open).
std::string check_case(const GoldenCase& c);

// As check_case, but against another case's references (to show a changed scene fails)
// (only the frames `c` renders) and never updating them.
std::string check_against(const GoldenCase& c, const std::string& reference_case);

}  // namespace yuz::golden
