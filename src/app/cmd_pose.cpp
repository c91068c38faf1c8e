// `yuz pose`: poses a head from controls given on the command line (or a letter and
// expressions from the database) and writes the posed geometry as OBJ.

#include <charconv>
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "app/command.h"
#include "core/error.h"
#include "database/database.h"
#include "face/head_loader.h"
#include "face/pose.h"
#include "face/posed_obj.h"
#include "script/letters.h"
#include "script/tags.h"
#include "script/utf8.h"

namespace yuz::app {

namespace {

struct PoseArgs {
    std::string head;
    std::string classic;
    std::string formula = "parke-waters-1996";
    bool formula_given = false;
    std::vector<std::string> muscles;
    double jaw = 0;
    std::string letter;
    std::vector<std::string> expressions;
    std::string gaze;
    std::string blink;
    int refine = 0;
    std::string tongue_base;
    std::vector<std::string> tongue_sections;
    std::string database;
    bool lenient = false;
    std::string output;
};

double parse_double(std::string_view text, std::string_view what) {
    double v = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || ptr != text.data() + text.size())
        throw UsageError(fmt::format("{}: `{}` is not a number", what, text));
    return v;
}

std::vector<double> parse_list(std::string_view text, std::size_t count, std::string_view what) {
    std::vector<double> values;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        values.push_back(parse_double(text.substr(start, comma - start), what));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    if (values.size() != count)
        throw UsageError(
            fmt::format("{}: expected {} comma-separated numbers, got `{}`", what, count, text));
    return values;
}

std::pair<std::string, std::string> split_assignment(const std::string& text,
                                                     std::string_view what) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
        throw UsageError(fmt::format("{}: expected NAME=VALUE, got `{}`", what, text));
    return {text.substr(0, eq), text.substr(eq + 1)};
}

Database load_db(const PoseArgs& args) {
    Diagnostics diags;
    const auto dir =
        args.database.empty() ? default_database_dir() : std::filesystem::path(args.database);
    auto db = load_database(dir, diags);
    for (const auto& d : diags.items())
        if (d.severity == Severity::Warning) fmt::print(stderr, "{}\n", d.str());
    diags.throw_if_errors();
    if (!db) throw InputError(fmt::format("{}: cannot load the database", dir.string()));
    return std::move(*db);
}

// The letter a command-line argument names: one character, in the thesis's ASCII if it is
// ASCII (so `S` is ş), else UTF-8 Turkish.
Letter parse_letter(const std::string& text) {
    const auto chars = decode_utf8(text, FileLoc{"--letter", 1, 1});
    if (chars.size() != 1)
        throw UsageError(fmt::format("--letter: expected one letter, got `{}`", text));
    const char32_t c = chars[0].code;
    const auto letter =
        letter_from_char(c, c < 0x80 ? ScriptEncoding::Ascii : ScriptEncoding::Utf8);
    if (!letter) throw UsageError(fmt::format("--letter: `{}` is not a Turkish letter", text));
    return *letter;
}

FaceState build_state(const Head& head, const PoseArgs& args) {
    FaceState state;
    if (!args.letter.empty() || !args.expressions.empty()) {
        const Database db = load_db(args);
        if (!args.letter.empty()) {
            const Letter letter = parse_letter(args.letter);
            const auto cls = visual_class(letter);
            if (!cls)
                throw UsageError(
                    fmt::format("--letter: `{}` has no posture of its own (it holds "
                                "the one before it)",
                                args.letter));
            const Pose& posture = db.posture(*cls);
            add_pose(state, posture);
            state.tongue = posture.tongue;
        }
        for (const std::string& e : args.expressions) {
            const auto [name, level_text] = split_assignment(e, "--expression");
            const auto tag = tag_name_from(name);
            if (!tag || !(is_expression(*tag) || is_level_overlay(*tag)))
                throw UsageError(
                    fmt::format("--expression: unknown expression `{}` (SURPRISE "
                                "DISGUST FEAR ANGER HAPPINESS SADNESS SMILE "
                                "EYEBROW)",
                                name));
            const double level = parse_double(level_text, "--expression");
            if (level != static_cast<int>(level) || level < kMinLevel || level > kMaxLevel)
                throw UsageError(
                    fmt::format("--expression: the level must be a whole number "
                                "from {} to {}",
                                kMinLevel, kMaxLevel));
            const LevelDefinition& def =
                is_expression(*tag) ? db.expression(static_cast<Expression>(static_cast<int>(*tag)))
                                    : db.overlay(*tag == TagName::Smile ? LevelOverlay::Smile
                                                                        : LevelOverlay::Eyebrow);
            add_pose(state, pose_at_level(def, static_cast<int>(level)));
        }
    }
    for (const std::string& m : args.muscles) {
        const auto [name, value] = split_assignment(m, "--muscle");
        state.muscles[name] += parse_double(value, "--muscle");
    }
    state.jaw_degrees += args.jaw;
    if (args.jaw != 0 && !head.jaw)
        fmt::print(stderr, "yuz: warning: head `{}` has no jaw; --jaw has no effect\n", head.name);
    if (!args.gaze.empty()) {
        const auto g = parse_list(args.gaze, 2, "--gaze");
        state.gaze_yaw_degrees = g[0];
        state.gaze_pitch_degrees = g[1];
    }
    if (!args.blink.empty()) {
        if (args.blink != "left" && args.blink != "right" && args.blink != "both")
            throw UsageError("--blink: expected left, right or both");
        if (args.blink != "right") state.blink_left = 1;
        if (args.blink != "left") state.blink_right = 1;
    }
    if (!args.tongue_base.empty() || !args.tongue_sections.empty()) {
        if (!head.tongue) throw UsageError(fmt::format("head `{}` has no tongue", head.name));
        TongueShape shape = state.tongue.value_or(head.tongue->rest);
        if (!args.tongue_base.empty()) {
            const auto b = parse_list(args.tongue_base, 3, "--tongue-base");
            shape.base = {b[0], b[1], b[2]};
        }
        for (const std::string& s : args.tongue_sections) {
            const auto [index, values] = split_assignment(s, "--tongue-section");
            const double n = parse_double(index, "--tongue-section");
            if (n != static_cast<int>(n) || n < 1 || n > 4)
                throw UsageError("--tongue-section: N is 1 to 4, from the back");
            const auto v = parse_list(values, 5, "--tongue-section");
            shape.sections[static_cast<int>(n) - 1] = {v[0], v[1], v[2], v[3], v[4]};
        }
        state.tongue = shape;
    }
    return state;
}

