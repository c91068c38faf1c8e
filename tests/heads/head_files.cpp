#include "heads/head_files.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace yuz::test {

std::filesystem::path default_head_dir() {
    return std::filesystem::path(YUZ_SOURCE_DIR) / "data" / "heads" / "default";
}

std::string read_bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path.string());
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

ObjSkin read_obj_skin(const std::filesystem::path& obj) {
    std::ifstream in(obj);
    if (!in) throw std::runtime_error("cannot read " + obj.string());
    ObjSkin skin;
    std::string line, material = "default";
    while (std::getline(in, line)) {
        std::istringstream s(line);
        std::string key;
        s >> key;
        if (key == "v") {
            glm::dvec3 p;
            s >> p.x >> p.y >> p.z;
            skin.positions.push_back(p);
        } else if (key == "usemtl") {
            s >> material;
        } else if (key == "f") {
            std::vector<std::uint32_t> ids;
            std::string word;
            while (s >> word) ids.push_back(static_cast<std::uint32_t>(std::stoul(word)) - 1);
            for (std::size_t k = 1; k + 1 < ids.size(); ++k) {
                skin.triangles.push_back({ids[0], ids[k], ids[k + 1]});
                skin.materials.push_back(material);
            }
        }
    }
    return skin;
}

std::vector<AttrLine> read_attributes(const std::filesystem::path& attr) {
    std::ifstream in(attr);
    if (!in) throw std::runtime_error("cannot read " + attr.string());
    std::vector<AttrLine> out;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream s(line);
        AttrLine a;
        s >> a.tag >> a.jaw >> a.lid >> a.lid_weight;
        out.push_back(a);
    }
    return out;
}

}  // namespace yuz::test
