#pragma once
// Strict reading of head.toml tables for the head loader, which stops at the first problem: a
// throwing face of the database module's TomlReader (database/toml_reader.h), so both read TOML
// the same way (every key known, every value of the right type, every message naming
// file:line:column) from one piece of code. A misspelt key is an error, never ignored.

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>
#include <toml++/toml.h>

#include "core/error.h"
#include "database/toml_reader.h"

namespace yuz {

class TomlTable {
  public:
    // `where` names the table in messages, e.g. "[jaw]" or "[[muscle]] 3"; "" is the top level.
    TomlTable(const toml::table& table, std::string file, std::string where);
    TomlTable(TomlTable&&) noexcept;
    TomlTable& operator=(TomlTable&&) noexcept;
    ~TomlTable();

    bool has(std::string_view key) const;
    const toml::node* node(std::string_view key);  // marks the key as read; null if absent

    // Required values throw InputError when absent or of the wrong type; the _or forms give
    // the fallback when absent.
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
    void finish();

    const toml::table& raw() const { return *table_; }
    const std::string& file() const { return file_; }
    FileLoc loc() const { return toml_loc(*table_, file_); }
    FileLoc loc_of(std::string_view key) const;
    [[noreturn]] void fail(std::string_view key, const std::string& message) const;

  private:
    // Throws the first error the reader has reported, if any.
    void throw_if_errors() const;
    // The value, or the reader's error, or (absent) the missing-key error.
    template <class T>
    T required(std::optional<T> value, std::string_view key);

    const toml::table* table_;
    std::string file_;
    std::string where_;
    std::unique_ptr<Diagnostics> diags_;  // on the heap: reader_ keeps references to both
    std::unique_ptr<TomlReader> reader_;
};

// Values that are not table members (array elements, ...): a number, and [x, y, z].
double toml_number(const toml::node& node, const std::string& file, std::string_view what);
glm::vec3 toml_vec3(const toml::node& node, const std::string& file, std::string_view what);

}  // namespace yuz
