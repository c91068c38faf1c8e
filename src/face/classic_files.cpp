#include "face/classic_files.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/core.h>

#include "core/error.h"
#include "face/muscle.h"

namespace yuz {

namespace {

// The classic files are whitespace-separated tokens; each keeps its line and column.
struct Token {
    std::string text;
    int line, column;
};

class TokenReader {
  public:
    explicit TokenReader(const std::filesystem::path& path) : file_(path.string()) {
        std::ifstream in(path, std::ios::binary);
        if (!in) throw InputError(fmt::format("{}: cannot open file", file_));
        std::string line;
        int number = 0;
        while (std::getline(in, line)) {
            ++number;
            std::size_t i = 0;
            while (i < line.size()) {
                while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
                if (i >= line.size()) break;
                const std::size_t start = i;
                while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
                tokens_.push_back({line.substr(start, i - start), number, column_of(line, start)});
            }
        }
        end_line_ = number;
    }

    const std::string& file() const { return file_; }
    bool done() const { return next_ >= tokens_.size(); }

    const Token& take(std::string_view what) {
        if (done())
            throw InputError(FileLoc{file_, end_line_, 0},
                             fmt::format("unexpected end of file: expected {}", what));
        return tokens_[next_++];
    }
    FileLoc loc(const Token& t) const { return {file_, t.line, t.column}; }
    FileLoc next_loc() const { return done() ? FileLoc{file_, end_line_, 0} : loc(tokens_[next_]); }

    double number(std::string_view what) {
        const Token& t = take(what);
        double v = 0;
        const char* end = t.text.data() + t.text.size();
        auto [ptr, ec] = std::from_chars(t.text.data(), end, v);
        if (ec != std::errc() || ptr != end || !std::isfinite(v))
            throw InputError(loc(t), fmt::format("expected {}, found `{}`", what, t.text));
        return v;
    }
    long integer(std::string_view what, const Token** where = nullptr) {
        const Token& t = take(what);
        if (where) *where = &t;
        long v = 0;
        const char* end = t.text.data() + t.text.size();
        auto [ptr, ec] = std::from_chars(t.text.data(), end, v);
        if (ec != std::errc() || ptr != end)
            throw InputError(loc(t), fmt::format("expected {}, found `{}`", what, t.text));
        return v;
    }
    glm::vec3 point(std::string_view what) {
        glm::vec3 p;
        for (int k = 0; k < 3; ++k) p[k] = static_cast<float>(number(what));
        return p;
    }
    void expect_end() const {
        if (!done())
            throw InputError(loc(tokens_[next_]),
                             fmt::format("unexpected `{}` after the last entry (the count at the "
                                         "top of the file says there are no more)",
                                         tokens_[next_].text));
    }

