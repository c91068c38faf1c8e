#include "timeline/coarticulation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <vector>

#include "core/data_paths.h"
#include "database/toml_reader.h"

namespace yuz {

namespace {

constexpr double kTicksPerMs = kTicksPerSecond / 1000.0;

// Each target's dominance for one articulator at t, scaled so the largest is 1 (computed from
// logarithms: far from every peak the raw values underflow, their ratios do not).
std::vector<double> relative_dominance(const CoarticulationModel& model,
                                       std::span<const ArticulationTarget> targets, Articulator a,
                                       Ticks t) {
    std::vector<double> log_d(targets.size());
    double top = -INFINITY;
    for (std::size_t i = 0; i < targets.size(); ++i) {
        const DominanceRates& r = model.of(targets[i].visual_class).rates[static_cast<int>(a)];
        const double tau = static_cast<double>(t - targets[i].peak) / kTicksPerMs;
        const double theta = tau < 0 ? r.anticipation : r.carryover;
        log_d[i] = std::log(r.dominance) - theta * std::pow(std::abs(tau), r.exponent);
        top = std::max(top, log_d[i]);
    }
    for (double& d : log_d) d = std::exp(d - top);
    return log_d;
}

// How strongly an exact target holds its articulator at t: 1 at its peak, falling as cos^2 to
// 0 at the edge of its window (never past halfway to a neighbour, so windows never overlap).
double exact_weight(const CoarticulationModel& model, std::span<const ArticulationTarget> targets,
                    std::size_t i, Ticks t) {
    const Ticks peak = targets[i].peak;
    if (t == peak) return 1;
    double half = model.exact_window_ms * kTicksPerMs;
    if (i > 0) half = std::min(half, (peak - targets[i - 1].peak) / 2.0);
    if (i + 1 < targets.size()) half = std::min(half, (targets[i + 1].peak - peak) / 2.0);
    const double d = std::abs(static_cast<double>(t - peak));
    if (d >= half) return 0;
    const double c = std::cos(std::numbers::pi / 2 * d / half);
    return c * c;
}

void blend_tongue(TongueShape& into, const TongueShape& from, double w) {
    for (int k = 0; k < 3; ++k) into.base[k] += w * from.base[k];
    for (int s = 0; s < 4; ++s) {
        auto& a = into.sections[s];
        const auto& b = from.sections[s];
        a.width += w * b.width;
        a.height += w * b.height;
        a.thickness += w * b.thickness;
        a.length += w * b.length;
        a.midline += w * b.midline;
    }
}

TongueShape mix_tongue(const TongueShape& a, const TongueShape& b, double wb) {
    TongueShape out{};
    blend_tongue(out, a, 1 - wb);
    blend_tongue(out, b, wb);
    return out;
}

}  // namespace

const char* articulator_key(Articulator a) {
    switch (a) {
        case Articulator::Lips:
            return "lips";
        case Articulator::Jaw:
            return "jaw";
        case Articulator::Tongue:
            return "tongue";
    }
    return "";
}

Pose coarticulated_pose(const CoarticulationModel& model,
                        std::span<const ArticulationTarget> targets, Ticks t) {
    Pose out;
    if (targets.empty()) return out;

    // Lips: every muscle any target names (a muscle a target does not name is 0 in it).
    std::set<std::string> muscles;
    for (const auto& target : targets) {
        for (const auto& [name, value] : target.posture.muscles) muscles.insert(name);
    }
    {
        const auto w = relative_dominance(model, targets, Articulator::Lips, t);
        double total = 0;
        for (double x : w) total += x;
        for (const auto& name : muscles) {
            double sum = 0;
            for (std::size_t i = 0; i < targets.size(); ++i) {
                const auto it = targets[i].posture.muscles.find(name);
                if (it != targets[i].posture.muscles.end()) sum += w[i] * it->second;
            }
            out.muscles[name] = sum / total;
        }
    }
    {
        const auto w = relative_dominance(model, targets, Articulator::Jaw, t);
        double total = 0, sum = 0;
        for (std::size_t i = 0; i < targets.size(); ++i) {
            total += w[i];
            sum += w[i] * targets[i].posture.jaw_degrees;
        }
        out.jaw_degrees = sum / total;
    }
    {
        // A target without a tongue means the head's rest tongue, whose shape only the head
        // knows: the tongue is the mean of the targets that give one.
        const auto w = relative_dominance(model, targets, Articulator::Tongue, t);
        double total = 0;
        TongueShape sum{};
        for (std::size_t i = 0; i < targets.size(); ++i) {
            if (!targets[i].posture.tongue) continue;
            total += w[i];
            blend_tongue(sum, *targets[i].posture.tongue, w[i]);
        }
        if (total > 0) {
            TongueShape mean{};
            blend_tongue(mean, sum, 1 / total);
            out.tongue = mean;
        }
    }

    // Exact articulators: pulled to the letter's own target around its time.
    for (std::size_t i = 0; i < targets.size(); ++i) {
        const CoarticulationClass& cls = model.of(targets[i].visual_class);
        const Pose& own = targets[i].posture;
        const double s = exact_weight(model, targets, i, t);
        if (s <= 0) continue;
        if (cls.exact[static_cast<int>(Articulator::Lips)]) {
            for (auto& [name, value] : out.muscles) {
                const auto it = own.muscles.find(name);
                const double target = it == own.muscles.end() ? 0.0 : it->second;
                value = s == 1 ? target : s * target + (1 - s) * value;
            }
        }
        if (cls.exact[static_cast<int>(Articulator::Jaw)]) {
            out.jaw_degrees =
                s == 1 ? own.jaw_degrees : s * own.jaw_degrees + (1 - s) * out.jaw_degrees;
        }
        if (cls.exact[static_cast<int>(Articulator::Tongue)] && own.tongue) {
            out.tongue =
                s == 1 || !out.tongue ? *own.tongue : mix_tongue(*out.tongue, *own.tongue, s);
        }
    }
    return out;
}

std::vector<ArticulationTarget> articulation_targets(const CoarticulationModel& model,
                                                     const Utterance& utterance,
                                                     const LetterTimes& times, const Database& db) {
    std::vector<ArticulationTarget> out;
    const Ticks min_rest = static_cast<Ticks>(model.rest_pause_ms * kTicksPerMs);
    auto rest_between = [&](Ticks from, Ticks to) {
        if (to - from >= min_rest) out.push_back({Pose{}, std::nullopt, from + (to - from) / 2});
    };
    std::size_t k = 0;
    Ticks previous_end = 0;
    for (const Segment& s : utterance.segments) {
        if (s.kind != SegmentKind::Letter) continue;
        const LetterSpan& span = times.letters.at(k);
        rest_between(previous_end, span.start);
        if (const auto cls = visual_class(s.letter)) {
            out.push_back({db.posture(*cls), cls, span.start});
        } else if (!out.empty()) {  // ğ: the posture before it, held
            out.push_back({out.back().posture, out.back().visual_class, span.start});
        } else {
            out.push_back({Pose{}, std::nullopt, span.start});
        }
        previous_end = span.end();
        ++k;
    }
    rest_between(previous_end, std::max(times.end, previous_end));
    return out;
}

std::filesystem::path default_coarticulation_file() {
    return data_dir() / "database" / "coarticulation.toml";
}

namespace {

std::optional<CoarticulationClass> read_class(const toml::table& table, const std::string& file,
                                              const std::string& what, Diagnostics& diags) {
    TomlReader r(table, file, what, diags);
    CoarticulationClass c;
    bool ok = true;
    for (int a = 0; a < kArticulatorCount; ++a) {
        const char* key = articulator_key(static_cast<Articulator>(a));
        const toml::table* t = r.required_table(key);
        if (!t) {
            ok = false;
            continue;
        }
        TomlReader rates(*t, file, fmt::format("{} {}", what, key), diags);
        const auto alpha = rates.number_in("dominance", 1e-6, 1e6);
        const auto before = rates.number_in("anticipation", 0, 10);
        const auto after = rates.number_in("carryover", 0, 10);
        const auto exponent = rates.number_in("exponent", 0.1, 4);
        for (const char* k : {"dominance", "anticipation", "carryover", "exponent"})
            ok = rates.require(k) && ok;
        rates.finish();
        if (!alpha || !before || !after || !exponent) {
            ok = false;
            continue;
        }
        c.rates[a] = DominanceRates{*alpha, *before, *after, *exponent};
    }
    if (const auto exact = r.strings("exact")) {
        for (const auto& name : *exact) {
            bool found = false;
            for (int a = 0; a < kArticulatorCount; ++a) {
                if (name == articulator_key(static_cast<Articulator>(a))) c.exact[a] = found = true;
            }
            if (!found) {
                r.error("exact",
                        fmt::format("'{}' is not an articulator (lips, jaw, tongue)", name));
                ok = false;
            }
        }
    }
    r.finish();
    if (!ok) return std::nullopt;
    return c;
}

}  // namespace

std::optional<CoarticulationModel> load_coarticulation_model(const std::filesystem::path& path,
                                                             Diagnostics& diags) {
    const std::string file = path.string();
    const auto doc = parse_toml_file(path, file, diags);
    if (!doc) return std::nullopt;
    TomlReader r(*doc, file, "the coarticulation model", diags);
    CoarticulationModel model;
    const std::size_t errors_before = diags.error_count();
    bool ok = true;
    const auto window = r.number_in("exact_window_ms", 1, 500);
    const auto rest = r.number_in("rest_pause_ms", 0, 10000);
    if (r.require("exact_window_ms") && window) {
        model.exact_window_ms = *window;
    } else {
        ok = false;
    }
    if (r.require("rest_pause_ms") && rest) {
        model.rest_pause_ms = *rest;
    } else {
        ok = false;
    }

    std::vector<std::pair<std::string, CoarticulationClass*>> wanted;
    for (int c = 0; c < kVisualClassCount; ++c) {
        wanted.emplace_back(visual_class_key(static_cast<VisualClass>(c)), &model.classes[c]);
    }
    wanted.emplace_back("rest", &model.rest);
    for (const auto& [key, into] : wanted) {
        const toml::table* t = r.required_table(key);
        if (!t) {
            ok = false;
            continue;
        }
        const std::string what =
            key == "rest" ? std::string("[rest]")
                          : fmt::format("class [{}] ({})", key,
                                        visual_class_letters(*visual_class_from_key(key)));
        if (auto c = read_class(*t, file, what, diags))
            *into = *c;
        else
            ok = false;
    }
    r.finish();
    if (!ok || diags.error_count() > errors_before) return std::nullopt;
    return model;
}

}  // namespace yuz
