#pragma once
// Comparing a rendered image file with its golden reference, in the spirit of OpenImageIO's
// testsuite (idiff): per channel class a per-pixel fail threshold, a hard-fail threshold no
// pixel may pass, and a percentage of pixels allowed over the fail threshold.
//
// Tolerance policy (renders are deterministic, so these only absorb rounding):
// - colour channels (beauty, albedo, light layers, graded EXR, PNG previews): fail above 0.002
//   (about one half-float step at 1.0, half an 8-bit step), at most 0.05% of pixels over it,
//   and no pixel off by more than 0.02. Any visible change (a material colour, a muscle, a tag)
//   moves hundreds of pixels by far more.
// - data channels N, P, Z (32-bit float in the files): near-exact, every pixel within N 1e-4,
//   P 0.01 mm, Z 0.01 mm of the reference (room for a compiler's different rounding, nothing a
//   compositor could see); none over.
// - Cryptomatte channels (IDs and coverage): exact.

#include <filesystem>
#include <string>
#include <vector>

namespace yuz::golden {

struct Tolerance {
    double fail = 0;          // per pixel, per channel (absolute)
    double hard_fail = 0;     // no pixel may differ by more
    double fail_percent = 0;  // share of pixels allowed over `fail`
};

Tolerance tolerance_for_channel(const std::string& channel);

struct CompareResult {
    bool ok = true;
    std::string message;  // what differed, with the files to look at
};

// Compares the channels of `reference` with the same-named channels of `rendered` (which
// must hold them all; it may hold more). On failure writes the rendered image, the reference
// and an amplified difference (PNG) into `failure_dir` and names them in the message.
CompareResult compare_to_reference(const std::filesystem::path& rendered,
                                   const std::filesystem::path& reference,
                                   const std::filesystem::path& failure_dir);

// The reference kept for `rendered`: the whole file, or only the channels named in `keep`
// (non-empty), written half with ZIP (Cryptomatte stays float, as the writer made it).
void write_reference(const std::filesystem::path& rendered, const std::filesystem::path& reference,
                     const std::vector<std::string>& keep);

}  // namespace yuz::golden
