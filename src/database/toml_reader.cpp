#include "database/toml_reader.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace yuz {

FileLoc toml_loc(const toml::source_region& src, const std::string& file) {
    return {file, static_cast<int>(src.begin.line), static_cast<int>(src.begin.column)};
}

FileLoc toml_loc(const toml::node& node, const std::string& file) {
    return toml_loc(node.source(), file);
}

std::optional<toml::table> parse_toml(std::string_view text, const std::string& file,
                                      Diagnostics& diags) {
    try {
        return toml::parse(text, file);
    } catch (const toml::parse_error& e) {
        diags.error(toml_loc(e.source(), file), std::string(e.description()));
        return std::nullopt;
    }
}

std::optional<toml::table> parse_toml_file(const std::filesystem::path& path,
                                           const std::string& file, Diagnostics& diags) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        diags.error(FileLoc{file, 0, 0}, "cannot read the file");
        return std::nullopt;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    return parse_toml(ss.str(), file, diags);
}

const char* toml_type_name(const toml::node& node) {
    switch (node.type()) {
        case toml::node_type::table:
            return "table";
        case toml::node_type::array:
            return "array";
        case toml::node_type::string:
            return "string";
        case toml::node_type::integer:
            return "integer";
        case toml::node_type::floating_point:
            return "float";
        case toml::node_type::boolean:
            return "boolean";
        case toml::node_type::date:
            return "date";
        case toml::node_type::time:
            return "time";
        case toml::node_type::date_time:
            return "date-time";
        default:
            return "nothing";
    }
}

TomlReader::TomlReader(const toml::table& table, std::string file, std::string what,
                       Diagnostics& diags)
    : table_(table), file_(std::move(file)), what_(std::move(what)), diags_(diags) {}

bool TomlReader::has(std::string_view key) const {
    return table_.contains(key);
}

void TomlReader::accept(std::string_view key) {
    if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
}

const toml::node* TomlReader::node(std::string_view key) {
    accept(key);
    return table_.get(key);
}

FileLoc TomlReader::loc(std::string_view key) const {
    if (const toml::node* n = table_.get(key)) return toml_loc(*n, file_);
    return table_loc();
}

FileLoc TomlReader::table_loc() const {
    return toml_loc(table_, file_);
}

void TomlReader::error(std::string_view key, const std::string& message) {
    diags_.error(loc(key), message);
}

namespace {
std::string wrong_type(std::string_view key, const char* want, const toml::node& n) {
    return fmt::format("'{}' must be {}, not {}", key, want, toml_type_name(n));
}
}  // namespace

std::optional<double> TomlReader::number(std::string_view key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    if (!n->is_number()) {
        error(key, wrong_type(key, "a number", *n));
        return std::nullopt;
    }
    const double v = n->value<double>().value_or(0.0);
    if (!std::isfinite(v)) {
        error(key, fmt::format("'{}' must be a finite number", key));
        return std::nullopt;
    }
    return v;
}

std::optional<double> TomlReader::number_in(std::string_view key, double lo, double hi) {
    auto v = number(key);
    if (v && (*v < lo || *v > hi)) {
        error(key, fmt::format("'{}' is {}; it must be from {} to {}", key, *v, lo, hi));
        return std::nullopt;
    }
    return v;
}

std::optional<std::int64_t> TomlReader::integer(std::string_view key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    if (!n->is_integer()) {
        error(key, wrong_type(key, "an integer", *n));
        return std::nullopt;
    }
    return n->value<std::int64_t>();
}

std::optional<std::int64_t> TomlReader::integer_in(std::string_view key, std::int64_t lo,
                                                   std::int64_t hi) {
    auto v = integer(key);
    if (v && (*v < lo || *v > hi)) {
        error(key, fmt::format("'{}' is {}; it must be from {} to {}", key, *v, lo, hi));
        return std::nullopt;
    }
    return v;
}

std::optional<bool> TomlReader::boolean(std::string_view key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    if (!n->is_boolean()) {
        error(key, wrong_type(key, "true or false", *n));
        return std::nullopt;
    }
    return n->value<bool>();
}

std::optional<std::string> TomlReader::string(std::string_view key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    if (!n->is_string()) {
        error(key, wrong_type(key, "a string", *n));
        return std::nullopt;
    }
    return std::string(*n->value<std::string_view>());
}

std::optional<std::string> TomlReader::choice(std::string_view key,
                                              const std::vector<std::string_view>& choices) {
    auto s = string(key);
    if (!s) return s;
    if (std::find(choices.begin(), choices.end(), *s) != choices.end()) return s;
    std::string list;
    for (auto c : choices) list += (list.empty() ? "\"" : ", \"") + std::string(c) + "\"";
    error(key, fmt::format("'{}' is \"{}\"; it must be one of {}", key, *s, list));
    return std::nullopt;
}

std::optional<std::array<double, 3>> TomlReader::vec3(std::string_view key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    const toml::array* a = n->as_array();
    if (!a || a->size() != 3 || !std::all_of(a->begin(), a->end(), [](const toml::node& e) {
            return e.is_number() && std::isfinite(e.value<double>().value_or(0));
        })) {
        error(key, fmt::format("'{}' must be an array of three numbers [x, y, z]", key));
        return std::nullopt;
    }
    return std::array<double, 3>{*(*a)[0].value<double>(), *(*a)[1].value<double>(),
                                 *(*a)[2].value<double>()};
}

std::optional<std::vector<std::string>> TomlReader::strings(std::string_view key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    const toml::array* a = n->as_array();
    if (!a) {
        error(key, wrong_type(key, "an array of strings", *n));
        return std::nullopt;
    }
    std::vector<std::string> out;
    bool ok = true;
    for (const toml::node& e : *a) {
        if (!e.is_string()) {
            diags_.error(toml_loc(e, file_),
                         fmt::format("'{}' must hold strings, not {}", key, toml_type_name(e)));
            ok = false;
            continue;
        }
        out.emplace_back(*e.value<std::string_view>());
    }
    if (!ok) return std::nullopt;
    return out;
}

const toml::table* TomlReader::table(std::string_view key) {
    const toml::node* n = node(key);
    if (!n) return nullptr;
    if (!n->is_table()) {
        error(key, wrong_type(key, "a table", *n));
        return nullptr;
    }
    return n->as_table();
}

const toml::array* TomlReader::array(std::string_view key) {
    const toml::node* n = node(key);
    if (!n) return nullptr;
    if (!n->is_array()) {
        error(key, wrong_type(key, "an array", *n));
        return nullptr;
    }
    return n->as_array();
}

bool TomlReader::require(std::string_view key) {
    accept(key);
    if (has(key)) return true;
    diags_.error(table_loc(), fmt::format("{} needs the key '{}'", what_, key));
    return false;
}

const toml::table* TomlReader::required_table(std::string_view key) {
    return require(key) ? table(key) : nullptr;
}

void TomlReader::finish(std::string_view hint) {
    for (auto&& [k, v] : table_) {
        if (std::find(known_.begin(), known_.end(), k.str()) != known_.end()) continue;
        std::string msg = fmt::format("unknown key '{}' in {}", k.str(), what_);
        if (!hint.empty()) {
            msg += fmt::format(" ({})", hint);
        } else if (!known_.empty()) {
            std::string list;
            for (const auto& kk : known_) list += (list.empty() ? "" : ", ") + kk;
            msg += fmt::format(" (known keys: {})", list);
        }
        diags_.error(toml_loc(k.source(), file_), msg);
    }
}

}  // namespace yuz
