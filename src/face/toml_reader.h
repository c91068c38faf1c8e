#pragma once
// Strict reading of TOML tables: every key must be known and every value of the right type,
// and every message names file:line:column. A table remembers which keys were read; finish()
// reports the first one that was not (a misspelt key is an error, never ignored).

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>
#include <glm/vec3.hpp>

#include "core/error.h"

namespace yuz {

FileLoc toml_loc(const std::string& file, const toml::source_region& region);

class TomlTable {
  public:
    // `where` names the table in messages, e.g. "[jaw]" or "[[muscle]] 3".
    TomlTable(const toml::table& table, std::string file, std::string where);

    bool has(std::string_view key) const;
    const toml::node* node(std::string_view key);  // marks the key as read; null if absent

    std::string string(std::string_view key);
    std::optional<std::string> optional_string(std::string_view key);
    double number(std::string_view key);
    double number_or(std::string_view key, double fallback);
    int integer_or(std::string_view key, int fallback);
    glm::vec3 vec3(std::string_view key);
    glm::vec3 vec3_or(std::string_view key, glm::vec3 fallback);
    TomlTable table(std::string_view key);
    std::optional<TomlTable> optional_table(std::string_view key);

    // Every key must have been read.
    void finish() const;

    const toml::table& raw() const { return *table_; }
    const std::string& file() const { return file_; }
    FileLoc loc() const { return toml_loc(file_, table_->source()); }
    FileLoc loc_of(std::string_view key) const;
    [[noreturn]] void fail(std::string_view key, const std::string& message) const;

  private:
    const toml::node& required(std::string_view key);
    std::string what(std::string_view key) const;  // "[jaw] pivot"
    const toml::table* table_;
    std::string file_;
    std::string where_;
    std::set<std::string, std::less<>> read_;
};

// Helpers for values that are not table members (array elements, ...).
double toml_number(const toml::node& node, const std::string& file, std::string_view what);
glm::vec3 toml_vec3(const toml::node& node, const std::string& file, std::string_view what);

}  // namespace yuz
