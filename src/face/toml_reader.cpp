#include "face/toml_reader.h"

#include <fmt/core.h>

namespace yuz {

TomlTable::TomlTable(const toml::table& table, std::string file, std::string where)
    : table_(&table),
      file_(std::move(file)),
      where_(std::move(where)),
      diags_(std::make_unique<Diagnostics>()),
      reader_(std::make_unique<TomlReader>(table, file_, where_.empty() ? "the head file" : where_,
                                           *diags_)) {}

TomlTable::TomlTable(TomlTable&&) noexcept = default;
TomlTable& TomlTable::operator=(TomlTable&&) noexcept = default;
TomlTable::~TomlTable() = default;

void TomlTable::throw_if_errors() const {
    diags_->throw_if_errors();
}

template <class T>
T TomlTable::required(std::optional<T> value, std::string_view key) {
    throw_if_errors();
    if (value) return *value;
    reader_->require(key);
    throw_if_errors();
    fail(key, "has no value");  // not reached: an absent key was reported above
}

bool TomlTable::has(std::string_view key) const {
    return reader_->has(key);
}

const toml::node* TomlTable::node(std::string_view key) {
    return reader_->node(key);
}

FileLoc TomlTable::loc_of(std::string_view key) const {
    return reader_->loc(key);
}

void TomlTable::fail(std::string_view key, const std::string& message) const {
    const std::string what =
        where_.empty() ? fmt::format("'{}'", key) : fmt::format("{} '{}'", where_, key);
    throw InputError(loc_of(key), fmt::format("{} {}", what, message));
}

std::string TomlTable::string(std::string_view key) {
    return required(reader_->string(key), key);
}

std::optional<std::string> TomlTable::optional_string(std::string_view key) {
    auto v = reader_->string(key);
    throw_if_errors();
    return v;
}

double TomlTable::number(std::string_view key) {
    return required(reader_->number(key), key);
}

double TomlTable::number_or(std::string_view key, double fallback) {
    const auto v = reader_->number(key);
    throw_if_errors();
    return v.value_or(fallback);
}

int TomlTable::integer_or(std::string_view key, int fallback) {
    const auto v = reader_->integer_in(key, std::numeric_limits<int>::min(),
                                       std::numeric_limits<int>::max());
    throw_if_errors();
    return v ? static_cast<int>(*v) : fallback;
}

namespace {
glm::vec3 to_vec3(const std::array<double, 3>& a) {
    return {static_cast<float>(a[0]), static_cast<float>(a[1]), static_cast<float>(a[2])};
}
}  // namespace

glm::vec3 TomlTable::vec3(std::string_view key) {
    return to_vec3(required(reader_->vec3(key), key));
}

glm::vec3 TomlTable::vec3_or(std::string_view key, glm::vec3 fallback) {
    const auto v = reader_->vec3(key);
    throw_if_errors();
    return v ? to_vec3(*v) : fallback;
}

TomlTable TomlTable::table(std::string_view key) {
    const toml::table* t = reader_->required_table(key);
    throw_if_errors();
    return TomlTable(*t, file_,
                     where_.empty() ? fmt::format("[{}]", key) : fmt::format("{}.{}", where_, key));
}

std::optional<TomlTable> TomlTable::optional_table(std::string_view key) {
    if (!has(key)) return std::nullopt;
    return table(key);
}

void TomlTable::finish() {
    reader_->finish();
    throw_if_errors();
}

double toml_number(const toml::node& n, const std::string& file, std::string_view what) {
    if (n.is_floating_point()) return n.as_floating_point()->get();
    if (n.is_integer()) return static_cast<double>(n.as_integer()->get());
    throw InputError(toml_loc(n, file),
                     fmt::format("{} must be a number, not {}", what, toml_type_name(n)));
}

glm::vec3 toml_vec3(const toml::node& n, const std::string& file, std::string_view what) {
    const toml::array* a = n.as_array();
    if (!a || a->size() != 3)
        throw InputError(toml_loc(n, file),
                         fmt::format("{} must be an array of three numbers [x, y, z]", what));
    glm::vec3 v;
    for (int k = 0; k < 3; ++k) v[k] = static_cast<float>(toml_number((*a)[k], file, what));
    return v;
}

}  // namespace yuz
