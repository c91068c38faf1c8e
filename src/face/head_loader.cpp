#include "face/head_loader.h"

#include <cmath>

#include <fmt/core.h>

#include "core/error.h"
#include "face/classic_files.h"
#include "face/default_materials.h"
#include "face/obj_skin.h"
#include "face/skin_attributes.h"
#include "face/toml_reader.h"

namespace yuz {

namespace {

MuscleFormula read_formula(TomlTable& t, std::string_view key, MuscleFormula fallback) {
    const auto text = t.optional_string(key);
    if (!text) return fallback;
    const auto formula = parse_muscle_formula(*text);
    if (!formula)
        t.fail(key,
               fmt::format("unknown formula `{}` (waters1987, parke-waters-1996 or smooth)", *text));
    return *formula;
}

ActionTag read_action_tag(TomlTable& t, std::string_view key) {
    const std::string text = t.string(key);
    if (text == "UPPER") return ActionTag::Upper;
    if (text == "LOWER") return ActionTag::Lower;
    if (text == "BOTH") return ActionTag::Both;
    t.fail(key, fmt::format("a muscle's tag is UPPER, LOWER or BOTH, not `{}`", text));
}

Side read_side(TomlTable& t, std::string_view key = "side") {
    const std::string text = t.string(key);
    if (text == "left") return Side::Left;
    if (text == "right") return Side::Right;
    t.fail(key, fmt::format("expected \"left\" or \"right\", not `{}`", text));
}

double positive(TomlTable& t, std::string_view key, double fallback = -1) {
    const double v = fallback < 0 ? t.number(key) : t.number_or(key, fallback);
    if (!(v > 0)) t.fail(key, "must be positive");
    return v;
}

glm::vec3 unit_axis(TomlTable& t, std::string_view key, glm::vec3 fallback) {
    const glm::vec3 v = t.vec3_or(key, fallback);
    const float len = glm::length(v);
    if (!(len > 0)) t.fail(key, "must not be the zero vector");
    return v / len;
}

std::filesystem::path file_in(const std::filesystem::path& folder, TomlTable& t,
                              std::string_view key) {
    const std::filesystem::path p = folder / t.string(key);
    if (!std::filesystem::is_regular_file(p))
        t.fail(key, fmt::format("no such file: {}", p.string()));
    return p;
}

// An optional number from 0 to 1.
float unit_fraction(TomlTable& t, std::string_view key, float fallback) {
    const double v = t.number_or(key, fallback);
    if (!(v >= 0 && v <= 1)) t.fail(key, "must be from 0 to 1");
    return static_cast<float>(v);
}

// `stomion`: the head's [mouth] stomion, where the lips' detail is centred unless the material
// gives its own mouth_centre.
MaterialParams read_material(TomlTable t, const std::string& name,
                             const std::optional<glm::vec3>& stomion) {
    MaterialParams m = default_material(name).value_or(MaterialParams{});
    m.name = name;
    m.albedo = t.vec3_or("albedo", m.albedo);
    const auto unit = [&](std::string_view key, float fallback) {
        return unit_fraction(t, key, fallback);
    };
    m.specular = unit("specular", m.specular);
    m.roughness = unit("roughness", m.roughness);
    m.clearcoat = unit("clearcoat", m.clearcoat);
    m.clearcoat_roughness = unit("clearcoat_roughness", m.clearcoat_roughness);
    m.wrap = unit("wrap", m.wrap);
    m.pores = unit("pores", m.pores);
    m.mottle = unit("mottle", m.mottle);
    m.iris_pattern = unit("iris_pattern", m.iris_pattern);
    m.sclera_veins = unit("sclera_veins", m.sclera_veins);
    m.pore_size = static_cast<float>(t.number_or("pore_size", m.pore_size));
    if (!(m.pore_size > 0)) t.fail("pore_size", "must be positive");
    m.wrinkles = unit("wrinkles", m.wrinkles);
    m.wrinkle_spacing = static_cast<float>(t.number_or("wrinkle_spacing", m.wrinkle_spacing));
    if (!(m.wrinkle_spacing > 0)) t.fail("wrinkle_spacing", "must be positive");
    m.lip_lines = unit("lip_lines", m.lip_lines);
    m.lip_shade = unit("lip_shade", m.lip_shade);
    m.lip_line_spacing = static_cast<float>(t.number_or("lip_line_spacing", m.lip_line_spacing));
    if (!(m.lip_line_spacing > 0)) t.fail("lip_line_spacing", "must be positive");
    m.mouth_half_width = static_cast<float>(t.number_or("mouth_half_width", m.mouth_half_width));
    if (!(m.mouth_half_width > 0)) t.fail("mouth_half_width", "must be positive");
    // The lips' detail is drawn about the mouth: without its place it would land anywhere.
    if ((m.lip_lines > 0 || m.lip_shade > 0) && !t.has("mouth_centre") && !stomion) {
        t.fail(m.lip_lines > 0 ? "lip_lines" : "lip_shade",
               "needs the lips' mouth_centre or the head's [mouth] stomion");
    }
    m.mouth_centre = t.vec3_or("mouth_centre", stomion.value_or(m.mouth_centre));
    m.subsurface_radius = t.vec3_or("subsurface_radius", m.subsurface_radius);
    for (int k = 0; k < 3; ++k) {
        if (!(m.albedo[k] >= 0 && m.albedo[k] <= 1)) t.fail("albedo", "components must be 0 to 1");
        if (!(m.subsurface_radius[k] >= 0 && m.subsurface_radius[k] <= 100))
            t.fail("subsurface_radius", "components must be from 0 to 100 (head units)");
    }
    t.finish();
    return m;
}

// The index of material `name`, adding the part's default material if head.toml has none.
std::optional<std::uint32_t> material_for(Head& head, const std::string& name) {
    if (auto i = head.material_index(name)) return i;
    auto m = default_material(name);
    if (!m) return std::nullopt;
    head.materials.push_back(*m);
    return static_cast<std::uint32_t>(head.materials.size() - 1);
}

TongueShape read_tongue_shape(TomlTable& t, TongueShape shape) {
    if (t.has("base")) {
        const glm::vec3 b = t.vec3("base");
        shape.base = {b.x, b.y, b.z};
    }
    if (const toml::node* n = t.node("sections")) {
        const toml::array* a = n->as_array();
        if (!a || a->size() != 4)
            t.fail("sections",
                   "expected four sections [width, height, thickness, length, "
                   "midline], from the back");
        for (std::size_t i = 0; i < 4; ++i) {
            const toml::array* s = (*a)[i].as_array();
            if (!s || s->size() != 5)
                throw InputError(toml_loc((*a)[i].source(), t.file()),
                                 "[tongue] sections: a section is [width, height, thickness, "
                                 "length, midline]");
            double v[5];
            for (std::size_t k = 0; k < 5; ++k)
                v[k] = toml_number((*s)[k], t.file(), "[tongue] sections");
            if (v[0] < 0 || v[2] < 0 || v[3] < 0)
                throw InputError(toml_loc((*a)[i].source(), t.file()),
                                 "[tongue] sections: width, thickness and length must not be "
                                 "negative");
            shape.sections[i] = {v[0], v[1], v[2], v[3], v[4]};
        }
    }
    return shape;
}

void set_uniform_skin_attributes(SkinMesh& skin) {
    const std::size_t n = skin.positions.size();
    skin.tags.assign(n, RegionTag::Both);
    skin.jaw_weights.assign(n, 0.0f);
    skin.lid.assign(n, -1);
    skin.lid_weights.assign(n, 0.0f);
}

// A material the groom names: head.toml's, else a default, else an error at `key`.
void need_material(Head& head, TomlTable& t, std::string_view key, const std::string& name) {
    if (!material_for(head, name))
        t.fail(key, fmt::format("no [materials.{}] and no default material of that name", name));
}

int count_in(TomlTable& t, std::string_view key, int fallback, int most) {
    const int n = t.integer_or(key, fallback);
    if (n < 0 || n > most) t.fail(key, fmt::format("must be from 0 to {}", most));
    return n;
}

// A groom's `region` (a skin material it grows on) and `material` (its own), each checked.
void read_hair_materials(Head& head, TomlTable& t, std::string* region, std::string* material) {
    if (region) {
        *region = t.optional_string("region").value_or(*region);
        if (!head.material_index(*region))
            t.fail("region", fmt::format("the skin has no material `{}` to grow hair on", *region));
    }
    *material = t.optional_string("material").value_or(*material);
    need_material(head, t, "material", *material);
}

// [hair]: the groom (face/hair.h). Lengths in head units; defaults are millimetre figures.
void read_groom(Head& head, TomlTable& hair) {
    const float mm = head.units_per_mm;
    if (auto t = hair.optional_table("eyebrows")) {
        EyebrowGroom g;
        read_hair_materials(head, *t, &g.region, &g.material);
        g.count = count_in(*t, "count", g.count, 100000);
        g.length = static_cast<float>(positive(*t, "length", g.length * mm));
        g.radius = static_cast<float>(positive(*t, "radius", g.radius * mm));
        g.seed = static_cast<std::uint32_t>(count_in(*t, "seed", 1, 1 << 30));
        t->finish();
        head.groom.eyebrows = g;
    }
    if (auto t = hair.optional_table("eyelashes")) {
        if (head.eyes.empty()) t->fail("upper", "eyelashes need the [[eye]] they grow around");
        EyelashGroom g;
        read_hair_materials(head, *t, nullptr, &g.material);
        g.upper = count_in(*t, "upper", g.upper, 1000);
        g.lower = count_in(*t, "lower", g.lower, 1000);
        g.upper_length = static_cast<float>(positive(*t, "upper_length", g.upper_length * mm));
        g.lower_length = static_cast<float>(positive(*t, "lower_length", g.lower_length * mm));
        g.radius = static_cast<float>(positive(*t, "radius", g.radius * mm));
        g.seed = static_cast<std::uint32_t>(count_in(*t, "seed", 2, 1 << 30));
        t->finish();
        head.groom.eyelashes = g;
    }
    if (auto t = hair.optional_table("scalp")) {
        if (head.eyes.empty()) t->fail("count", "scalp hair is placed from the [[eye]]s' height");
        ScalpGroom g;
        read_hair_materials(head, *t, &g.region, &g.material);
        g.count = count_in(*t, "count", g.count, 1000000);
        g.front_height = static_cast<float>(t->number_or("front_height", g.front_height * mm));
        g.length = static_cast<float>(positive(*t, "length", g.length * mm));
        g.radius = static_cast<float>(positive(*t, "radius", g.radius * mm));
        g.seed = static_cast<std::uint32_t>(count_in(*t, "seed", 3, 1 << 30));
        t->finish();
        head.groom.scalp = g;
    }
}

}  // namespace

TongueShape thesis_rest_tongue() {
    TongueShape s;
    s.base = {0.0, -3.1, 6.1};
    s.sections = {{{1.30, 0.0, 0.5, 0.85, 0.4},
                   {1.25, 0.0, 0.5, 0.6, 0.4},
                   {1.18, 0.0, 0.5, 0.45, 0.4},
                   {1.08, 0.0, 0.0, 0.0, 0.4}}};
    return s;
}

Head load_classic_head(const std::filesystem::path& folder, MuscleFormula formula) {
    Head head;
    head.name = folder.filename().string();
    head.folder = folder;
    head.units_per_mm = 0.1f;  // the classic face is about 20 units tall: centimetres
    head.formula = formula;
    const ClassicFace face = load_classic_face(folder / "faceline.dat", folder / "index.dat");
    head.skin.positions = face.positions;
    head.skin.triangles = face.triangles;
    head.materials.push_back(*default_material("skin"));
    head.skin.triangle_material.assign(face.triangles.size(), 0);
    set_uniform_skin_attributes(head.skin);
    head.muscles = load_classic_muscles(folder / "muscle.dat", formula);
    head.tongue = TongueRig{glm::vec3(0.0f), 1.0f, thesis_rest_tongue()};
    material_for(head, "tongue");
    prepare_head(head);
    return head;
}

Head load_head(const std::filesystem::path& path) {
    const std::filesystem::path toml_path =
        std::filesystem::is_directory(path) ? path / "head.toml" : path;
    const std::string file = toml_path.string();
    if (!std::filesystem::is_regular_file(toml_path))
        throw InputError(
            fmt::format("{}: no such file (a head is a folder with a head.toml)", file));
    toml::table doc;
    try {
        doc = toml::parse_file(file);
    } catch (const toml::parse_error& e) {
        throw InputError(toml_loc(e.source(), file), std::string(e.description()));
    }

    Head head;
    head.folder = toml_path.parent_path();
    TomlTable root(doc, file, "");
    head.name = root.string("name");
    if (root.has("units") == root.has("units_per_mm"))
        root.fail("units", "give exactly one of `units` (\"mm\" or \"cm\") and `units_per_mm`");
    if (root.has("units")) {
        const std::string units = root.string("units");
        if (units == "mm")
            head.units_per_mm = 1;
        else if (units == "cm")
            head.units_per_mm = 0.1f;
        else
            root.fail("units", fmt::format("expected \"mm\" or \"cm\", not `{}`", units));
    } else {
        head.units_per_mm = static_cast<float>(positive(root, "units_per_mm"));
    }
    head.formula = read_formula(root, "formula", MuscleFormula::ParkeWaters1996);

    // The mouth before the materials: the lips' detail is drawn about its stomion.
    if (auto mt = root.optional_table("mouth")) {
        head.stomion = mt->vec3("stomion");
        mt->finish();
    }
    // Materials next: the skin's groups refer to them.
    if (auto materials = root.optional_table("materials")) {
        for (const auto& [key, value] : materials->raw()) {
            const std::string name(key.str());
            materials->node(name);
            if (!value.is_table())
                throw InputError(toml_loc(value.source(), file),
                                 fmt::format("[materials.{}] must be a table", name));
            head.materials.push_back(read_material(
                TomlTable(*value.as_table(), file, "[materials." + name + "]"), name,
                head.stomion));
        }
        materials->finish();
    }

    // The skin.
    TomlTable mesh = root.table("mesh");
    if (mesh.has("skin") == mesh.has("classic"))
        mesh.fail("skin", "give exactly one of `skin` (an OBJ file) and `classic`");
    std::optional<ClassicFace> classic_face;
    if (mesh.has("skin")) {
        const ObjSkin obj = load_obj_skin(file_in(head.folder, mesh, "skin"));
        head.skin.positions = obj.positions;
        head.skin.triangles = obj.triangles;
        std::vector<std::uint32_t> group_material;
        for (std::size_t g = 0; g < obj.groups.size(); ++g) {
            const auto m = material_for(head, obj.groups[g]);
            if (!m)
                throw InputError(obj.group_locs[g],
                                 fmt::format("material group `{}` has no [materials.{}] in {}",
                                             obj.groups[g], obj.groups[g], file));
            group_material.push_back(*m);
        }
        for (std::uint32_t g : obj.triangle_group)
            head.skin.triangle_material.push_back(group_material[g]);
    } else {
        TomlTable classic = mesh.table("classic");
        classic_face = load_classic_face(file_in(head.folder, classic, "faceline"),
                                         file_in(head.folder, classic, "index"));
        classic.finish();
        head.skin.positions = classic_face->positions;
        head.skin.triangles = classic_face->triangles;
        head.skin.triangle_material.assign(head.skin.triangles.size(), *material_for(head, "skin"));
    }
    set_uniform_skin_attributes(head.skin);
    std::optional<SkinAttributes> attributes;
    std::string attr_file;
    if (mesh.has("attributes")) {
        attr_file = file_in(head.folder, mesh, "attributes").string();
        attributes = load_skin_attributes(attr_file, head.skin.positions.size());
    }
    mesh.finish();

    // Muscles: the classic file, or one [[muscle]] table each.
    if (auto muscles = root.optional_table("muscles")) {
        const MuscleFormula formula = read_formula(*muscles, "formula", head.formula);
        std::map<std::string, ActionTag> tags;
        std::map<std::string, FileLoc> tag_locs;
        if (auto tag_table = muscles->optional_table("tags")) {
            for (const auto& [key, value] : tag_table->raw()) {
                const std::string name(key.str());
                tags[name] = read_action_tag(*tag_table, name);
                tag_locs[name] = toml_loc(key.source(), file);
            }
            tag_table->finish();
        }
        head.muscles =
            load_classic_muscles(file_in(head.folder, *muscles, "classic"), formula, tags);
        for (const auto& [name, loc] : tag_locs)
            if (!head.muscle_index(name))
                throw InputError(loc, fmt::format("[muscles] tags: no muscle `{}` in the muscle "
                                                  "file",
                                                  name));
        muscles->finish();
    }
    if (const toml::node* list = root.node("muscle")) {
        if (!head.muscles.empty())
            throw InputError(toml_loc(list->source(), file),
                             "a head has either [muscles] classic = ... or [[muscle]] tables, "
                             "not both");
        const toml::array* a = list->as_array();
        if (!a)
            throw InputError(toml_loc(list->source(), file), "muscle must be [[muscle]] tables");
        for (std::size_t i = 0; i < a->size(); ++i) {
            const toml::table* mt = (*a)[i].as_table();
            if (!mt)
                throw InputError(toml_loc((*a)[i].source(), file), "expected a [[muscle]] table");
            TomlTable t(*mt, file, fmt::format("[[muscle]] {}", i + 1));
            Muscle m;
            m.loc = t.loc();
            m.name = t.string("name");
            if (head.muscle_index(m.name))
                t.fail("name", fmt::format("muscle `{}` is defined twice", m.name));
            m.attachment = t.vec3("attachment");
            m.insertion = t.vec3("insertion");
            m.fall_start = static_cast<float>(t.number("fall_start"));
            m.fall_finish = static_cast<float>(t.number("fall_finish"));
            m.zone_degrees = static_cast<float>(t.number("zone_degrees"));
            m.clamp = static_cast<float>(t.number_or("clamp", 1.0));
            m.tag = t.has("tag") ? read_action_tag(t, "tag") : ActionTag::Both;
            m.formula = read_formula(t, "formula", head.formula);
            if (t.has("yields_to_blink")) m.yields_to_blink = read_side(t, "yields_to_blink");
            if (const std::string problem = muscle_problem(m); !problem.empty())
                throw InputError(m.loc, fmt::format("muscle `{}`: {}", m.name, problem));
            t.finish();
            head.muscles.push_back(std::move(m));
        }
    }

    if (auto jt = root.optional_table("jaw")) {
        Jaw jaw;
        jaw.pivot = jt->vec3("pivot");
        jaw.axis = unit_axis(*jt, "axis", {1, 0, 0});
        jaw.max_degrees = static_cast<float>(positive(*jt, "max_degrees", 30));
        jt->finish();
        head.jaw = jaw;
    }

    const auto for_each_table = [&](std::string_view key, auto&& read) {
        const toml::node* list = root.node(key);
        if (!list) return;
        const toml::array* a = list->as_array();
        if (!a)
            throw InputError(toml_loc(list->source(), file),
                             fmt::format("{} must be [[{}]] tables", key, key));
        for (std::size_t i = 0; i < a->size(); ++i) {
            const toml::table* t = (*a)[i].as_table();
            if (!t)
                throw InputError(toml_loc((*a)[i].source(), file),
                                 fmt::format("expected a [[{}]] table", key));
            TomlTable table(*t, file, fmt::format("[[{}]] {}", key, i + 1));
            read(table);
            table.finish();
        }
    };
    for_each_table("eye", [&](TomlTable& t) {
        Eye eye;
        eye.side = read_side(t);
        for (const Eye& other : head.eyes)
            if (other.side == eye.side) t.fail("side", "two eyes on the same side");
        eye.center = t.vec3("center");
        eye.eyeball_radius = static_cast<float>(positive(t, "eyeball_radius"));
        eye.iris_diameter = static_cast<float>(positive(t, "iris_diameter"));
        eye.pupil_diameter = static_cast<float>(positive(t, "pupil_diameter"));
        eye.cornea_radius = static_cast<float>(t.number_or("cornea_radius", 0));
        if (eye.iris_diameter >= 2 * eye.eyeball_radius)
            t.fail("iris_diameter", "must be smaller than the eyeball");
        if (eye.pupil_diameter >= eye.iris_diameter)
            t.fail("pupil_diameter", "must be smaller than the iris");
        eye.kappa_degrees = static_cast<float>(t.number_or("kappa_degrees", 0));
        if (!(std::abs(eye.kappa_degrees) <= 10))
            t.fail("kappa_degrees", "must be from -10 to 10");
        if (auto limits = t.optional_table("gaze_limits")) {
            eye.yaw_limit = static_cast<float>(positive(*limits, "yaw", eye.yaw_limit));
            eye.up_limit = static_cast<float>(positive(*limits, "up", eye.up_limit));
            eye.down_limit = static_cast<float>(positive(*limits, "down", eye.down_limit));
            limits->finish();
        }
        head.eyes.push_back(eye);
    });
    for_each_table("eyelid", [&](TomlTable& t) {
        Eyelid lid;
        lid.side = read_side(t);
        for (const Eyelid& other : head.eyelids)
            if (other.side == lid.side) t.fail("side", "two eyelids on the same side");
        const Eye* eye = nullptr;
        for (const Eye& e : head.eyes)
            if (e.side == lid.side) eye = &e;
        if (!t.has("pivot") && !eye)
            t.fail("side", "no [[eye]] on this side to turn about: give `pivot`");
        lid.pivot = t.vec3_or("pivot", eye ? eye->center : glm::vec3(0.0f));
        lid.axis = unit_axis(t, "axis", {1, 0, 0});
        lid.closed_degrees = static_cast<float>(t.number("closed_degrees"));
        head.eyelids.push_back(lid);
    });

    if (auto tt = root.optional_table("teeth")) {
        TeethParams teeth;
        teeth.units_per_mm = head.units_per_mm;
        teeth.incisor_point = tt->vec3("incisor_point");
        teeth.arch_width = static_cast<float>(positive(*tt, "arch_width"));
        teeth.arch_depth = static_cast<float>(positive(*tt, "arch_depth"));
        teeth.arch_squareness = unit_fraction(*tt, "arch_squareness", teeth.arch_squareness);
        teeth.lower_scale = static_cast<float>(positive(*tt, "lower_scale", teeth.lower_scale));
        teeth.lower_offset = tt->vec3_or("lower_offset", teeth.lower_offset * head.units_per_mm);
        teeth.detail = tt->integer_or("detail", teeth.detail);
        if (teeth.detail < 0 || teeth.detail > 8) tt->fail("detail", "must be from 0 to 8");
        tt->finish();
        head.teeth = teeth;
        material_for(head, "teeth");
    }
    if (auto tt = root.optional_table("tongue")) {
        TongueRig tongue;
        tongue.origin = tt->vec3("origin");
        tongue.scale = static_cast<float>(positive(*tt, "scale"));
        tongue.rest = read_tongue_shape(*tt, thesis_rest_tongue());
        tt->finish();
        head.tongue = tongue;
        material_for(head, "tongue");
    }
    if (auto ht = root.optional_table("hair")) {
        read_groom(head, *ht);
        ht->finish();
    }
    if (!head.eyes.empty()) {
        material_for(head, "eye_sclera");
        material_for(head, "iris");
        material_for(head, "pupil");
    }
    root.finish();

    // Per-vertex attributes, now that the eyelids are known.
    if (attributes) {
        head.skin.complexion = attributes->complexion;
        head.skin.wrinkle = attributes->wrinkle;
        head.skin.wrinkle_spacing = attributes->wrinkle_spacing;
        head.skin.furrow_guide = attributes->furrow_guide;
        for (std::size_t v = 0; v < head.skin.positions.size(); ++v) {
            head.skin.tags[v] = attributes->tags[v];
            head.skin.jaw_weights[v] = attributes->jaw_weights[v];
            head.skin.lid_weights[v] = attributes->lid_weights[v];
            const char lid = attributes->lids[v];
            if (lid == '-') continue;
            const Side side = lid == 'L' ? Side::Left : Side::Right;
            std::int32_t index = -1;
            for (std::size_t l = 0; l < head.eyelids.size(); ++l)
                if (head.eyelids[l].side == side) index = static_cast<std::int32_t>(l);
            if (index < 0)
                throw InputError(FileLoc{attr_file, attributes->lines[v], 0},
                                 fmt::format("vertex {} belongs to the {} eyelid, but head.toml "
                                             "has no [[eyelid]] side = \"{}\"",
                                             v + 1, lid == 'L' ? "left" : "right",
                                             lid == 'L' ? "left" : "right"));
            head.skin.lid[v] = index;
        }
    }
    prepare_head(head);
    return head;
}

}  // namespace yuz
