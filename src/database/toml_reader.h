#pragma once
// Strict reading of TOML files: every key a reader does not ask for is an error, every value of
// the wrong type is an error, each with file:line:column from toml++'s source positions. Used by
// the database and by scene files.

#include <toml++/toml.h>

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace yuz {

FileLoc toml_loc(const toml::source_region& src, const std::string& file);
FileLoc toml_loc(const toml::node& node, const std::string& file);

// Parses a TOML document; a syntax error goes to diags (with its position) and gives nullopt.
// `file` is how messages name the file.
std::optional<toml::table> parse_toml(std::string_view text, const std::string& file,
                                      Diagnostics& diags);
// Reads and parses a file; a missing or unreadable file is an error naming it.
std::optional<toml::table> parse_toml_file(const std::filesystem::path& path,
                                           const std::string& file, Diagnostics& diags);

// One table read strictly. Each getter marks its key as known; finish() reports the others.
// A getter returns empty when the key is absent or its value is wrong (that is reported).
class TomlReader {
  public:
    // `what` names the table in messages, e.g. "[animation]" or "letter 'a'".
    TomlReader(const toml::table& table, std::string file, std::string what, Diagnostics& diags);
    TomlReader(const TomlReader&) = delete;
    ~TomlReader() = default;

    bool has(std::string_view key) const;
    const toml::node* node(std::string_view key);  // marks the key known
    FileLoc loc(std::string_view key) const;       // the key's value, or the table
    FileLoc table_loc() const;
    const std::string& file() const { return file_; }
    Diagnostics& diags() { return diags_; }

    std::optional<double> number(std::string_view key);  // integer or float
    std::optional<double> number_in(std::string_view key, double lo, double hi);
    std::optional<std::int64_t> integer(std::string_view key);
    std::optional<std::int64_t> integer_in(std::string_view key, std::int64_t lo, std::int64_t hi);
    std::optional<bool> boolean(std::string_view key);
    std::optional<std::string> string(std::string_view key);
    // A string that must be one of `choices`.
    std::optional<std::string> choice(std::string_view key,
                                      const std::vector<std::string_view>& choices);
    std::optional<std::array<double, 3>> vec3(std::string_view key);
    std::optional<std::vector<std::string>> strings(std::string_view key);
    const toml::table* table(std::string_view key);
    const toml::array* array(std::string_view key);

    // An error for a required key that is missing.
    bool require(std::string_view key);
    // A table that must be there: nullptr (with the error reported) if it is missing or is not
    // a table.
    const toml::table* required_table(std::string_view key);
    // Reports keys nobody asked for (call once, after reading). `hint` is added to messages.
    void finish(std::string_view hint = {});
    // Marks a key known without reading it (read elsewhere).
    void accept(std::string_view key);

    void error(std::string_view key, const std::string& message);

  private:
    const toml::table& table_;
    std::string file_;
    std::string what_;
    Diagnostics& diags_;
    std::vector<std::string> known_;
};

// "integer", "string", "table", ... for messages.
const char* toml_type_name(const toml::node& node);

}  // namespace yuz
