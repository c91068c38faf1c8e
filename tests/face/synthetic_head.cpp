#include "face/synthetic_head.h"

#include <cmath>
#include <fstream>

#include <fmt/core.h>
#include <fmt/ostream.h>

#include "core/error.h"
#include "face/head_loader.h"

namespace yuz::test {

namespace {
float radians(float degrees) {
    return degrees * 3.14159265358979f / 180;
}
}  // namespace

std::filesystem::path fresh_dir(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(YUZ_TEST_OUTPUT_DIR) / "face" / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path) << text;
}

std::string head_load_error(const std::filesystem::path& dir) {
    try {
        load_head(dir);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

std::filesystem::path write_synthetic_head(const std::filesystem::path& dir,
                                           const SyntheticHead& o) {
    std::filesystem::create_directories(dir);
    std::ofstream obj(dir / "skin.obj"), attr(dir / "skin.attr");
    attr << "# TAG JAW_WEIGHT LID LID_WEIGHT\n";
    int vertex_count = 0;
    // The skin: x in [-80, 80], y in [-100, 100], bulging towards +z. The mouth line (y = -40,
    // |x| <= 25) is BOTH; above is UPPER, below LOWER with a jaw weight of 1 at the middle of
    // the lower lip falling to 1/3 at the mouth corners and beyond.
    for (int r = 0; r < o.rows; ++r) {
        for (int c = 0; c < o.columns; ++c) {
            const float x = -80 + 160.0f * c / (o.columns - 1);
            const float y = -100 + 200.0f * r / (o.rows - 1);
            const float z = 40 * std::cos(x / 160 * 3.14159265f) * std::cos(y / 400 * 3.14159265f);
            fmt::print(obj, "v {} {} {}\n", x, y, z);
            const float across = std::min(1.0f, std::abs(x) / 25);
            const float lip_weight = 1 - across * 2 / 3;
            if (std::abs(y - kMouthY) < 1e-3f)
                fmt::print(attr, "BOTH {} - 0\n", lip_weight);
            else if (y > kMouthY)
                fmt::print(attr, "UPPER 0 - 0\n");
            else
                fmt::print(attr, "LOWER {} - 0\n", lip_weight);
            ++vertex_count;
        }
    }
    fmt::print(obj, "usemtl skin\n");
    for (int r = 0; r + 1 < o.rows; ++r)
        for (int c = 0; c + 1 < o.columns; ++c) {
            const int a = r * o.columns + c + 1;
            fmt::print(obj, "f {} {} {} {}\n", a, a + 1, a + 1 + o.columns, a + o.columns);
        }

    // The lids: patches of a shell about each eye, p = c + (x, s sin e, s cos e) with
    // s = sqrt(shell^2 - x^2), so that turning about the x axis through c changes e only.
    // Upper lid from 40 degrees of elevation down to its margin, lower lid from its margin
    // down to -35 degrees.
    for (const glm::vec3& eye : {kEyeLeft, kEyeRight}) {
        const char side = eye.x > 0 ? 'L' : 'R';
        for (int lid = 0; lid < 2; ++lid) {
            const bool upper = lid == 0;
            const float top = upper ? 40 : kLowerMarginDegrees;
            const float bottom = upper ? kUpperMarginDegrees : -35;
            const int first = vertex_count + 1;
            for (int r = 0; r < kLidRows; ++r) {
                const float e = radians(top + (bottom - top) * r / (kLidRows - 1));
                for (int c = 0; c < kLidColumns; ++c) {
                    const float x = -9 + 18.0f * c / (kLidColumns - 1);
                    const float s = std::sqrt(kLidShell * kLidShell - x * x);
                    fmt::print(obj, "v {} {} {}\n", eye.x + x, eye.y + s * std::sin(e),
                               eye.z + s * std::cos(e));
                    // The upper lid's weight rises to 1 at its margin (the last row).
                    if (upper)
                        fmt::print(attr, "EYEBLINK 0 {} {}\n", side,
                                   static_cast<float>(r) / (kLidRows - 1));
                    else
                        fmt::print(attr, "UPPER 0 - 0\n");
                    ++vertex_count;
                }
            }
            for (int r = 0; r + 1 < kLidRows; ++r)
                for (int c = 0; c + 1 < kLidColumns; ++c) {
                    const int a = first + r * kLidColumns + c;
                    fmt::print(obj, "f {} {} {} {}\n", a, a + kLidColumns, a + kLidColumns + 1,
                               a + 1);
                }
        }
    }

    std::ofstream toml(dir / "head.toml");
    toml << "name = \"synthetic\"\nunits = \"mm\"\nformula = \"parke-waters-1996\"\n\n"
            "[mesh]\nskin = \"skin.obj\"\nattributes = \"skin.attr\"\n\n";
    // Named muscles: a smile pair (LOWER), a brow pair (UPPER), a BOTH pair at the mouth.
    const auto muscle = [&](const std::string& name, glm::vec3 attach, glm::vec3 insert, float fs,
                            float ff, float zone, const char* tag, const char* formula) {
        fmt::print(toml,
                   "[[muscle]]\nname = \"{}\"\nattachment = [{}, {}, {}]\ninsertion = [{}, {}, "
                   "{}]\nfall_start = {}\nfall_finish = {}\nzone_degrees = {}\nclamp = 1.0\ntag "
                   "= \"{}\"\n{}\n",
                   name, attach.x, attach.y, attach.z, insert.x, insert.y, insert.z, fs, ff, zone,
                   tag, formula[0] ? fmt::format("formula = \"{}\"\n", formula) : "");
    };
    for (int s = 0; s < 2; ++s) {
        const float sx = s == 0 ? 1.0f : -1.0f;
        const char* side = s == 0 ? "L" : "R";
        muscle(fmt::format("{}_Zygomatic_Major", side), {sx * 60, 0, 30}, {sx * 25, -38, 38}, 5, 70,
               40, "LOWER", "");
        muscle(fmt::format("{}_Frontalis", side), {sx * 30, 90, 20}, {sx * 30, 45, 35}, 5, 60, 40,
               "UPPER", "waters1987");
        muscle(fmt::format("{}_Orbicularis_Horizontal", side), {sx * 50, -40, 30},
               {sx * 20, -40, 38}, 5, 45, 40, "BOTH", "");
        for (int m = 0; m < o.muscles; ++m) {
            const float y = -80 + 160.0f * m / std::max(1, o.muscles - 1);
            muscle(fmt::format("{}_Extra_{}", side, m), {sx * 75, y, 10}, {sx * 30, y * 0.8f, 35},
                   5, 60, 35, y > kMouthY ? "UPPER" : "LOWER", "");
        }
    }
    fmt::print(toml,
               "[jaw]\npivot = [0, -10, -60]\naxis = [1, 0, 0]\nmax_degrees = 30\n\n"
               "[[eye]]\nside = \"left\"\ncenter = [{}, {}, {}]\neyeball_radius = {}\n"
               "iris_diameter = 11.8\npupil_diameter = 3.5\ncornea_radius = 7.8\n"
               "gaze_limits = {{ yaw = 35.0, up = 20.0, down = 25.0 }}\n\n"
               "[[eye]]\nside = \"right\"\ncenter = [{}, {}, {}]\neyeball_radius = {}\n"
               "iris_diameter = 11.8\npupil_diameter = 3.5\n\n"
               "[[eyelid]]\nside = \"left\"\naxis = [1, 0, 0]\nclosed_degrees = {}\n\n"
               "[[eyelid]]\nside = \"right\"\naxis = [1, 0, 0]\nclosed_degrees = {}\n\n",
               kEyeLeft.x, kEyeLeft.y, kEyeLeft.z, kEyeballRadius, kEyeRight.x, kEyeRight.y,
               kEyeRight.z, kEyeballRadius, o.lid_closed_degrees, o.lid_closed_degrees);
    toml << "[teeth]\nincisor_point = [0, -42, 30]\narch_width = 52.0\narch_depth = 46.0\n"
            "lower_scale = 0.94\nlower_offset = [0, -1.0, -2.5]\ndetail = 1\n\n"
            "[tongue]\norigin = [0, -20, -30]\nscale = 10.0\n\n"
            "[materials.skin]\nalbedo = [0.6, 0.42, 0.34]\nroughness = 0.45\nspecular = 0.03\n\n";
    toml << o.extra_toml;
    return dir;
}

}  // namespace yuz::test