  private:
    static int column_of(const std::string& line, std::size_t byte) {
        int column = 1;  // characters, not bytes: skip UTF-8 continuation bytes
        for (std::size_t i = 0; i < byte; ++i)
            if ((static_cast<unsigned char>(line[i]) & 0xC0) != 0x80) ++column;
        return column;
    }
    std::string file_;
    std::vector<Token> tokens_;
    std::size_t next_ = 0;
    int end_line_ = 0;
};

long read_count(TokenReader& in, std::string_view what) {
    const Token* t = nullptr;
    const long n = in.integer(what, &t);
    if (n <= 0) throw InputError(in.loc(*t), fmt::format("{} must be positive", what));
    return n;
}

}  // namespace

ClassicFace load_classic_face(const std::filesystem::path& faceline,
                              const std::filesystem::path& index) {
    ClassicFace face;
    TokenReader nodes(faceline);
    const long node_count = read_count(nodes, "the number of nodes");
    // Nodes off the midline by more than this are mirrored; those on it are shared.
    constexpr float kMidline = 1e-5f;
    for (long i = 0; i < node_count; ++i) {
        const FileLoc at = nodes.next_loc();
        const glm::vec3 p = nodes.point("a node coordinate");
        if (p.x > kMidline)
            throw InputError(at, fmt::format("node {} has x = {} > 0: faceline.dat holds the left "
                                             "half of the face (x <= 0)",
                                             i + 1, p.x));
        face.positions.push_back(p);
    }
    nodes.expect_end();
    face.left_node_count = face.positions.size();

    std::vector<std::uint32_t> mirror(face.left_node_count);
    for (std::size_t i = 0; i < face.left_node_count; ++i) {
        const glm::vec3 p = face.positions[i];
        if (p.x >= -kMidline) {
            mirror[i] = static_cast<std::uint32_t>(i);
        } else {
            mirror[i] = static_cast<std::uint32_t>(face.positions.size());
            face.positions.emplace_back(-p.x, p.y, p.z);
        }
    }

    TokenReader polygons(index);
    const long polygon_count = read_count(polygons, "the number of polygons");
    face.file_entry_count = static_cast<std::size_t>(polygon_count);
    std::vector<glm::uvec3> left;
    for (long i = 0; i < polygon_count; ++i) {
        long p[4];
        bool triangle = false;
        for (int k = 0; k < 4; ++k) {
            const Token* t = nullptr;
            p[k] = polygons.integer("a node number", &t);
            const bool marker = k == 0 && p[k] == 1000;  // "a triangle of the other three"
            triangle = triangle || marker;
            if (!marker && (p[k] < 1 || p[k] > node_count))
                throw InputError(polygons.loc(*t),
                                 fmt::format("node number {} is out of range: faceline.dat has "
                                             "nodes 1 to {}",
                                             p[k], node_count));
            --p[k];
        }
        const auto u = [](long v) { return static_cast<std::uint32_t>(v); };
        if (triangle) {
            left.emplace_back(u(p[1]), u(p[2]), u(p[3]));
        } else {
            left.emplace_back(u(p[0]), u(p[1]), u(p[2]));
            left.emplace_back(u(p[0]), u(p[2]), u(p[3]));
        }
    }
    polygons.expect_end();

    // index.dat lists polygons clockwise seen from outside; yuz's meshes are counter-clockwise.
    // The mirror image is inside out, so it keeps the file's order.
    for (const auto& t : left) face.triangles.emplace_back(t.x, t.z, t.y);
    for (const auto& t : left) face.triangles.emplace_back(mirror[t.x], mirror[t.y], mirror[t.z]);
    return face;
}

std::vector<Muscle> load_classic_muscles(const std::filesystem::path& muscle_file,
                                         MuscleFormula formula,
                                         const std::map<std::string, ActionTag>& tags) {
    TokenReader in(muscle_file);
    const long count = read_count(in, "the number of muscles");
    std::vector<Muscle> muscles;
    for (long i = 0; i < count; ++i) {
        Muscle m;
        const Token& name = in.take("a muscle name");
        m.name = name.text;
        m.loc = in.loc(name);
        for (const Muscle& other : muscles)
            if (other.name == m.name)
                throw InputError(m.loc, fmt::format("muscle `{}` is defined twice (first at "
                                                    "line {})",
                                                    m.name, other.loc.line));
        // The first point is where the muscle enters the skin, the second its bone
        // attachment (on L_Zygomatic_Major: mouth corner, then cheekbone).
        m.insertion = in.point("the insertion point");
        m.attachment = in.point("the attachment point");
        const FileLoc values = in.next_loc();
        m.fall_start = static_cast<float>(in.number("the fall start"));
        m.fall_finish = static_cast<float>(in.number("the fall finish"));
        m.zone_degrees = static_cast<float>(in.number("the zone in degrees"));
        m.clamp = static_cast<float>(in.number("the clamp"));
        m.formula = formula;
        auto tag = tags.find(m.name);
        m.tag = tag == tags.end() ? ActionTag::Both : tag->second;
        if (const std::string problem = muscle_problem(m); !problem.empty())
            throw InputError(values, fmt::format("muscle `{}`: {}", m.name, problem));
        muscles.push_back(std::move(m));
    }
    in.expect_end();
    return muscles;
}

}  // namespace yuz
