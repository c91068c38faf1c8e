#include "database/database.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/data_paths.h"
#include "database/toml_reader.h"

namespace yuz {

namespace {

constexpr double kMinJaw = -5, kMaxJaw = 40;  // degrees; the rig clamps to its own limit

bool known_muscle(const std::vector<std::string>& muscles, std::string_view name) {
    return std::find(muscles.begin(), muscles.end(), name) != muscles.end();
}

std::optional<TongueShape> read_tongue(const toml::table& t, const std::string& file,
                                       const std::string& what, Diagnostics& diags) {
    TomlReader r(t, file, what + " tongue", diags);
    TongueShape shape;
    bool ok = r.require("base") && r.require("sections");
    if (auto b = r.vec3("base"))
        shape.base = *b;
    else
        ok = false;
    if (const toml::array* s = r.array("sections")) {
        if (s->size() != 4) {
            r.error("sections", "'sections' must hold 4 sections, back to tip");
            ok = false;
        } else {
            for (std::size_t k = 0; k < 4; ++k) {
                const toml::array* sec = (*s)[k].as_array();
                if (!sec || sec->size() != 5 ||
                    !std::all_of(sec->begin(), sec->end(), [](auto& e) { return e.is_number(); })) {
                    diags.error(toml_loc((*s)[k], file),
                                "a tongue section is [width, height, thickness, length, midline]");
                    ok = false;
                    continue;
                }
                auto v = [&](int i) { return *(*sec)[i].template value<double>(); };
                shape.sections[k] = {v(0), v(1), v(2), v(3), v(4)};
            }
        }
    } else {
        ok = false;
    }
    r.finish();
    if (!ok) return std::nullopt;
    return shape;
}

// A pose table: jaw_degrees, muscles = { name = contraction }, and (letters) tongue.
std::optional<Pose> read_pose(const toml::table& t, const std::string& file,
                              const std::string& what, const std::vector<std::string>& muscles,
                              bool allow_tongue, Diagnostics& diags) {
    TomlReader r(t, file, what, diags);
    Pose pose;
    const std::size_t before = diags.error_count();
    if (auto j = r.number_in("jaw_degrees", kMinJaw, kMaxJaw)) pose.jaw_degrees = *j;
    if (const toml::table* m = r.table("muscles")) {
        for (auto&& [key, value] : *m) {
            const std::string name(key.str());
            if (!known_muscle(muscles, name)) {
                diags.error(toml_loc(key.source(), file),
                            fmt::format("unknown muscle '{}' in {} (muscles.toml lists the "
                                        "head's muscles)",
                                        name, what));
                continue;
            }
            if (!value.is_number() || !std::isfinite(value.value<double>().value_or(0))) {
                diags.error(toml_loc(value, file),
                            fmt::format("muscle '{}' must be a number (its contraction), not {}",
                                        name, toml_type_name(value)));
                continue;
            }
            pose.muscles[name] = *value.value<double>();
        }
    }
    if (allow_tongue) {
        if (const toml::table* tg = r.table("tongue")) {
            pose.tongue = read_tongue(*tg, file, what, diags);
        }
    }
    r.finish();
    if (diags.error_count() != before) return std::nullopt;
    return pose;
}

std::optional<LevelDefinition> read_level_definition(TomlReader& parent, std::string_view key,
                                                     const std::vector<std::string>& muscles) {
    if (!parent.require(key)) return std::nullopt;
    const toml::table* t = parent.table(key);
    if (!t) return std::nullopt;
    Diagnostics& diags = parent.diags();
    const std::string what(key);
    TomlReader r(*t, parent.file(), what, diags);
    LevelDefinition def;
    bool ok = r.require("low") && r.require("high");
    for (const char* end : {"low", "high"}) {
        const toml::table* p = r.table(end);
        if (!p) {
            ok = false;
            continue;
        }
        auto pose = read_pose(*p, parent.file(), what + "." + end, muscles, false, diags);
        if (!pose)
            ok = false;
        else
            (std::string_view(end) == "low" ? def.low : def.high) = *pose;
    }
    r.finish();
    if (!ok) return std::nullopt;
    return def;
}

std::string display(const std::filesystem::path& p) {
    return p.lexically_normal().string();
}

}  // namespace

std::filesystem::path default_database_dir() {
    return data_dir() / "database";
}

std::optional<std::vector<std::string>> load_muscle_list(const std::filesystem::path& path,
                                                         Diagnostics& diags) {
    const std::string file = display(path);
    auto doc = parse_toml_file(path, file, diags);
    if (!doc) return std::nullopt;
    TomlReader r(*doc, file, "muscles.toml", diags);
    std::optional<std::vector<std::string>> list;
    if (r.require("muscles")) list = r.strings("muscles");
    r.finish();
    if (!list) return std::nullopt;
    bool ok = true;
    const toml::array& a = *(*doc)["muscles"].as_array();
    for (std::size_t i = 0; i < list->size(); ++i) {
        const auto& name = (*list)[i];
        if (name.empty() || name.find_first_of(" \t") != std::string::npos) {
            diags.error(toml_loc(a[i], file), fmt::format("muscle name '{}' is empty or has "
                                                          "spaces",
                                                          name));
            ok = false;
        }
        if (std::find(list->begin(), list->begin() + static_cast<long>(i), name) !=
            list->begin() + static_cast<long>(i)) {
            diags.error(toml_loc(a[i], file), fmt::format("muscle '{}' is listed twice", name));
            ok = false;
        }
    }
    if (list->empty()) {
        r.error("muscles", "the muscle list is empty");
        ok = false;
    }
    if (!ok) return std::nullopt;
    return list;
}

std::optional<Database> load_database(const std::filesystem::path& dir, Diagnostics& diags) {
    const std::size_t before = diags.error_count();
    Database db;
    auto muscles = load_muscle_list(dir / "muscles.toml", diags);
    if (!muscles) return std::nullopt;  // nothing else can be checked without the names
    db.muscles = *muscles;

    // letters.toml: one table per visual class, named by the first letter of its row.
    {
        const auto path = dir / "letters.toml";
        const std::string file = display(path);
        if (auto doc = parse_toml_file(path, file, diags)) {
            for (auto&& [key, value] : *doc) {
                const std::string k(key.str());
                const auto cls = visual_class_from_key(k);
                if (cls) continue;
                std::string msg = fmt::format("'{}' is not a visual class", k);
                auto letter = [&]() -> std::optional<Letter> {
                    for (Letter l : all_letters())
                        if (letter_utf8(l) == k) return l;
                    return std::nullopt;
                }();
                if (letter && letter == Letter::gg)
                    msg += ": ğ has no posture, it lengthens the vowel before it";
                else if (letter && visual_class(*letter))
                    msg += fmt::format(": '{}' belongs to class '{}' ({})", k,
                                       visual_class_key(*visual_class(*letter)),
                                       visual_class_letters(*visual_class(*letter)));
                else
                    msg +=
                        " (classes: a b c d e f h l o r s u, each named by the first letter of "
                        "its row of Table 6.2)";
                diags.error(toml_loc(key.source(), file), msg);
            }
            TomlReader r(*doc, file, "letters.toml", diags);
            for (int c = 0; c < kVisualClassCount; ++c) {
                const auto cls = static_cast<VisualClass>(c);
                const char* k = visual_class_key(cls);
                if (!r.has(k)) {
                    diags.error(r.table_loc(),
                                fmt::format("letters.toml has no posture for class '{}' ({})", k,
                                            visual_class_letters(cls)));
                    continue;
                }
                if (const toml::table* t = r.table(k)) {
                    if (auto pose = read_pose(*t, file, fmt::format("letter class '{}'", k),
                                              db.muscles, true, diags))
                        db.letters[c] = *pose;
                }
            }
        }
    }
    // expressions.toml and overlays.toml: low/high definitions by tag name.
    auto read_definitions = [&](const char* name, auto names, auto& slots, const char* others) {
        const auto path = dir / name;
        const std::string file = display(path);
        auto doc = parse_toml_file(path, file, diags);
        if (!doc) return;
        TomlReader r(*doc, file, name, diags);
        for (std::size_t k = 0; k < names.size(); ++k)
            if (auto def = read_level_definition(r, names[k], db.muscles)) slots[k] = *def;
        r.finish(others);
    };
    std::array<std::string_view, kExpressionCount> expr_names{};
    for (int k = 0; k < kExpressionCount; ++k)
        expr_names[k] = expression_name(static_cast<Expression>(k));
    read_definitions("expressions.toml", expr_names, db.expressions,
                     "expressions: SURPRISE DISGUST FEAR ANGER HAPPINESS SADNESS");
    std::array<std::string_view, kLevelOverlayCount> overlay_names{"SMILE", "EYEBROW"};
    read_definitions("overlays.toml", overlay_names, db.overlays,
                     "overlays with definitions: SMILE EYEBROW; EYEGAZE, PUPILSIZE, IRISSIZE "
                     "and BLINK are procedural");

    if (diags.error_count() != before) return std::nullopt;
    return db;
}

}  // namespace yuz
