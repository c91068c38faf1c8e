// Fuzzes the scene loader: any TOML (or not) must give a scene or messages with places.
#include <cstdint>
#include <string_view>

#include "fuzz_check.h"
#include "scene/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    for (bool best_effort : {false, true}) {
        yuz::Diagnostics d;
        auto scene = yuz::parse_scene(text, "fuzz/scene.toml", d, best_effort);
        yuz::fuzz::check_diagnostics(d);
        if (!best_effort && scene && d.has_errors()) std::abort();
    }
    return 0;
}
