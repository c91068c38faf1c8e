#include "app/render_options.h"

#include <fmt/core.h>

#include <cstdlib>
#include <sstream>

#include "core/error.h"

namespace yuz::app {

ClipOverrides ClipArgs::overrides() const {
    ClipOverrides o;
    if (ascii) o.encoding = ScriptEncoding::Ascii;
    o.spp = spp;
    if (!output.empty()) o.output = output;
    return o;
}

std::vector<std::string> ClipArgs::forwarded() const {
    std::vector<std::string> a;
    if (spp) a.insert(a.end(), {"--spp", std::to_string(*spp)});
    if (ascii) a.push_back("--ascii");
    return a;
}

void add_clip_options(CLI::App& cmd, ClipArgs& args) {
    cmd.add_option("scene", args.scene, "Scene file (.toml) or bare script (.txt)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd.add_option("--spp", args.spp, "Samples per pixel (overrides the scene)")
        ->check(CLI::PositiveNumber);
    cmd.add_option("-o,--output", args.output, "Output folder (overrides the scene)");
    cmd.add_flag("--ascii", args.ascii, "Read the script in the thesis's ASCII encoding");
}

std::vector<double> parse_numbers(const std::string& text, std::size_t count,
                                  const std::string& option) {
    std::vector<double> v;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        std::size_t used = 0;
        try {
            v.push_back(std::stod(item, &used));
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0 || used != item.size()) break;
    }
    if (v.size() != count) {
        throw UsageError(
            fmt::format("{} wants {} comma-separated numbers, got '{}'", option, count, text));
    }
    return v;
}

int threads_for_render(int requested) {
    if (requested > 0) return requested;
    if (const char* slurm = std::getenv("SLURM_CPUS_PER_TASK"); slurm && std::atoi(slurm) > 0)
        return std::atoi(slurm);
    return 0;
}

}  // namespace yuz::app