int run_pose(const PoseArgs& args) {
    if (args.head.empty() == args.classic.empty())
        throw UsageError("pose: give a HEAD folder or --classic DIR (one of them)");
    if (args.refine < 0 || args.refine > 4) throw UsageError("--refine: N is 0 to 4");
    if (args.formula_given && args.classic.empty())
        throw UsageError("--formula applies to --classic only (a head.toml names its formulas)");
    const auto formula = parse_muscle_formula(args.formula);
    if (!formula) throw UsageError("--formula: expected waters1987, parke-waters-1996 or smooth");
    const Head head =
        args.classic.empty() ? load_head(args.head) : load_classic_head(args.classic, *formula);
    const FaceState state = build_state(head, args);

    // The classic face's muscle names differ from the database's, so a classic head warns about
    // the muscles it lacks instead of refusing them.
    PoseOptions options;
    options.refine = args.refine;
    options.lenient_muscles = args.lenient || !args.classic.empty();
    if (options.lenient_muscles)
        for (const std::string& name : unknown_muscles(head, state))
            fmt::print(stderr, "yuz: warning: head `{}` has no muscle `{}`; ignored\n", head.name,
                       name);
    const PosedHead posed = pose(head, state, options);
    write_posed_obj(posed, args.output);
    return 0;
}

}  // namespace

void add_pose_command(CLI::App& app, CommandSlot& slot) {
    auto args = std::make_shared<PoseArgs>();
    CLI::App* cmd = app.add_subcommand("pose", "pose a head and write it as OBJ");
    cmd->add_option("head", args->head, "head folder (with head.toml)");
    cmd->add_option("--classic", args->classic,
                    "pose a folder of classic Parke-Waters files (faceline.dat, index.dat, "
                    "muscle.dat) instead");
    cmd->add_option("--formula", args->formula,
                    "muscle formula for --classic: waters1987, parke-waters-1996 (default) or "
                    "smooth");
    cmd->add_option("--muscle", args->muscles, "NAME=VALUE: contract a muscle (repeatable)")
        ->allow_extra_args(false);
    cmd->add_option("--jaw", args->jaw, "jaw opening in degrees");
    cmd->add_option("--letter", args->letter, "a letter's mouth posture from the database");
    cmd->add_option("--expression", args->expressions,
                    "NAME=LEVEL: an expression or SMILE/EYEBROW overlay at level 1-10 "
                    "(repeatable)")
        ->allow_extra_args(false);
    cmd->add_option("--gaze", args->gaze, "X,Y: gaze in degrees (+X the face's left, +Y up)");
    cmd->add_option("--blink", args->blink, "close an eye: left, right or both");
    cmd->add_option("--refine", args->refine, "Loop subdivision levels of face and tongue");
    cmd->add_option("--tongue-base", args->tongue_base, "X,Y,Z: the tongue's base point");
    cmd->add_option("--tongue-section", args->tongue_sections,
                    "N=WIDTH,HEIGHT,THICKNESS,LENGTH,MIDLINE: tongue section N (1-4 from the "
                    "back; repeatable)")
        ->allow_extra_args(false);
    cmd->add_option("--database", args->database, "database folder (default: data/database)");
    cmd->add_flag("--lenient-muscles", args->lenient,
                  "warn about, rather than refuse, muscles the head lacks");
    cmd->add_option("-o,--output", args->output, "output OBJ file")->required();
    cmd->callback([&slot, args, cmd] {
        args->formula_given = cmd->count("--formula") > 0;
        slot.run = [args] { return run_pose(*args); };
    });
}

}  // namespace yuz::app
