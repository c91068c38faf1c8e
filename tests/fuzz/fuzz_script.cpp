// Fuzzes the script language: tokenizer, parser, level arithmetic and the timeline, in both
// encodings. Any input must give messages with places, and a timeline whose times never run
// backwards, and never crash.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "database/database.h"
#include "fuzz_check.h"
#include "script/parser.h"
#include "script/utterance.h"
#include "timeline/timeline.h"

namespace {
const yuz::Database& database() {
    static const yuz::Database db = [] {
        yuz::Diagnostics d;
        auto loaded =
            yuz::load_database(std::filesystem::path(YUZ_SOURCE_DIR) / "data/database", d);
        if (!loaded) std::abort();
        return *loaded;
    }();
    return db;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    for (auto enc : {yuz::ScriptEncoding::Utf8, yuz::ScriptEncoding::Ascii}) {
        yuz::Diagnostics d;
        const auto parsed = yuz::parse_script(text, {"fuzz.txt", 1, 1}, enc, d);
        const auto u = yuz::make_utterance(parsed, d);
        yuz::fuzz::check_diagnostics(d);
        if (u.segments.size() > 4000) continue;  // keep each run fast
        yuz::AnimationDesc a;
        const auto times = yuz::fixed_rate_letter_times(u, a);
        const auto t = yuz::build_timeline(u, database(), a, times);
        for (std::size_t k = 1; k < t.keys().size(); ++k)
            if (t.keys()[k].time < t.keys()[k - 1].time) std::abort();
        for (yuz::Ticks x = 0; x <= t.duration(); x += t.duration() / 7 + 1) {
            const auto s = t.state_at(x);
            if (s.blink_left < 0 || s.blink_left > 1 || s.blink_right < 0 || s.blink_right > 1)
                std::abort();
        }
    }
    return 0;
}
