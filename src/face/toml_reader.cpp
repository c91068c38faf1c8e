#include "face/toml_reader.h"

#include <fmt/core.h>

namespace yuz {

FileLoc toml_loc(const std::string& file, const toml::source_region& region) {
    return {file, static_cast<int>(region.begin.line), static_cast<int>(region.begin.column)};
}

TomlTable::TomlTable(const toml::table& table, std::string file, std::string where)
    : table_(&table), file_(std::move(file)), where_(std::move(where)) {}

bool TomlTable::has(std::string_view key) const {
    return table_->contains(key);
}

const toml::node* TomlTable::node(std::string_view key) {
    const toml::node* n = table_->get(key);
    if (n) read_.emplace(key);
    return n;
}

FileLoc TomlTable::loc_of(std::string_view key) const {
    const toml::node* n = table_->get(key);
    return n ? toml_loc(file_, n->source()) : loc();
}

void TomlTable::fail(std::string_view key, const std::string& message) const {
    throw InputError(loc_of(key), fmt::format("{}: {}", what(key), message));
}

std::string TomlTable::what(std::string_view key) const {
    return where_.empty() ? std::string(key) : fmt::format("{} {}", where_, key);
}

const toml::node& TomlTable::required(std::string_view key) {
    const toml::node* n = node(key);
    if (!n)
        throw InputError(
            loc(), fmt::format("{}missing key `{}`", where_.empty() ? "" : where_ + ": ", key));
    return *n;
}

std::string TomlTable::string(std::string_view key) {
    const toml::node& n = required(key);
    if (!n.is_string()) fail(key, "expected a string");
    return std::string(n.as_string()->get());
}

std::optional<std::string> TomlTable::optional_string(std::string_view key) {
    if (!has(key)) return std::nullopt;
    return string(key);
}

double toml_number(const toml::node& n, const std::string& file, std::string_view what) {
    if (n.is_floating_point()) return n.as_floating_point()->get();
    if (n.is_integer()) return static_cast<double>(n.as_integer()->get());
    throw InputError(toml_loc(file, n.source()), fmt::format("{}: expected a number", what));
}

glm::vec3 toml_vec3(const toml::node& n, const std::string& file, std::string_view what) {
    const toml::array* a = n.as_array();
    if (!a || a->size() != 3)
        throw InputError(toml_loc(file, n.source()),
                         fmt::format("{}: expected an array of three numbers [x, y, z]", what));
    glm::vec3 v;
    for (int k = 0; k < 3; ++k) v[k] = static_cast<float>(toml_number((*a)[k], file, what));
    return v;
}

double TomlTable::number(std::string_view key) {
    return toml_number(required(key), file_, what(key));
}

double TomlTable::number_or(std::string_view key, double fallback) {
    return has(key) ? number(key) : fallback;
}

int TomlTable::integer_or(std::string_view key, int fallback) {
    const toml::node* n = node(key);
    if (!n) return fallback;
    if (!n->is_integer()) fail(key, "expected an integer");
    return static_cast<int>(n->as_integer()->get());
}

glm::vec3 TomlTable::vec3(std::string_view key) {
    return toml_vec3(required(key), file_, what(key));
}

glm::vec3 TomlTable::vec3_or(std::string_view key, glm::vec3 fallback) {
    return has(key) ? vec3(key) : fallback;
}

TomlTable TomlTable::table(std::string_view key) {
    const toml::node& n = required(key);
    if (!n.is_table()) fail(key, "expected a table");
    return TomlTable(*n.as_table(), file_,
                     where_.empty() ? fmt::format("[{}]", key) : fmt::format("{}.{}", where_, key));
}

std::optional<TomlTable> TomlTable::optional_table(std::string_view key) {
    if (!has(key)) return std::nullopt;
    return table(key);
}

void TomlTable::finish() const {
    for (const auto& [key, value] : *table_) {
        if (read_.count(key.str())) continue;
        throw InputError(
            toml_loc(file_, key.source()),
            fmt::format("{}unknown key `{}`", where_.empty() ? "" : where_ + ": ", key.str()));
    }
}

}  // namespace yuz
