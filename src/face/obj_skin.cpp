#include "face/obj_skin.h"

#include <fstream>
#include <sstream>

#include <fmt/core.h>
#include <tiny_obj_loader.h>

#include "core/error.h"

namespace yuz {

namespace {

// What the callbacks build. tinyobjloader reports no line numbers, so the lines of the `f`
// and `usemtl` statements are found by a scan of their own, in the same order.
struct Builder {
    ObjSkin skin;
    std::string file;
    std::vector<int> face_lines, usemtl_lines;
    std::size_t faces_seen = 0, usemtls_seen = 0;
    std::uint32_t current_group = 0;
    bool any_group = false;
    std::string error;  // the first problem; callbacks cannot throw through C code
    FileLoc error_loc;

    void fail(FileLoc loc, std::string message) {
        if (!error.empty()) return;
        error_loc = std::move(loc);
        error = std::move(message);
    }
    std::uint32_t group(const std::string& name, int line) {
        for (std::size_t i = 0; i < skin.groups.size(); ++i)
            if (skin.groups[i] == name) return static_cast<std::uint32_t>(i);
        skin.groups.push_back(name);
        skin.group_locs.push_back({file, line, 0});
        return static_cast<std::uint32_t>(skin.groups.size() - 1);
    }
};

void on_vertex(void* user, tinyobj::real_t x, tinyobj::real_t y, tinyobj::real_t z,
               tinyobj::real_t) {
    static_cast<Builder*>(user)->skin.positions.emplace_back(x, y, z);
}

void on_face(void* user, tinyobj::index_t* indices, int count) {
    auto& b = *static_cast<Builder*>(user);
    const int line = b.faces_seen < b.face_lines.size() ? b.face_lines[b.faces_seen] : 0;
    ++b.faces_seen;
    const FileLoc loc{b.file, line, 0};
    if (count < 3) return b.fail(loc, "a face needs at least three vertices");
    const auto n = static_cast<long>(b.skin.positions.size());
    std::vector<std::uint32_t> v(static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k) {
        const long raw = indices[k].vertex_index;
        const long i = raw > 0 ? raw - 1 : n + raw;  // negative: relative to the end
        if (raw == 0 || i < 0 || i >= n)
            return b.fail(loc, fmt::format("vertex index {} is out of range (the file has {} "
                                           "vertices so far)",
                                           raw, n));
        v[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(i);
    }
    if (!b.any_group) {
        b.current_group = b.group("skin", line);
        b.any_group = true;
    }
    for (int k = 1; k + 1 < count; ++k) {
        b.skin.triangles.emplace_back(v[0], v[k], v[k + 1]);
        b.skin.triangle_group.push_back(b.current_group);
    }
}

void on_usemtl(void* user, const char* name, int) {
    auto& b = *static_cast<Builder*>(user);
    const int line = b.usemtls_seen < b.usemtl_lines.size() ? b.usemtl_lines[b.usemtls_seen] : 0;
    ++b.usemtls_seen;
    b.current_group = b.group(name, line);
    b.any_group = true;
}

// The line of every statement starting with `keyword` followed by white space.
std::vector<int> lines_of(const std::string& text, std::string_view keyword) {
    std::vector<int> lines;
    std::istringstream in(text);
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        const std::size_t start = line.find_first_not_of(" \t");
        if (start == std::string::npos) continue;
        if (line.compare(start, keyword.size(), keyword) == 0 &&
            start + keyword.size() < line.size() &&
            (line[start + keyword.size()] == ' ' || line[start + keyword.size()] == '\t'))
            lines.push_back(number);
    }
    return lines;
}

}  // namespace

ObjSkin load_obj_skin(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw InputError(fmt::format("{}: cannot open file", path.string()));
    std::stringstream buffer;
    buffer << file.rdbuf();
    const std::string text = buffer.str();

    Builder b;
    b.file = path.string();
    b.face_lines = lines_of(text, "f");
    b.usemtl_lines = lines_of(text, "usemtl");
    tinyobj::callback_t callbacks;
    callbacks.vertex_cb = on_vertex;
    callbacks.index_cb = on_face;
    callbacks.usemtl_cb = on_usemtl;
    std::istringstream in(text);
    std::string warn, err;
    if (!tinyobj::LoadObjWithCallback(in, callbacks, &b, nullptr, &warn, &err))
        throw InputError(FileLoc{b.file, 0, 0}, fmt::format("cannot read OBJ: {}", err));
    if (!b.error.empty()) throw InputError(b.error_loc, b.error);
    if (b.skin.triangles.empty()) throw InputError(FileLoc{b.file, 0, 0}, "the OBJ has no faces");
    return std::move(b.skin);
}

}  // namespace yuz
