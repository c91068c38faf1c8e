#include "scene/scene_loader.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/data_paths.h"
#include "core/ticks.h"
#include "database/database.h"
#include "database/toml_reader.h"
#include "speech/lip_sync.h"

namespace yuz {

namespace {

std::optional<std::string> read_file(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

double length(const Vec3d& v) {
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}
Vec3d cross(const Vec3d& a, const Vec3d& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3d sub(const Vec3d& a, const Vec3d& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

class SceneParser {
  public:
    SceneParser(const std::filesystem::path& file, std::string_view text, Diagnostics& diags)
        : display_(file.string()), text_(text), diags_(diags) {
        scene_.file = std::filesystem::absolute(file).lexically_normal();
        scene_.dir = scene_.file.parent_path();
        display_dir_ = file.parent_path();
    }

    std::optional<SceneDesc> run(bool best_effort) {
        const std::size_t before = diags_.error_count();
        auto doc = parse_toml(text_, display_, diags_);
        if (!doc) return std::nullopt;
        TomlReader top(*doc, display_, "the scene", diags_);
        scene_.head = default_head_dir();
        scene_.database = default_database_dir();
        if (auto h = top.string("head")) scene_.head = resolve(*h);
        if (auto d = top.string("database")) scene_.database = resolve(*d);
        if (top.require("script"))
            if (auto* t = top.table("script")) script(*t);
        if (auto* t = top.table("animation")) animation(*t);
        if (auto* t = top.table("camera")) camera(*t);
        if (auto* a = top.array("light")) each_table(*a, "light", [&](auto& t) { light(t); });
        if (auto* a = top.array("material"))
            each_table(*a, "material", [&](auto& t) { material(t); });
        if (auto* t = top.table("render")) render(*t);
        if (auto* t = top.table("color")) color(*t);
        if (auto* t = top.table("output")) output(*t);
        top.finish();
        if (diags_.error_count() != before && !best_effort) return std::nullopt;
        return scene_;
    }

  private:
    std::filesystem::path resolve(const std::string& p) const {
        return (scene_.dir / p).lexically_normal();
    }

    template <class F>
    void each_table(const toml::array& a, const char* what, F&& f) {
        for (const toml::node& n : a) {
            if (const toml::table* t = n.as_table())
                f(*t);
            else
                diags_.error(toml_loc(n, display_),
                             fmt::format("each {} must be a table ([[{}]])", what, what));
        }
    }

    // Where an inline script's first character is: after the opening quotes (and after the
    // newline TOML trims right after ''' or """).
    FileLoc text_origin(const toml::node& n, bool& basic) const {
        FileLoc loc = toml_loc(n, display_);
        std::istringstream lines{std::string(text_)};
        std::string line;
        for (int k = 0; k < loc.line && std::getline(lines, line); ++k) {
        }
        // column counts characters: find the byte offset of character loc.column
        std::size_t byte = 0;
        for (int c = 1; c < loc.column && byte < line.size(); ++c) {
            ++byte;
            while (byte < line.size() && (static_cast<unsigned char>(line[byte]) & 0xC0) == 0x80)
                ++byte;
        }
        std::string rest = line.substr(std::min(byte, line.size()));
        if (!rest.empty() && rest.back() == '\r') rest.pop_back();
        basic = !rest.empty() && rest[0] == '"';
        const bool triple = rest.rfind("'''", 0) == 0 || rest.rfind("\"\"\"", 0) == 0;
        if (triple && rest.size() == 3) return {display_, loc.line + 1, 1};
        loc.column += triple ? 3 : 1;
        return loc;
    }

    void script(const toml::table& t) {
        TomlReader r(t, display_, "[script]", diags_);
        const std::size_t script_errors_before = diags_.error_count();
        const bool has_text = r.has("text"), has_file = r.has("file");
        if (has_text == has_file)
            diags_.error(r.table_loc(), has_text ? "[script] has both 'text' and 'file': give one"
                                                 : "[script] needs 'text' (the script itself) or "
                                                   "'file' (a script file)");
        if (auto text = r.string("text")) {
            bool basic = false;
            scene_.script.text = *text;
            scene_.script.origin = text_origin(*r.node("text"), basic);
            if (basic && text->find('\b') != std::string::npos)
                diags_.error(r.loc("text"),
                             "in a \"...\" string TOML reads \\b as a backspace: write the script "
                             "in a literal string, '...' or '''...'''");
        }
        if (auto file = has_text ? std::nullopt : r.string("file")) {
            const auto path = resolve(*file);
            const auto shown = (display_dir_ / *file).lexically_normal().string();
            if (auto content = read_file(path)) {
                scene_.script.text = *content;
                scene_.script.origin = {shown, 1, 1};
            } else {
                r.error("file", fmt::format("cannot read the script file {}", shown));
            }
        }
        r.accept("file");
        if (diags_.error_count() != script_errors_before) scene_.script = ScriptDesc{};  // unread
        if (auto e = r.choice("encoding", {"utf8", "ascii"}))
            scene_.script.encoding = *e == "ascii" ? ScriptEncoding::Ascii : ScriptEncoding::Utf8;
        r.finish();
    }

    void animation(const toml::table& t) {
        TomlReader r(t, display_, "[animation]", diags_);
        AnimationDesc& a = scene_.animation;
        if (auto v = r.integer_in("fps", 1, 1000)) {
            if (kTicksPerSecond % *v != 0)
                r.error("fps", fmt::format("fps {} does not divide a second into whole ticks (use "
                                           "e.g. 24, 25, 30, 48, 50, 60 or 120)",
                                           *v));
            else
                a.fps = static_cast<int>(*v);
        }
        if (auto v = r.number_in("letter_duration", 0.01, 5)) a.letter_duration = *v;
        if (auto v = r.number_in("pause_duration", 0, 10)) a.pause_duration = *v;
        if (auto v = r.number_in("punctuation_pause_duration", 0, 10))
            a.punctuation_pause_duration = *v;
        if (auto v = r.number_in("lead_in", 0, 60)) a.lead_in = *v;
        if (auto v = r.number_in("lead_out", 0, 60)) a.lead_out = *v;
        if (auto v = r.choice("interpolation", {"cosine", "sine", "linear"}))
            a.interpolation = *v == "sine"     ? Interpolation::Sine
                              : *v == "linear" ? Interpolation::Linear
                                               : Interpolation::Cosine;
        if (auto v = r.choice("pause", {"hold", "relax"}))
            a.pause = *v == "hold" ? PauseBehaviour::Hold : PauseBehaviour::Relax;
        if (auto v = r.choice("coarticulation", {"none", "cohen-massaro"})) {
            a.coarticulation = *v;
            a.coarticulation_loc = r.loc("coarticulation");
        }
        if (auto v = r.choice("timing", {"fixed", "espeak", "file"})) {
            a.timing = *v;
            a.timing_loc = r.loc("timing");
        }
        speech_keys(r, a);
        if (auto v = r.number_in("blink_close_duration", 0.01, 2)) a.blink_close_duration = *v;
        if (auto v = r.number_in("blink_open_duration", 0.01, 2)) a.blink_open_duration = *v;
        if (auto* at = r.table("auto")) automatic(*at, a.automatic);
        r.finish();
    }

    // The keys of speech timing; each belongs to one timing source, and a key for another
    // source is a mistake worth reporting (it would be silently ignored).
    void speech_keys(TomlReader& r, AnimationDesc& a) {
        for (const char* key : {"timing_file", "audio", "voice", "picture_lead_ms"}) r.accept(key);
        auto only_for = [&](std::string_view key, std::string_view timing) {
            if (a.timing != timing)
                r.error(key, fmt::format("'{}' is for timing = \"{}\" (timing is \"{}\")", key,
                                         timing, a.timing));
        };
        auto existing_file = [&](std::string_view key) -> std::optional<std::filesystem::path> {
            auto v = r.string(key);
            if (!v) return std::nullopt;
            const auto path = resolve(*v);
            if (!std::filesystem::is_regular_file(path)) {
                r.error(key, fmt::format("cannot read '{}'", path.string()));
                return std::nullopt;
            }
            return path;
        };
        if (r.has("timing_file")) {
            only_for("timing_file", "file");
            a.timing_file_loc = r.loc("timing_file");
            if (auto p = existing_file("timing_file")) a.timing_file = *p;
        } else if (a.timing == "file") {
            r.error("timing", "timing = \"file\" needs 'timing_file' (a Praat TextGrid or an "
                              "Audacity label track)");
        }
        if (r.has("audio")) {
            only_for("audio", "file");
            a.audio_loc = r.loc("audio");
            if (auto p = existing_file("audio")) a.audio = *p;
        }
        if (r.has("voice")) {
            only_for("voice", "espeak");
            a.voice_loc = r.loc("voice");
            if (auto v = r.string("voice")) a.voice = *v;
        }
        if (r.has("picture_lead_ms")) {
            a.picture_lead_loc = r.loc("picture_lead_ms");
            if (auto v = r.number("picture_lead_ms")) {
                try {
                    check_picture_lead(*v, a.picture_lead_loc);
                    a.picture_lead_ms = *v;
                } catch (const InputError& e) {
                    diags_.error(e.loc(), e.message());
                }
            }
        }
    }

    void automatic(const toml::table& t, AutoBehaviour& b) {
        TomlReader r(t, display_, "[animation.auto]", diags_);
        if (auto v = r.boolean("blinks")) b.blinks = *v;
        if (auto v = r.boolean("gaze")) b.gaze = *v;
        if (auto v = r.boolean("eyebrows")) b.eyebrows = *v;
        if (auto v = r.integer_in("seed", 0, std::numeric_limits<std::int64_t>::max()))
            b.seed = static_cast<std::uint64_t>(*v);
        r.finish();
    }

    void camera(const toml::table& t) {
        TomlReader r(t, display_, "[camera]", diags_);
        CameraDesc& c = scene_.camera;
        if (auto v = r.choice("type", {"pinhole", "thin_lens"}))
            c.type = *v == "thin_lens" ? CameraType::ThinLens : CameraType::Pinhole;
        if (auto v = r.vec3("position")) c.position = *v;
        if (auto v = r.vec3("look_at")) c.look_at = *v;
        if (auto v = r.vec3("up")) c.up = *v;
        if (auto v = r.number_in("fov_degrees", 1, 170)) c.fov_degrees = *v;
        if (auto v = r.number_in("focal_length_mm", 1, 2000)) c.focal_length_mm = *v;
        if (auto v = r.number_in("film_back_mm", 1, 100)) c.film_back_mm = *v;
        if (auto v = r.number_in("fstop", 0, 128)) c.fstop = *v;
        if (auto v = r.number_in("focus_distance", 1e-6, 1e9)) c.focus_distance = *v;
        if (r.has("fov_degrees") && r.has("focal_length_mm"))
            r.error("fov_degrees", "give either 'fov_degrees' or 'focal_length_mm', not both");
        const Vec3d view = sub(c.look_at, c.position);
        if (length(view) == 0)
            diags_.error(r.table_loc(), "[camera] 'position' and 'look_at' are the same point");
        else if (length(cross(view, c.up)) < 1e-9 * length(view) * length(c.up))
            r.error("up", "'up' must not be parallel to the view direction (or zero)");
        r.finish();
    }

    void light(const toml::table& t) {
        LightDesc l;
        l.loc = toml_loc(t, display_);
        l.name = fmt::format("light{}", scene_.lights.size() + 1);
        TomlReader r(t, display_, "[[light]]", diags_);
        std::string type;
        if (r.require("type"))
            if (auto v = r.choice("type", {"rect", "sphere", "distant", "environment"})) type = *v;
        if (auto v = r.string("name")) l.name = *v;
        if (auto v = r.vec3("color")) {
            if ((*v)[0] < 0 || (*v)[1] < 0 || (*v)[2] < 0)
                r.error("color", "light 'color' must not be negative");
            l.color = *v;
        }
        if (auto v = r.number_in("intensity", 0, 1e9)) l.intensity = *v;
        if (type == "rect") {
            l.type = LightType::Rect;
            for (const char* k : {"position", "u", "v"}) r.require(k);
            if (auto v = r.vec3("position")) l.position = *v;
            if (auto v = r.vec3("u")) l.u = *v;
            if (auto v = r.vec3("v")) l.v = *v;
            if (length(cross(l.u, l.v)) == 0)
                r.error("u", "a rect light's edges 'u' and 'v' must span an area");
        } else if (type == "sphere") {
            l.type = LightType::Sphere;
            r.require("position");
            r.require("radius");
            if (auto v = r.vec3("position")) l.position = *v;
            if (auto v = r.number_in("radius", 1e-6, 1e9)) l.radius = *v;
        } else if (type == "distant") {
            l.type = LightType::Distant;
            r.require("direction");
            if (auto v = r.vec3("direction")) {
                if (length(*v) == 0) r.error("direction", "'direction' must not be zero");
                l.direction = *v;
            }
            if (auto v = r.number_in("angle_degrees", 0, 90)) l.angle_degrees = *v;
        } else if (type == "environment") {
            l.type = LightType::Environment;
            if (auto v = r.string("image")) {
                l.image = resolve(*v);
                if (!std::filesystem::exists(l.image))
                    r.error("image", fmt::format("environment image {} does not exist",
                                                 (display_dir_ / *v).lexically_normal().string()));
            }
            if (auto v = r.number_in("rotation_degrees", -360, 360)) l.rotation_degrees = *v;
        }
        if (!type.empty())
            r.finish(fmt::format("a {} light takes: {}", type, light_keys(type)));
        else
            for (auto&& [k, v] : t) r.accept(k.str());  // the type error says it all
        scene_.lights.push_back(l);
    }

    static const char* light_keys(const std::string& type) {
        if (type == "rect") return "type, name, color, intensity, position, u, v";
        if (type == "sphere") return "type, name, color, intensity, position, radius";
        if (type == "distant") return "type, name, color, intensity, direction, angle_degrees";
        return "type, name, color, intensity, image, rotation_degrees";
    }

    void material(const toml::table& t) {
        MaterialOverride m;
        m.loc = toml_loc(t, display_);
        TomlReader r(t, display_, "[[material]]", diags_);
        if (r.require("part"))
            if (auto v = r.string("part")) m.part = *v;
        if (auto v = r.vec3("albedo")) {
            for (double x : *v)
                if (x < 0 || x > 1) {
                    r.error("albedo", "'albedo' components must be from 0 to 1");
                    break;
                }
            m.albedo = *v;
        }
        if (auto v = r.number_in("roughness", 0, 1)) m.roughness = *v;
        if (auto v = r.number_in("specular", 0, 1)) m.specular = *v;
        r.finish();
        scene_.materials.push_back(m);
    }

    void render(const toml::table& t) {
        TomlReader r(t, display_, "[render]", diags_);
        RenderDesc& d = scene_.render;
        if (auto v = r.integer_in("width", 1, 16384)) d.width = static_cast<int>(*v);
        if (auto v = r.integer_in("height", 1, 16384)) d.height = static_cast<int>(*v);
        if (auto v = r.integer_in("spp", 1, 1 << 20)) d.spp = static_cast<int>(*v);
        if (auto v = r.integer_in("max_depth", 1, 64)) d.max_depth = static_cast<int>(*v);
        if (auto v = r.choice("filter", {"box", "gaussian", "blackman_harris"}))
            d.filter = *v == "box"        ? PixelFilter::Box
                       : *v == "gaussian" ? PixelFilter::Gaussian
                                          : PixelFilter::BlackmanHarris;
        if (auto v = r.number_in("filter_radius", 0.5, 8)) d.filter_radius = *v;
        if (auto v = r.number_in("shutter_degrees", 0, 360)) d.shutter_degrees = *v;
        if (auto v = r.integer_in("motion_steps", 1, 64)) d.motion_steps = static_cast<int>(*v);
        if (auto v = r.integer_in("refine", 0, 4)) d.refine = static_cast<int>(*v);
        if (auto v = r.integer_in("seed", 0, std::numeric_limits<std::int64_t>::max()))
            d.seed = static_cast<std::uint64_t>(*v);
        r.finish();
    }

    void color(const toml::table& t) {
        TomlReader r(t, display_, "[color]", diags_);
        ColorDesc& c = scene_.color;
        if (auto v = r.string("config")) c.config = resolve(*v);
        if (auto v = r.string("working_space")) c.working_space = *v;
        if (auto v = r.string("display")) c.display = *v;
        if (auto v = r.string("view")) c.view = *v;
        if (auto v = r.string("look")) c.look = *v;
        if (auto v = r.boolean("graded_exr")) c.graded_exr = *v;
        if (auto* cdl = r.table("cdl")) {
            TomlReader k(*cdl, display_, "[color.cdl]", diags_);
            CdlDesc d;
            if (auto v = k.vec3("slope")) d.slope = *v;
            if (auto v = k.vec3("offset")) d.offset = *v;
            if (auto v = k.vec3("power")) d.power = *v;
            if (auto v = k.number_in("saturation", 0, 10)) d.saturation = *v;
            if (auto v = k.string("file")) {
                d.file = resolve(*v);
                if (k.has("slope") || k.has("offset") || k.has("power") || k.has("saturation"))
                    k.error("file", "[color.cdl] takes a 'file' or the numbers, not both");
            }
            for (double p : d.power)
                if (p <= 0) k.error("power", "CDL 'power' must be positive");
            k.finish();
            c.cdl = d;
        }
        r.finish();
    }

    void output(const toml::table& t) {
        TomlReader r(t, display_, "[output]", diags_);
        OutputDesc& o = scene_.output;
        o.directory = resolve(o.directory.string());
        if (auto v = r.string("directory")) o.directory = resolve(*v);
        if (auto v = r.string("pattern")) {
            if (v->find('#') == std::string::npos)
                r.error("pattern", "'pattern' needs #### where the frame number goes");
            o.pattern = *v;
        }
        if (auto v = r.choice("pixel_type", {"half", "float"}))
            o.pixel_type = *v == "float" ? ExrPixelType::Float : ExrPixelType::Half;
        if (auto v = r.choice("compression", {"zip", "piz", "dwaa", "dwab", "none"}))
            o.compression = *v;
        if (auto v = r.strings("aovs")) {
            for (const auto& name : *v)
                if (std::find(kAovNames.begin(), kAovNames.end(), name) == kAovNames.end())
                    r.error("aovs", fmt::format("unknown AOV '{}': expected albedo, N, P, Z, "
                                                "diffuse or specular", name));
            o.aovs = *v;
        }
        if (auto v = r.boolean("cryptomatte")) o.cryptomatte = *v;
        if (auto v = r.boolean("multipart")) o.multipart = *v;
        if (auto v = r.boolean("png_previews")) o.png_previews = *v;
        if (auto v = r.boolean("movie")) o.movie = *v;
        r.finish();
    }

    std::string display_;
    std::filesystem::path display_dir_;
    std::string_view text_;
    Diagnostics& diags_;
    SceneDesc scene_;
};

}  // namespace

std::filesystem::path default_head_dir() {
    return data_dir() / "heads" / "default";
}

std::optional<SceneDesc> parse_scene(std::string_view text, const std::filesystem::path& file,
                                     Diagnostics& diags, bool best_effort) {
    SceneParser p(file, text, diags);
    auto scene = p.run(best_effort);
    if (scene && scene->output.directory == "renders")
        scene->output.directory = (scene->dir / "renders").lexically_normal();
    return scene;
}

std::optional<SceneDesc> load_scene_or_script(const std::filesystem::path& path,
                                              std::optional<ScriptEncoding> encoding,
                                              Diagnostics& diags, bool best_effort) {
    const auto ext = path.extension().string();
    if (ext != ".toml" && ext != ".txt")
        throw UsageError(
            fmt::format("{}: expected a scene (.toml) or a script (.txt)", path.string()));
    auto text = read_file(path);
    if (!text) {
        diags.error(FileLoc{path.string(), 0, 0}, "cannot read the file");
        return std::nullopt;
    }
    std::optional<SceneDesc> scene;
    if (ext == ".toml") {
        scene = parse_scene(*text, path, diags, best_effort);
    } else {
        SceneDesc s;
        s.dir = std::filesystem::absolute(path).parent_path().lexically_normal();
        s.head = default_head_dir();
        s.database = default_database_dir();
        s.output.directory = (s.dir / "renders").lexically_normal();
        s.script.text = *text;
        s.script.origin = {path.string(), 1, 1};
        scene = s;
    }
    if (scene && encoding) scene->script.encoding = *encoding;
    return scene;
}

SceneDesc load_scene(const std::filesystem::path& path, std::optional<ScriptEncoding> encoding) {
    Diagnostics diags;
    auto scene = load_scene_or_script(path, encoding, diags);
    diags.throw_if_errors();
    if (!scene) throw InputError(FileLoc{path.string(), 0, 0}, "cannot read the scene");
    return *scene;
}

}  // namespace yuz
